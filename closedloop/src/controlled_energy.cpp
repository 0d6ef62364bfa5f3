#include "bondc/closedloop/controlled_energy.h"

#include <algorithm>

namespace bondc::closedloop {

std::vector<double> controlled_energy(const experiments::Table& log) {
  std::vector<double> l_c = log.column("tm_l_c");
  if (l_c.empty()) {
    const std::vector<double> kinetic = log.column("robot_kinetic"), storage = log.column("tm_storage");
    if (kinetic.empty() || storage.empty()) return {};
    l_c.resize(kinetic.size());
    for (std::size_t k = 0; k < l_c.size(); ++k) l_c[k] = kinetic[k] + storage[k];
  }
  const std::vector<double> stopped = log.column("stopped");
  const auto stop = std::find(stopped.begin(), stopped.end(), 1.0);
  if (stop != stopped.end()) l_c.resize(std::size_t(stop - stopped.begin()) + 1);  // the stop's cycle still drives
  return l_c;
}

}  // namespace bondc::closedloop
