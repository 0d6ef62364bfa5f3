#pragma once
/// @file
/// What a campaign records of each run: one number per metric, computed
/// from the run's log (docs/scenarios.md's columns). One table drives the
/// results' columns, the limits' names and the docs (docs/campaigns.md).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bondc/experiments/table.h"

namespace bondc::campaign {

struct MetricSpec {
  const char* name;
  const char* unit;
  const char* what;
  /// nan means nothing was touched (a limit then holds), not "not logged".
  bool nan_is_no_contact = false;
};

/// The metrics, in the order of results.csv.
inline constexpr MetricSpec kMetrics[] = {
    {"t_end", "s", "the simulated time reached (the scenario's duration unless the plant failed)"},
    {"failed_criteria", "", "how many of the scenario's criteria failed"},
    {"max_contact_force", "N", "the largest contact force (planes and devices), 0 without contact"},
    {"contact_time", "s", "the first time of a contact force above 0 (nan: none)", true},
    {"quasi_static_force", "N",
     "the largest contact force from 0.5 s after the first contact on (ISO/TS 15066's quasi-static contact; "
     "nan: no contact, or the run ended before)",
     true},
    {"max_l_c", "J", "the largest controlled energy L_c while the controller drives: T + kappa U of an energy budget (telemetry l_c), else T + U (robot_kinetic + tm_storage); nan: neither"},
    {"min_controller_balance", "J", "the smallest controller energy balance (nan: the controller logs no storage)"},
    {"min_plant_balance", "J", "the smallest plant energy balance"},
    {"saturated_fraction", "", "the share of control cycles with a torque at its limit"},
};
inline constexpr std::size_t kMetricCount = sizeof kMetrics / sizeof kMetrics[0];

/// Index into kMetrics of `name`.
std::optional<std::size_t> find_metric(std::string_view name);
std::vector<std::string> metric_names();

/// The metrics of one run's log, in kMetrics order.
std::vector<double> run_metrics(const experiments::Table& log, int failed_criteria);

}  // namespace bondc::campaign
