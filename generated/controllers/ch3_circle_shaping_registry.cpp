// The C interface of bondc::controllers::Ch3CircleShaping (bondc/control/controller_abi.h).
#include "ch3_circle_shaping.h"
#include "bondc_robot_iiwa14.h"
#include "bondc/control/controller_abi_export.h"

namespace bondc::controllers::bondc_registered_ch3_circle_shaping {

struct Descriptor {
  using Params = bondc::controllers::Ch3CircleShaping::Params;
  static constexpr const char* kClass = "Ch3CircleShaping";
  static constexpr const auto& kJointNames = bondc::controllers::robots::iiwa14::kJointNames;
  static constexpr const auto& kLowerLimits = bondc::controllers::robots::iiwa14::kLowerLimits;
  static constexpr const auto& kUpperLimits = bondc::controllers::robots::iiwa14::kUpperLimits;
  static constexpr std::array<const char*, 14> kParams = {"k_flange", "k_elbow", "k_rotation", "zeta", "beta_ns", "m_rob", "a", "b", "x0", "y0", "z0", "D", "period", "turns"};
  static void write(Params& p, const double* v) {
    p.k_flange = v[0];
    p.k_elbow = v[1];
    p.k_rotation = v[2];
    p.zeta = v[3];
    p.beta_ns = v[4];
    p.m_rob = v[5];
    p.a = v[6];
    p.b = v[7];
    p.x0 = v[8];
    p.y0 = v[9];
    p.z0 = v[10];
    p.D = v[11];
    p.period = v[12];
    p.turns = v[13];
  }
  static void read(const Params& p, double* v) {
    v[0] = p.k_flange;
    v[1] = p.k_elbow;
    v[2] = p.k_rotation;
    v[3] = p.zeta;
    v[4] = p.beta_ns;
    v[5] = p.m_rob;
    v[6] = p.a;
    v[7] = p.b;
    v[8] = p.x0;
    v[9] = p.y0;
    v[10] = p.z0;
    v[11] = p.D;
    v[12] = p.period;
    v[13] = p.turns;
  }
};

}  // namespace bondc::controllers::bondc_registered_ch3_circle_shaping

BONDC_REGISTER_CONTROLLER(bondc_registered_ch3_circle_shaping, bondc::controllers::Ch3CircleShaping, bondc::controllers::bondc_registered_ch3_circle_shaping::Descriptor,
                          "Ch3CircleShaping", "models/bondgraphs/controllers/ch3_circle_shaping.bg", "",
                          "5e0f988725d76d29e65163f0195bfc70");
