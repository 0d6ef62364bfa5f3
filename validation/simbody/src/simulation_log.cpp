#include <fstream>
#include <iomanip>

#include "bondc/validation/closed_loop.h"

namespace bondc::validation {

std::string SimulationLog::write_csv(const std::string& path) const {
  std::ofstream out(path);
  if (!out) {
    return path + ": error: cannot write the simulation log";
  }
  out << "t";
  for (const char* prefix : {"q_", "qd_", "tau_"}) {
    for (const std::string& name : joint_names) {
      out << "," << prefix << name;
    }
  }
  out << ",kinetic,potential\n" << std::setprecision(17);
  for (const SimulationSample& s : samples) {
    out << s.t;
    for (const Eigen::VectorXd* v : {&s.q, &s.qd, &s.tau}) {
      for (Eigen::Index i = 0; i < v->size(); ++i) {
        out << "," << (*v)[i];
      }
    }
    out << "," << s.kinetic << "," << s.potential << "\n";
  }
  return out ? std::string() : path + ": error: cannot write the simulation log";
}

}  // namespace bondc::validation
