#pragma once
/// @file
/// The Simbody plant (validation/simbody_plant.h) behind the loop's Plant
/// interface: every call forwards to it. It refers to the plant, which
/// must outlive it.

#include "bondc/closedloop/plant.h"
#include "bondc/validation/simbody_plant.h"

namespace bondc::closedloop {

class SimbodyLoopPlant final : public Plant {
 public:
  explicit SimbodyLoopPlant(validation::SimbodyPlant& plant) : plant_(plant) {}

  void reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double t) override { plant_.reset(q, qd, t); }
  void set_joint_torques(const Eigen::VectorXd& tau) override { plant_.set_joint_torques(tau); }
  void advance_to(double t) override { plant_.advance_to(t); }
  double time() const override { return plant_.time(); }
  Eigen::VectorXd q() const override { return plant_.q(); }
  Eigen::VectorXd qd() const override { return plant_.qd(); }
  double current_kinetic_energy() const override { return plant_.current_kinetic_energy(); }
  double current_potential_energy() const override { return plant_.current_potential_energy(); }
  void engage_brakes(const Eigen::VectorXd& holding_torque, double slip_velocity) override {
    plant_.engage_brakes(holding_torque, slip_velocity);
  }
  int locked_joints() const override { return plant_.locked_joints(); }
  double brake_lock_energy() const override { return plant_.brake_lock_energy(); }

 private:
  validation::SimbodyPlant& plant_;
};

}  // namespace bondc::closedloop
