#pragma once
/// @file
/// The runs of a campaign, by index: run i is grid point i / samples (the
/// list and grid dimensions in file order, the first varying slowest) and
/// draw i % samples of the uniform dimensions, whose random numbers come
/// from the campaign's seed and i alone. So every run is defined by its
/// index, whichever rank runs it, and how many there are.

#include <cstddef>
#include <string>
#include <vector>

#include "bondc/campaign/campaign.h"
#include "bondc/closedloop/scenario_loader.h"

namespace bondc::campaign {

/// One run: the scenario patches of its point and the text of its
/// dimension columns (numbers in SI, shortest round trip; strings quoted).
struct RunPoint {
  std::size_t index = 0;
  std::vector<closedloop::ScenarioPatch> patches;
  std::vector<std::string> columns;
};

/// The dimensions' columns in results.csv: a dimension's name, or for an
/// array value one column per component (name_x, name_y, name_z for three,
/// else name_1 ...), for several keys one per key (name_<last key part>);
/// `widths`, if given, gets how many columns each dimension has.
std::vector<std::string> dimension_columns(const Campaign& c, std::vector<std::size_t>* widths = nullptr);

/// Run `index` (< c.run_count()).
RunPoint run_point(const Campaign& c, std::size_t index);

/// A value's column texts: its numbers in SI (a quantity string is
/// converted), a string quoted, an array flattened.
void render_value(const toml::node& value, std::vector<std::string>& out);

}  // namespace bondc::campaign
