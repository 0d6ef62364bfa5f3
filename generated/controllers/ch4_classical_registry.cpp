// The C interface of bondc::controllers::Ch4Classical (bondc/control/controller_abi.h).
#include "ch4_classical.h"
#include "bondc_robot_iiwa14.h"
#include "bondc/control/controller_abi_export.h"

namespace bondc::controllers::bondc_registered_ch4_classical {

struct Descriptor {
  using Params = bondc::controllers::Ch4Classical::Params;
  static constexpr const char* kClass = "Ch4Classical";
  static constexpr const auto& kJointNames = bondc::controllers::robots::iiwa14::kJointNames;
  static constexpr const auto& kLowerLimits = bondc::controllers::robots::iiwa14::kLowerLimits;
  static constexpr const auto& kUpperLimits = bondc::controllers::robots::iiwa14::kUpperLimits;
  static constexpr std::array<const char*, 9> kParams = {"k_p", "k_eps", "zeta", "beta_ns", "x0", "y0", "z0", "A", "T"};
  static void write(Params& p, const double* v) {
    p.k_p = v[0];
    p.k_eps = v[1];
    p.zeta = v[2];
    p.beta_ns = v[3];
    p.x0 = v[4];
    p.y0 = v[5];
    p.z0 = v[6];
    p.A = v[7];
    p.T = v[8];
  }
  static void read(const Params& p, double* v) {
    v[0] = p.k_p;
    v[1] = p.k_eps;
    v[2] = p.zeta;
    v[3] = p.beta_ns;
    v[4] = p.x0;
    v[5] = p.y0;
    v[6] = p.z0;
    v[7] = p.A;
    v[8] = p.T;
  }
};

}  // namespace bondc::controllers::bondc_registered_ch4_classical

BONDC_REGISTER_CONTROLLER(bondc_registered_ch4_classical, bondc::controllers::Ch4Classical, bondc::controllers::bondc_registered_ch4_classical::Descriptor,
                          "Ch4Classical", "models/bondgraphs/controllers/ch4_classical.bg", "",
                          "c45257bfd7a6fd5e7a056947524f2997");
