// The C interface of bondc::controllers::Ch3LineShaping (bondc/control/controller_abi.h).
#include "ch3_line_shaping.h"
#include "bondc_robot_iiwa14.h"
#include "bondc/control/controller_abi_export.h"

namespace bondc::controllers::bondc_registered_ch3_line_shaping {

struct Descriptor {
  using Params = bondc::controllers::Ch3LineShaping::Params;
  static constexpr const char* kClass = "Ch3LineShaping";
  static constexpr const auto& kJointNames = bondc::controllers::robots::iiwa14::kJointNames;
  static constexpr const auto& kLowerLimits = bondc::controllers::robots::iiwa14::kLowerLimits;
  static constexpr const auto& kUpperLimits = bondc::controllers::robots::iiwa14::kUpperLimits;
  static constexpr std::array<const char*, 13> kParams = {"k_flange", "k_elbow", "zeta_flange", "zeta_elbow", "beta_ns", "m_rob", "a", "x0", "y0", "z0", "A", "T", "cycles"};
  static void write(Params& p, const double* v) {
    p.k_flange = v[0];
    p.k_elbow = v[1];
    p.zeta_flange = v[2];
    p.zeta_elbow = v[3];
    p.beta_ns = v[4];
    p.m_rob = v[5];
    p.a = v[6];
    p.x0 = v[7];
    p.y0 = v[8];
    p.z0 = v[9];
    p.A = v[10];
    p.T = v[11];
    p.cycles = v[12];
  }
  static void read(const Params& p, double* v) {
    v[0] = p.k_flange;
    v[1] = p.k_elbow;
    v[2] = p.zeta_flange;
    v[3] = p.zeta_elbow;
    v[4] = p.beta_ns;
    v[5] = p.m_rob;
    v[6] = p.a;
    v[7] = p.x0;
    v[8] = p.y0;
    v[9] = p.z0;
    v[10] = p.A;
    v[11] = p.T;
    v[12] = p.cycles;
  }
};

}  // namespace bondc::controllers::bondc_registered_ch3_line_shaping

BONDC_REGISTER_CONTROLLER(bondc_registered_ch3_line_shaping, bondc::controllers::Ch3LineShaping, bondc::controllers::bondc_registered_ch3_line_shaping::Descriptor,
                          "Ch3LineShaping", "models/bondgraphs/controllers/ch3_line_shaping.bg", "",
                          "c0fa9419dc4e55cf6dc0901685ee2990");
