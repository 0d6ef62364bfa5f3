// The C interface of bondc::controllers::PandaCartesianImpedance (bondc/control/controller_abi.h).
#include "panda_cartesian_impedance.h"
#include "bondc_robot_panda.h"
#include "bondc/control/controller_abi_export.h"

namespace bondc::controllers::bondc_registered_panda_cartesian_impedance {

struct Descriptor {
  using Params = bondc::controllers::PandaCartesianImpedance::Params;
  static constexpr const char* kClass = "PandaCartesianImpedance";
  static constexpr const auto& kJointNames = bondc::controllers::robots::panda::kJointNames;
  static constexpr const auto& kLowerLimits = bondc::controllers::robots::panda::kLowerLimits;
  static constexpr const auto& kUpperLimits = bondc::controllers::robots::panda::kUpperLimits;
  static constexpr std::array<const char*, 6> kParams = {"k_p", "k_eps", "zeta", "beta_ns", "A", "T"};
  static void write(Params& p, const double* v) {
    p.k_p = v[0];
    p.k_eps = v[1];
    p.zeta = v[2];
    p.beta_ns = v[3];
    p.A = v[4];
    p.T = v[5];
  }
  static void read(const Params& p, double* v) {
    v[0] = p.k_p;
    v[1] = p.k_eps;
    v[2] = p.zeta;
    v[3] = p.beta_ns;
    v[4] = p.A;
    v[5] = p.T;
  }
};

}  // namespace bondc::controllers::bondc_registered_panda_cartesian_impedance

BONDC_REGISTER_CONTROLLER(bondc_registered_panda_cartesian_impedance, bondc::controllers::PandaCartesianImpedance, bondc::controllers::bondc_registered_panda_cartesian_impedance::Descriptor,
                          "PandaCartesianImpedance", "models/bondgraphs/controllers/panda_cartesian_impedance.bg", "",
                          "66557e93f2851012c1746c60a998b4f4");
