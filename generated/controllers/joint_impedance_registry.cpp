// The C interface of bondc::controllers::JointImpedance (bondc/control/controller_abi.h).
#include "joint_impedance.h"
#include "bondc_robot_iiwa14.h"
#include "bondc/control/controller_abi_export.h"

namespace bondc::controllers::bondc_registered_joint_impedance {

struct Descriptor {
  using Params = bondc::controllers::JointImpedance::Params;
  static constexpr const char* kClass = "JointImpedance";
  static constexpr const auto& kJointNames = bondc::controllers::robots::iiwa14::kJointNames;
  static constexpr const auto& kLowerLimits = bondc::controllers::robots::iiwa14::kLowerLimits;
  static constexpr const auto& kUpperLimits = bondc::controllers::robots::iiwa14::kUpperLimits;
  static constexpr std::array<const char*, 2> kParams = {"k", "d"};
  static void write(Params& p, const double* v) {
    p.k = v[0];
    p.d = v[1];
  }
  static void read(const Params& p, double* v) {
    v[0] = p.k;
    v[1] = p.d;
  }
};

}  // namespace bondc::controllers::bondc_registered_joint_impedance

BONDC_REGISTER_CONTROLLER(bondc_registered_joint_impedance, bondc::controllers::JointImpedance, bondc::controllers::bondc_registered_joint_impedance::Descriptor,
                          "JointImpedance", "models/bondgraphs/controllers/joint_impedance.bg", "",
                          "fdc4165818c1aa2d257818df58300bc0");
