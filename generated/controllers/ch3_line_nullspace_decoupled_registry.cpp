// The C interface of bondc::controllers::Ch3LineNullspaceDecoupled (bondc/control/controller_abi.h).
#include "ch3_line_nullspace_decoupled.h"
#include "bondc_robot_iiwa14.h"
#include "bondc/control/controller_abi_export.h"

namespace bondc::controllers::bondc_registered_ch3_line_nullspace_decoupled {

struct Descriptor {
  using Params = bondc::controllers::Ch3LineNullspaceDecoupled::Params;
  static constexpr const char* kClass = "Ch3LineNullspaceDecoupled";
  static constexpr const auto& kJointNames = bondc::controllers::robots::iiwa14::kJointNames;
  static constexpr const auto& kLowerLimits = bondc::controllers::robots::iiwa14::kLowerLimits;
  static constexpr const auto& kUpperLimits = bondc::controllers::robots::iiwa14::kUpperLimits;
  static constexpr std::array<const char*, 12> kParams = {"k_flange", "k_elbow", "zeta_flange", "zeta_elbow", "beta_ns", "task_mass", "x0", "y0", "z0", "A", "T", "cycles"};
  static void write(Params& p, const double* v) {
    p.k_flange = v[0];
    p.k_elbow = v[1];
    p.zeta_flange = v[2];
    p.zeta_elbow = v[3];
    p.beta_ns = v[4];
    p.task_mass = v[5];
    p.x0 = v[6];
    p.y0 = v[7];
    p.z0 = v[8];
    p.A = v[9];
    p.T = v[10];
    p.cycles = v[11];
  }
  static void read(const Params& p, double* v) {
    v[0] = p.k_flange;
    v[1] = p.k_elbow;
    v[2] = p.zeta_flange;
    v[3] = p.zeta_elbow;
    v[4] = p.beta_ns;
    v[5] = p.task_mass;
    v[6] = p.x0;
    v[7] = p.y0;
    v[8] = p.z0;
    v[9] = p.A;
    v[10] = p.T;
    v[11] = p.cycles;
  }
};

}  // namespace bondc::controllers::bondc_registered_ch3_line_nullspace_decoupled

BONDC_REGISTER_CONTROLLER(bondc_registered_ch3_line_nullspace_decoupled, bondc::controllers::Ch3LineNullspaceDecoupled, bondc::controllers::bondc_registered_ch3_line_nullspace_decoupled::Descriptor,
                          "Ch3LineNullspaceDecoupled", "models/bondgraphs/controllers/ch3_line_nullspace_decoupled.bg", "",
                          "25bdea7a9b21f4ae4c9b2a9686ec0f5b");
