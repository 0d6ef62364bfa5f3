#pragma once
/// @file
/// A generated ch3 controller whose trajectory (line or circle) starts at
/// the flange's position at q0: the models' parameters x0, y0, z0 give it to
/// 1e-6 m only.

#include "bondc/experiments/iiwa14_model.h"

namespace bondc::experiments {

/// `Controller` (a class generated from models/bondgraphs/controllers/ch3_*)
/// with x0, y0, z0 set to the flange's position at q0.
template <class Controller>
Controller starting_at(const Iiwa14Model::Vector& q0) {
  typename Controller::Params p;
  const spatial::SE3 X0 = Iiwa14Model::flange_pose(q0);
  p.x0 = X0.p.x();
  p.y0 = X0.p.y();
  p.z0 = X0.p.z();
  return Controller(p);
}

}  // namespace bondc::experiments
