// The C interface of bondc::controllers::PandaEnergyBudget (bondc/control/controller_abi.h).
#include "panda_energy_budget.h"
#include "bondc_robot_panda.h"
#include "bondc/control/controller_abi_export.h"

namespace bondc::controllers::bondc_registered_panda_energy_budget {

struct Descriptor {
  using Params = bondc::controllers::PandaEnergyBudget::Params;
  static constexpr const char* kClass = "PandaEnergyBudget";
  static constexpr const auto& kJointNames = bondc::controllers::robots::panda::kJointNames;
  static constexpr const auto& kLowerLimits = bondc::controllers::robots::panda::kLowerLimits;
  static constexpr const auto& kUpperLimits = bondc::controllers::robots::panda::kUpperLimits;
  static constexpr std::array<const char*, 9> kParams = {"k_p", "k_eps", "zeta", "beta_ns", "L_max", "Omega", "K_star", "A", "T"};
  static void write(Params& p, const double* v) {
    p.k_p = v[0];
    p.k_eps = v[1];
    p.zeta = v[2];
    p.beta_ns = v[3];
    p.L_max = v[4];
    p.Omega = v[5];
    p.K_star = v[6];
    p.A = v[7];
    p.T = v[8];
  }
  static void read(const Params& p, double* v) {
    v[0] = p.k_p;
    v[1] = p.k_eps;
    v[2] = p.zeta;
    v[3] = p.beta_ns;
    v[4] = p.L_max;
    v[5] = p.Omega;
    v[6] = p.K_star;
    v[7] = p.A;
    v[8] = p.T;
  }
};

}  // namespace bondc::controllers::bondc_registered_panda_energy_budget

BONDC_REGISTER_CONTROLLER(bondc_registered_panda_energy_budget, bondc::controllers::PandaEnergyBudget, bondc::controllers::bondc_registered_panda_energy_budget::Descriptor,
                          "PandaEnergyBudget", "models/bondgraphs/controllers/panda_energy_budget.bg", "",
                          "e7f89ecd80fc54bd9326b0cc5cd55ed1");
