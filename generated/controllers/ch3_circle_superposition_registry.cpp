// The C interface of bondc::controllers::Ch3CircleSuperposition (bondc/control/controller_abi.h).
#include "ch3_circle_superposition.h"
#include "bondc_robot_iiwa14.h"
#include "bondc/control/controller_abi_export.h"

namespace bondc::controllers::bondc_registered_ch3_circle_superposition {

struct Descriptor {
  using Params = bondc::controllers::Ch3CircleSuperposition::Params;
  static constexpr const char* kClass = "Ch3CircleSuperposition";
  static constexpr const auto& kJointNames = bondc::controllers::robots::iiwa14::kJointNames;
  static constexpr const auto& kLowerLimits = bondc::controllers::robots::iiwa14::kLowerLimits;
  static constexpr const auto& kUpperLimits = bondc::controllers::robots::iiwa14::kUpperLimits;
  static constexpr std::array<const char*, 10> kParams = {"k_flange", "k_elbow", "k_rotation", "zeta", "x0", "y0", "z0", "D", "period", "turns"};
  static void write(Params& p, const double* v) {
    p.k_flange = v[0];
    p.k_elbow = v[1];
    p.k_rotation = v[2];
    p.zeta = v[3];
    p.x0 = v[4];
    p.y0 = v[5];
    p.z0 = v[6];
    p.D = v[7];
    p.period = v[8];
    p.turns = v[9];
  }
  static void read(const Params& p, double* v) {
    v[0] = p.k_flange;
    v[1] = p.k_elbow;
    v[2] = p.k_rotation;
    v[3] = p.zeta;
    v[4] = p.x0;
    v[5] = p.y0;
    v[6] = p.z0;
    v[7] = p.D;
    v[8] = p.period;
    v[9] = p.turns;
  }
};

}  // namespace bondc::controllers::bondc_registered_ch3_circle_superposition

BONDC_REGISTER_CONTROLLER(bondc_registered_ch3_circle_superposition, bondc::controllers::Ch3CircleSuperposition, bondc::controllers::bondc_registered_ch3_circle_superposition::Descriptor,
                          "Ch3CircleSuperposition", "models/bondgraphs/controllers/ch3_circle_superposition.bg", "",
                          "973fef91dd784261d26b0ed63b7069f3");
