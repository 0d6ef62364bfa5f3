#include "bondc/campaign/run_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bondc/closedloop/controlled_energy.h"

namespace bondc::campaign {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double extreme(const std::vector<double>& v, bool largest, std::size_t from = 0) {
  if (from >= v.size()) return kNaN;
  return largest ? *std::max_element(v.begin() + long(from), v.end()) : *std::min_element(v.begin() + long(from), v.end());
}

}  // namespace

std::optional<std::size_t> find_metric(std::string_view name) {
  for (std::size_t i = 0; i < kMetricCount; ++i)
    if (name == kMetrics[i].name) return i;
  return std::nullopt;
}

std::vector<std::string> metric_names() {
  std::vector<std::string> names;
  for (const MetricSpec& m : kMetrics) names.emplace_back(m.name);
  return names;
}

std::vector<double> run_metrics(const experiments::Table& log, int failed_criteria) {
  const std::vector<double> t = log.column("t"), force = log.column("contact_force");
  std::vector<double> m(kMetricCount, kNaN);
  m[0] = t.empty() ? 0.0 : t.back();
  m[1] = failed_criteria;
  m[2] = force.empty() ? 0.0 : std::max(0.0, extreme(force, true));
  const auto contact = std::find_if(force.begin(), force.end(), [](double f) { return f > 0.0; });
  if (contact != force.end()) {
    const auto k = std::size_t(contact - force.begin());
    m[3] = t[k];
    const auto settled = std::lower_bound(t.begin(), t.end(), t[k] + 0.5);
    m[4] = extreme(force, true, std::size_t(settled - t.begin()));
  }
  m[5] = extreme(closedloop::controlled_energy(log), true);
  m[6] = extreme(log.column("controller_balance"), false);
  m[7] = extreme(log.column("plant_balance"), false);
  const std::vector<double> saturated = log.column("saturated");
  if (!saturated.empty()) {
    double sum = 0.0;
    for (double s : saturated) sum += s;
    m[8] = sum / double(saturated.size());
  }
  return m;
}

}  // namespace bondc::campaign
