#pragma once
/// @file
/// Umbrella header of bondc's spatial algebra (header-only, fixed-size Eigen,
/// noexcept, no heap allocation). Conventions: twists (v, w), wrenches (f, m),
/// transforms a_H_b as (a_R_b, a_p_b), adjoint as in eq. 3.4 of the
/// dissertation (Murray-Li-Sastry).

#include "bondc/spatial/adjoint.h"
#include "bondc/spatial/exp_log.h"
#include "bondc/spatial/se3.h"
#include "bondc/spatial/skew.h"
#include "bondc/spatial/twist.h"
#include "bondc/spatial/unit_quaternion.h"
#include "bondc/spatial/wrench.h"
