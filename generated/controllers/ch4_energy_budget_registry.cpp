// The C interface of bondc::controllers::Ch4EnergyBudget (bondc/control/controller_abi.h).
#include "ch4_energy_budget.h"
#include "bondc_robot_iiwa14.h"
#include "bondc/control/controller_abi_export.h"

namespace bondc::controllers::bondc_registered_ch4_energy_budget {

struct Descriptor {
  using Params = bondc::controllers::Ch4EnergyBudget::Params;
  static constexpr const char* kClass = "Ch4EnergyBudget";
  static constexpr const auto& kJointNames = bondc::controllers::robots::iiwa14::kJointNames;
  static constexpr const auto& kLowerLimits = bondc::controllers::robots::iiwa14::kLowerLimits;
  static constexpr const auto& kUpperLimits = bondc::controllers::robots::iiwa14::kUpperLimits;
  static constexpr std::array<const char*, 12> kParams = {"k_p", "k_eps", "zeta", "beta_ns", "L_max", "Omega", "K_star", "x0", "y0", "z0", "A", "T"};
  static void write(Params& p, const double* v) {
    p.k_p = v[0];
    p.k_eps = v[1];
    p.zeta = v[2];
    p.beta_ns = v[3];
    p.L_max = v[4];
    p.Omega = v[5];
    p.K_star = v[6];
    p.x0 = v[7];
    p.y0 = v[8];
    p.z0 = v[9];
    p.A = v[10];
    p.T = v[11];
  }
  static void read(const Params& p, double* v) {
    v[0] = p.k_p;
    v[1] = p.k_eps;
    v[2] = p.zeta;
    v[3] = p.beta_ns;
    v[4] = p.L_max;
    v[5] = p.Omega;
    v[6] = p.K_star;
    v[7] = p.x0;
    v[8] = p.y0;
    v[9] = p.z0;
    v[10] = p.A;
    v[11] = p.T;
  }
};

}  // namespace bondc::controllers::bondc_registered_ch4_energy_budget

BONDC_REGISTER_CONTROLLER(bondc_registered_ch4_energy_budget, bondc::controllers::Ch4EnergyBudget, bondc::controllers::bondc_registered_ch4_energy_budget::Descriptor,
                          "Ch4EnergyBudget", "models/bondgraphs/controllers/ch4_energy_budget.bg", "",
                          "1342de3a88b36e1f4625dedb7375a5e1");
