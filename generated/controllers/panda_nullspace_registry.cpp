// The C interface of bondc::controllers::PandaNullspace (bondc/control/controller_abi.h).
#include "panda_nullspace.h"
#include "bondc_robot_panda.h"
#include "bondc/control/controller_abi_export.h"

namespace bondc::controllers::bondc_registered_panda_nullspace {

struct Descriptor {
  using Params = bondc::controllers::PandaNullspace::Params;
  static constexpr const char* kClass = "PandaNullspace";
  static constexpr const auto& kJointNames = bondc::controllers::robots::panda::kJointNames;
  static constexpr const auto& kLowerLimits = bondc::controllers::robots::panda::kLowerLimits;
  static constexpr const auto& kUpperLimits = bondc::controllers::robots::panda::kUpperLimits;
  static constexpr std::array<const char*, 7> kParams = {"k_flange", "k_elbow", "zeta_flange", "zeta_elbow", "beta_ns", "A", "T"};
  static void write(Params& p, const double* v) {
    p.k_flange = v[0];
    p.k_elbow = v[1];
    p.zeta_flange = v[2];
    p.zeta_elbow = v[3];
    p.beta_ns = v[4];
    p.A = v[5];
    p.T = v[6];
  }
  static void read(const Params& p, double* v) {
    v[0] = p.k_flange;
    v[1] = p.k_elbow;
    v[2] = p.zeta_flange;
    v[3] = p.zeta_elbow;
    v[4] = p.beta_ns;
    v[5] = p.A;
    v[6] = p.T;
  }
};

}  // namespace bondc::controllers::bondc_registered_panda_nullspace

BONDC_REGISTER_CONTROLLER(bondc_registered_panda_nullspace, bondc::controllers::PandaNullspace, bondc::controllers::bondc_registered_panda_nullspace::Descriptor,
                          "PandaNullspace", "models/bondgraphs/controllers/panda_nullspace.bg", "",
                          "a0a52c1d3fbce02fae85fdc87e3647d5");
