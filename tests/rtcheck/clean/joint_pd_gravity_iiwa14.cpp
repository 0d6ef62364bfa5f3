// rtcheck-args: -- -I generated
// The runtime's joint-space PD controller with the generated iiwa14 gravity
// model, instantiated as an application would. Its step() reports nothing;
// the call through the gravity function pointer is unverified (the generated
// functions themselves are checked by the rtcheck_generated test).
#include "bondc/control/joint_pd_gravity.h"
#include "robots/iiwa14.h"

template class bondc::control::JointPdGravity<bondc::robots::iiwa14::kDof>;
