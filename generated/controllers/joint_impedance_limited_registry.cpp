// The C interface of bondc::controllers::JointImpedanceLimited (bondc/control/controller_abi.h).
#include "joint_impedance_limited.h"
#include "bondc_robot_iiwa14.h"
#include "bondc/control/controller_abi_export.h"

namespace bondc::controllers::bondc_registered_joint_impedance_limited {

struct Descriptor {
  using Params = bondc::controllers::JointImpedanceLimited::Params;
  static constexpr const char* kClass = "JointImpedanceLimited";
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

}  // namespace bondc::controllers::bondc_registered_joint_impedance_limited

BONDC_REGISTER_CONTROLLER(bondc_registered_joint_impedance_limited, bondc::controllers::JointImpedanceLimited, bondc::controllers::bondc_registered_joint_impedance_limited::Descriptor,
                          "JointImpedanceLimited", "models/bondgraphs/controllers/joint_impedance_limited.bg", "",
                          "afdb052540f45720d213fe9727ea20be");
