#pragma once
/// @file
/// The controlled energy L_c of a closed-loop log (eq. 4.8), the quantity
/// chapter 4's budget bounds, read the same way for a controller with a
/// budget and one without, so that the two can be compared: an energy
/// budget's telemetry `l_c` (T + kappa U), else `robot_kinetic` +
/// `tm_storage` (T + U, what a budget would have had to bound).

#include <vector>

#include "bondc/experiments/table.h"

namespace bondc::closedloop {

/// L_c at every logged cycle while the controller drives the robot (up to
/// the cycle a collision stop switched the drives off, which the `stopped`
/// column marks: from then on the controller's energy acts on nothing).
/// Empty when the log has neither reading.
std::vector<double> controlled_energy(const experiments::Table& log);

}  // namespace bondc::closedloop
