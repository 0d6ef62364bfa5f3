#pragma once
/// @file
/// A campaign (`bondc campaign CAMPAIGN.toml`, docs/campaigns.md): one
/// scenario of `bondc run` at many points. Dimensions set scenario keys to
/// lists of values or grids (their product is the grid) or draw them from
/// uniform ranges (`samples` draws per grid point, seeded by the run's
/// index, so a run's values do not depend on who runs it); limits bound
/// the runs' metrics (run_metrics.h).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "support/diagnostics.h"

namespace bondc::campaign {

/// One swept dimension.
struct Dimension {
  enum class Kind {
    kList,     ///< `values`: one value (or, with several keys, one array of values) each
    kGrid,     ///< `grid = { from, to, steps }`: evenly spaced, both ends included
    kUniform,  ///< `uniform = [low, high]`: one draw per run (scalars or arrays of equal length)
  };
  Kind kind = Kind::kList;
  std::string name;               ///< its column in results.csv (default: the key)
  std::vector<std::string> keys;  ///< the scenario keys it sets, together
  const toml::node* where = nullptr;
  /// kList: one tuple per value, one node per key.
  std::vector<std::vector<const toml::node*>> values;
  /// kGrid and kUniform: the bounds per component (one for a scalar) in
  /// `unit`, the unit as written, in which the values are given to the
  /// scenario ("" for plain numbers, which are SI): the scenario checks it.
  std::vector<double> low, high;
  int steps = 0;
  std::string unit;
  /// Number of distinct values (kUniform: 0, it is not on the grid).
  [[nodiscard]] std::size_t size() const {
    return kind == Kind::kList ? values.size() : kind == Kind::kGrid ? std::size_t(steps) : 0;
  }
};

/// A bound on one metric of every run.
struct Limit {
  std::string metric;
  std::optional<double> at_most, at_least;
  /// When set, the bounds are multiples of this controller parameter's
  /// value in the run (e.g. at_most = 1.01, scale_by = "L_max").
  std::string scale_by;
  /// When set, the limit bounds the runs of this [[run]] of the scenario
  /// only (a value of the campaign's `run` dimension).
  std::string run;
  const toml::node* where = nullptr;
};

struct Campaign {
  std::filesystem::path file;      ///< the campaign file, absolute
  FileId file_id = 0;              ///< in the loader's SourceManager
  std::filesystem::path scenario;  ///< the base scenario, resolved
  std::string name, description;
  std::uint64_t seed = 1;
  int samples = 1;                 ///< draws of the uniform dimensions per grid point
  std::vector<Dimension> dimensions;
  std::vector<Limit> limits;
  std::filesystem::path out_dir;   ///< default: the name, in the working directory
  /// The parsed file, which the dimensions' nodes belong to.
  std::shared_ptr<const toml::table> document;

  /// Runs: the grid's size (1 without grid dimensions) times `samples`.
  [[nodiscard]] std::size_t run_count() const;
  /// The dimension that chooses the scenario's [[run]] (key "run"), if any.
  [[nodiscard]] const Dimension* run_dimension() const;
};

/// Loads `path` into `sources` (that of `diags`) and reads it; every problem is a
/// diagnostic at its file:line:col. Nullopt on any error.
std::optional<Campaign> load_campaign(const std::string& path, SourceManager& sources, DiagnosticEngine& diags);

}  // namespace bondc::campaign
