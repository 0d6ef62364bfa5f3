#pragma once
/// @file
/// The plant of engine = "cvode": the robot's own bond graph
/// (plant_model.h), state x = (q, p), p = M(q) q', integrated by CVODE
/// (BDF, dense Newton) from one control cycle to the next with the held
/// torques as the model's inputs. The instance lives as long as the plant;
/// CVodeReInit restarts its history at a reset and whenever the held
/// torques change (their jump is a kink of the solution, which a multistep
/// method must not integrate across), and CVodeSetStopTime keeps every
/// step inside the cycle.
///
/// Read from the model: q from the states, q' = M(q)^-1 p as the flow of
/// the drive's port, the kinetic energy 1/2 p^T q', the potential energy
/// H - kinetic (the model's gravitational energy U_g(q)). A reset to
/// (q, q') sets p = M(q) q', with M(q)^-1 read column by column from the
/// drive's flow at unit momenta.

#include <memory>
#include <string>

#include "bondc/closedloop/plant.h"
#include "bondc/closedloop/plant_model.h"

namespace bondc::closedloop {

class CvodePlant final : public Plant {
 public:
  /// The plant of `model` with viscous joint friction `friction` (N m s/rad
  /// or N s/m per joint; the model's parameters), relative tolerance
  /// `accuracy` and absolute tolerance 1e-3 accuracy (q in rad, p in
  /// N m s: both of order one). Nullptr with `error` set when the model is
  /// not a plant of plant_model.h.
  [[nodiscard]] static std::unique_ptr<CvodePlant> create(PlantModel model, const Eigen::VectorXd& friction,
                                                          double accuracy, std::string& error);
  ~CvodePlant() override;

  void reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double t) override;
  void set_joint_torques(const Eigen::VectorXd& tau) override;
  void advance_to(double t) override;
  double time() const override;
  Eigen::VectorXd q() const override;
  Eigen::VectorXd qd() const override;
  double current_kinetic_energy() const override;
  double current_potential_energy() const override;
  /// Throws std::logic_error: the bond graph has no brakes (the scenario
  /// loader refuses them with engine = "cvode").
  void engage_brakes(const Eigen::VectorXd& holding_torque, double slip_velocity) override;
  int locked_joints() const override { return 0; }
  double brake_lock_energy() const override { return 0.0; }

 private:
  struct Impl;
  explicit CvodePlant(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace bondc::closedloop
