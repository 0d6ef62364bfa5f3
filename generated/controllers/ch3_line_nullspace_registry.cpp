// The C interface of bondc::controllers::Ch3LineNullspace (bondc/control/controller_abi.h).
#include "ch3_line_nullspace.h"
#include "bondc_robot_iiwa14.h"
#include "bondc/control/controller_abi_export.h"

namespace bondc::controllers::bondc_registered_ch3_line_nullspace {

struct Descriptor {
  using Params = bondc::controllers::Ch3LineNullspace::Params;
  static constexpr const char* kClass = "Ch3LineNullspace";
  static constexpr const auto& kJointNames = bondc::controllers::robots::iiwa14::kJointNames;
  static constexpr const auto& kLowerLimits = bondc::controllers::robots::iiwa14::kLowerLimits;
  static constexpr const auto& kUpperLimits = bondc::controllers::robots::iiwa14::kUpperLimits;
  static constexpr std::array<const char*, 11> kParams = {"k_flange", "k_elbow", "zeta_flange", "zeta_elbow", "beta_ns", "x0", "y0", "z0", "A", "T", "cycles"};
  static void write(Params& p, const double* v) {
    p.k_flange = v[0];
    p.k_elbow = v[1];
    p.zeta_flange = v[2];
    p.zeta_elbow = v[3];
    p.beta_ns = v[4];
    p.x0 = v[5];
    p.y0 = v[6];
    p.z0 = v[7];
    p.A = v[8];
    p.T = v[9];
    p.cycles = v[10];
  }
  static void read(const Params& p, double* v) {
    v[0] = p.k_flange;
    v[1] = p.k_elbow;
    v[2] = p.zeta_flange;
    v[3] = p.zeta_elbow;
    v[4] = p.beta_ns;
    v[5] = p.x0;
    v[6] = p.y0;
    v[7] = p.z0;
    v[8] = p.A;
    v[9] = p.T;
    v[10] = p.cycles;
  }
};

}  // namespace bondc::controllers::bondc_registered_ch3_line_nullspace

BONDC_REGISTER_CONTROLLER(bondc_registered_ch3_line_nullspace, bondc::controllers::Ch3LineNullspace, bondc::controllers::bondc_registered_ch3_line_nullspace::Descriptor,
                          "Ch3LineNullspace", "models/bondgraphs/controllers/ch3_line_nullspace.bg", "",
                          "44804415b437ae20b71396edef98b95e");
