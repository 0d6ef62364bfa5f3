// rtcheck-args: --entry bondc::spatial::*
// Every function of the runtime's spatial algebra (SE(3), twists, wrenches,
// adjoints, exp/log, quaternions) as an entry point.
#include "bondc/spatial.h"
