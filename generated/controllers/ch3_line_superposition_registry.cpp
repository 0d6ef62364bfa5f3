// The C interface of bondc::controllers::Ch3LineSuperposition (bondc/control/controller_abi.h).
#include "ch3_line_superposition.h"
#include "bondc_robot_iiwa14.h"
#include "bondc/control/controller_abi_export.h"

namespace bondc::controllers::bondc_registered_ch3_line_superposition {

struct Descriptor {
  using Params = bondc::controllers::Ch3LineSuperposition::Params;
  static constexpr const char* kClass = "Ch3LineSuperposition";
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

}  // namespace bondc::controllers::bondc_registered_ch3_line_superposition

BONDC_REGISTER_CONTROLLER(bondc_registered_ch3_line_superposition, bondc::controllers::Ch3LineSuperposition, bondc::controllers::bondc_registered_ch3_line_superposition::Descriptor,
                          "Ch3LineSuperposition", "models/bondgraphs/controllers/ch3_line_superposition.bg", "",
                          "fd0bafa2f5b53c2d3e205d16e5b9d6ca");
