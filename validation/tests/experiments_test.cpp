// The experiment infrastructure of issue 6: the collision measurement
// device, brakes and the momentum observer in the Simbody plant, the
// trajectories of sec. 3.5, the RMSE of eq. (3.53), energy balances, and
// shortened runs of the experiments.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "bondc/control/joint_pd_gravity.h"
#include "bondc/control/momentum_observer.h"
#include "bondc/control/trajectory_circle.h"
#include "bondc/control/trajectory_line.h"
#include "bondc/experiments/collision_device.h"
#include "bondc/experiments/experiments.h"
#include "bondc/experiments/iiwa14_model.h"
#include "bondc/closedloop/engine.h"
#include "bondc/closedloop/environment.h"
#include "bondc/closedloop/simbody_loop_plant.h"
#include "bondc/experiments/metrics.h"

namespace bondc::test {
namespace {

namespace ex = bondc::experiments;
namespace iiwa = bondc::robots::iiwa14;
using Vector = iiwa::Vector;
constexpr const char* kUrdf = "models/robots/iiwa14.urdf";
constexpr double kPeriod = 0.005;

Vector f1_configuration() {
  Vector q;
  q << -15.80, 30.00, 24.23, -90.49, 6.48, -60.00, 36.48;
  return q * std::numbers::pi / 180.0;
}

ex::CollisionDevice make_device(double spring, const Eigen::Vector3d& surface,
                                const Eigen::Vector3d& normal) {
  ex::CollisionDeviceParams p;
  p.spring_stiffness = spring;
  p.surface_point = surface;
  p.normal = normal;
  return ex::CollisionDevice(p, "iiwa_link_ee", Eigen::Vector3d::Zero(),
                             [](const Eigen::VectorXd& q) { return iiwa::pose_iiwa_link_ee(Vector(q)); });
}

// Joint PD + gravity with the gain rule of simulation_test.cpp (the fastest
// linearised mode at 0.7 / T), M evaluated at `at`, plus `rotor` on the
// diagonal when the plant has rotors.
control::JointPdGravity<iiwa::kDof> pd_controller(const Vector& target, const Vector& at,
                                                 const Vector& rotor) {
  const iiwa::Matrix M = iiwa::mass_matrix(at) + iiwa::Matrix(rotor.asDiagonal());
  const Vector m = M.diagonal();
  const iiwa::Matrix S = m.cwiseSqrt().asDiagonal() * M.inverse() * m.cwiseSqrt().asDiagonal();
  const double l_max = Eigen::SelfAdjointEigenSolver<iiwa::Matrix>(S).eigenvalues().maxCoeff();
  const double w = 0.35 / (l_max * kPeriod);
  return control::JointPdGravity<iiwa::kDof>(&iiwa::gravity_torques, w * w * m, 2.0 * w * m,
                                             target);
}

// ---------------------------------------------------------------------------
// The device's force law.

// Spring and pad in series carry one force and their compliances add:
// delta(F) = F / k_s + d_pad(F). The device's force (a root of a quadratic in
// the pad compression) must invert that, for both springs of sec. 4.2.1.
TEST(CollisionDevice, ForceDeflectionIsTheSeriesSpringClosedForm) {
  for (const double ks : {ex::CollisionDeviceParams::kArmSpring, ex::CollisionDeviceParams::kHandSpring}) {
    const ex::CollisionDevice d = make_device(ks, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
    double worst = 0.0;
    for (double f = 0.01; f < 5000.0; f *= 1.37) {
      // The pad's own law inverts its compression.
      const double dp = d.pad_compression(f);
      EXPECT_NEAR(d.pad_force(dp), f, 1e-12 * f);
      const double delta = f / ks + dp;
      worst = std::max(worst, std::fabs(d.force(delta) - f) / f);
    }
    std::printf("k_s = %.0f N/m: worst relative force error %.2e\n", ks, worst);
    EXPECT_LT(worst, 1e-12);
  }
}

// Zero stiffness at first touch (the regularisation: force and slope are
// continuous at contact); the series stiffness 1 / (1/k_s + 1/k_pad'(d)) in
// between; the spring's stiffness once the pad bottoms out at its 10 mm.
TEST(CollisionDevice, StiffnessIsZeroAtTouchAndTendsToTheSpring) {
  const double ks = ex::CollisionDeviceParams::kArmSpring;
  const ex::CollisionDevice d = make_device(ks, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  const double h = d.params().pad_thickness;
  const double kp = d.params().pad_stiffness;
  EXPECT_EQ(d.force(0.0), 0.0);
  EXPECT_EQ(d.force(-1e-3), 0.0);
  // Slope at delta -> 0+: F ~ k_pad delta^2 / h.
  EXPECT_NEAR(d.force(1e-7) / 1e-7, kp * 1e-7 / h, 1e-3 * kp * 1e-7 / h);
  for (const double delta : {1e-3, 5e-3, 1e-2, 3e-2, 1e-1}) {
    const double step = 1e-8;
    const double k_fd = (d.force(delta + step) - d.force(delta - step)) / (2.0 * step);
    const double dp = d.series_pad_compression(delta);
    const double k_pad = kp * dp * (2.0 * h - dp) / ((h - dp) * (h - dp));
    const double k_series = 1.0 / (1.0 / ks + 1.0 / k_pad);
    EXPECT_NEAR(k_fd, k_series, 1e-5 * k_series) << "delta = " << delta;
    EXPECT_LT(dp, h);
  }
  // The series stiffness grows monotonically towards the spring's, from
  // below, as the pad bottoms out.
  double previous = 0.0;
  for (double delta = 1e-4; delta < 0.2; delta *= 1.2) {
    const double k = (d.force(delta + 1e-8) - d.force(delta - 1e-8)) / 2e-8;
    EXPECT_GT(k, previous) << "delta = " << delta;
    EXPECT_LT(k, ks);
    previous = k;
  }
}

// The stored energy is the integral of the force over the penetration
// (Simpson, 2000 intervals), and its derivative is the force.
TEST(CollisionDevice, EnergyIsTheWorkOfTheForce) {
  const ex::CollisionDevice d =
      make_device(ex::CollisionDeviceParams::kHandSpring, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  for (const double delta : {2e-3, 8e-3, 2.5e-2}) {
    const int n = 2000;
    const double hstep = delta / n;
    double sum = d.force(0.0) + d.force(delta);
    for (int i = 1; i < n; ++i) {
      sum += (i % 2 ? 4.0 : 2.0) * d.force(i * hstep);
    }
    const double work = sum * hstep / 3.0;
    EXPECT_NEAR(d.energy(delta), work, 1e-9 * work) << "delta = " << delta;
    const double e = 1e-7;
    EXPECT_NEAR((d.energy(delta + e) - d.energy(delta - e)) / (2.0 * e), d.force(delta),
                1e-6 * d.force(delta));
  }
}

// ---------------------------------------------------------------------------
// The device in closed loop, on the engine of bondc run.

struct ZeroTorque {
  using Vector = iiwa::Vector;
  void step(double, const Vector&, const Vector&, Vector& tau) noexcept { tau.setZero(); }
};

// The robot alone: the gravity and observer model of the engine.
std::shared_ptr<const validation::SimbodyPlant> robot_model() {
  std::string error;
  return validation::SimbodyPlant::create(kUrdf, {}, error);
}

// `Controller` (step(t, q, qd, tau)) behind the C interface, run by the
// engine on `plant` from its state.
template <class Controller>
ex::Table run_engine(validation::SimbodyPlant& plant, Controller& controller, closedloop::LoopSetup setup) {
  bondc_controller_abi abi{};
  abi.abi_version = BONDC_CONTROLLER_ABI_VERSION;
  abi.dof = iiwa::kDof;
  abi.step = [](void* self, double t, const double* q, const double* qd, double* tau, double*) {
    Vector out;
    static_cast<Controller*>(self)->step(t, Eigen::Map<const Vector>(q), Eigen::Map<const Vector>(qd), out);
    Eigen::Map<Vector>{tau} = out;
  };
  setup.period = kPeriod;
  closedloop::SimbodyLoopPlant loop_plant(plant);
  return closedloop::run_loop(loop_plant, *robot_model(), abi, &controller, setup).table;
}

// The observer's columns without a stop (and without brakes).
std::optional<closedloop::CollisionStop> observer_only() {
  return closedloop::CollisionStop{100.0, std::numeric_limits<double>::infinity(), {}, 0.01};
}

// The engine's device element: surface through `surface`, pushed along `normal`.
std::shared_ptr<const closedloop::EnvironmentElement> device_element(double spring, const Eigen::Vector3d& surface,
                                                                     const Eigen::Vector3d& normal) {
  closedloop::Scenario s;
  s.joint_limits = false;
  closedloop::Device d;
  d.link.value = "iiwa_link_ee";
  d.params = make_device(spring, surface, normal).params();
  s.devices.push_back(d);
  return closedloop::make_environment(s, robot_model(), iiwa::kDof, {}, {}).front();
}

// A plant with `device`, tight integrator accuracy (1e-10), at rest at q0.
std::unique_ptr<validation::SimbodyPlant> plant_with_device(
    const std::shared_ptr<const closedloop::EnvironmentElement>& device, const Vector& q0) {
  validation::PlantOptions options;
  options.integrator_accuracy = 1e-10;
  options.external_forces = {device};
  std::string error;
  auto plant = validation::SimbodyPlant::create(kUrdf, options, error);
  if (plant) {
    plant->reset(Eigen::VectorXd(q0), Eigen::VectorXd::Zero(7));
  }
  return plant;
}

// The iiwa, without torque, falls under gravity onto the device placed 2 cm
// below its flange: kinetic + gravitational + device energy is conserved
// (the device is elastic), while the device stores a large share of it.
TEST(CollisionDevice, FreeFallOntoTheDeviceConservesEnergy) {
  const Vector q0 = f1_configuration();
  const Eigen::Vector3d p0 = iiwa::pose_iiwa_link_ee(q0).p;
  const auto device =
      device_element(ex::CollisionDeviceParams::kArmSpring, p0 - Eigen::Vector3d(0, 0, 0.02), -Eigen::Vector3d::UnitZ());
  const auto plant = plant_with_device(device, q0);
  ASSERT_NE(plant, nullptr);
  ZeroTorque controller;
  closedloop::LoopSetup loop;
  loop.duration = 1.0;
  loop.environment = {device};
  const ex::Table t = run_engine(*plant, controller, loop);
  const std::vector<double> energy = t.column("environment_energy");
  const double e_max = *std::max_element(energy.begin(), energy.end());
  double drift = 0.0;
  for (const double b : t.column("plant_balance")) {
    drift = std::max(drift, std::fabs(b));
  }
  const std::vector<double> kinetic = t.column("kinetic");
  const double t_max = *std::max_element(kinetic.begin(), kinetic.end());
  std::printf("max device energy %.4f J, max kinetic %.4f J, energy drift %.3e J\n", e_max,
              t_max, drift);
  EXPECT_GT(e_max, 0.1);  // the device was really compressed
  EXPECT_LT(drift, 1e-8 * t_max);
}

// A passive controller (joint PD + gravity compensation) pushes the flange
// 5 cm into the hand device. The plant's energy (kinetic, gravitational,
// device) changes exactly by the work of the held torques, and the robot
// comes to rest where the device's force balances the PD spring.
TEST(CollisionDevice, DeviceEnergyIsAccountedInAPassiveClosedLoop) {
  const Vector q0 = f1_configuration();
  const spatial::SE3 X0 = iiwa::pose_iiwa_link_ee(q0);
  // A target 5 cm along -x in joint space: q0 + J^+ (-0.05 e_x).
  const iiwa::Jacobian J = iiwa::hybrid_jacobian_iiwa_link_ee(q0);
  const Eigen::Matrix<double, 3, 7> Jv = J.topRows<3>();
  const Vector target = q0 + Jv.transpose() * (Jv * Jv.transpose()).inverse() *
                                 Eigen::Vector3d(-0.05, 0.0, 0.0);
  const auto device =
      device_element(ex::CollisionDeviceParams::kHandSpring, X0.p - Eigen::Vector3d(0.01, 0, 0), -Eigen::Vector3d::UnitX());
  const auto plant = plant_with_device(device, q0);
  ASSERT_NE(plant, nullptr);
  auto controller = pd_controller(target, q0, Vector::Zero());
  closedloop::LoopSetup loop;
  loop.duration = 3.0;
  loop.environment = {device};
  const ex::Table t = run_engine(*plant, controller, loop);
  double drift = 0.0;
  for (const double b : t.column("plant_balance")) {
    drift = std::max(drift, std::fabs(b));
  }
  const std::vector<double> work = t.column("plant_work");
  const double work_scale = std::fabs(*std::max_element(work.begin(), work.end(),
                                                        [](double a, double b) { return std::fabs(a) < std::fabs(b); }));
  const double e_end = t.column("environment_energy").back();
  std::printf("device energy at the end %.4f J, max |work| %.4f J, balance drift %.3e J\n",
              e_end, work_scale, drift);
  EXPECT_GT(e_end, 0.0);  // the robot rests pressed into the device
  EXPECT_LT(drift, 1e-6 * work_scale);
  // At rest, the PD torque balances the device's force through J^T.
  const Vector q = Eigen::Map<const Vector>(&t.rows.back()[1]);
  const Vector qd = Eigen::Map<const Vector>(&t.rows.back()[8]);
  EXPECT_LT(qd.norm(), 1e-3);
  const double force = t.column("contact_force").back();
  const Vector tau_pd = Eigen::Map<const Vector>(&t.rows.back()[15]) - iiwa::gravity_torques(q);
  const Vector tau_device =
      iiwa::hybrid_jacobian_iiwa_link_ee(q).topRows<3>().transpose() * Eigen::Vector3d(force, 0, 0);
  EXPECT_LT((tau_pd + tau_device).norm(), 1e-2 * tau_device.norm());
}

// ---------------------------------------------------------------------------
// Brakes and the momentum observer.

// Brakes engaged on a moving robot (drives off): the mechanical energy never
// increases (what leaves is dissipated by the slipping brakes or removed by
// the locks), every joint comes to rest and locks, and then nothing moves.
TEST(Brakes, DissipateAndLockEveryJoint) {
  std::string error;
  validation::PlantOptions options;
  options.reflected_inertia = Eigen::Map<const Eigen::VectorXd>(ex::kAssumedReflectedInertia.data(), 7);
  const auto plant = validation::SimbodyPlant::create(kUrdf, options, error);
  ASSERT_NE(plant, nullptr) << error;
  Vector qd;
  qd << 0.5, -0.4, 0.6, 0.3, -0.8, 0.7, 1.0;
  plant->reset(Eigen::VectorXd(f1_configuration()), Eigen::VectorXd(qd));
  plant->engage_brakes(Eigen::Map<const Eigen::VectorXd>(iiwa::kEffortLimits.data(), 7), 0.01);
  ZeroTorque controller;
  closedloop::LoopSetup loop;
  loop.duration = 0.5;
  loop.collision_stop = observer_only();  // for the brake columns
  const ex::Table t = run_engine(*plant, controller, loop);
  const std::vector<double> balance = t.column("plant_balance");
  const double e0 = t.rows.front()[static_cast<std::size_t>(t.index("kinetic"))];
  for (std::size_t k = 1; k < balance.size(); ++k) {
    // Dissipated energy grows (to the integrator's accuracy, relative to E0).
    EXPECT_GE(balance[k] - balance[k - 1], -1e-8 * e0) << "t = " << t.rows[k][0];
  }
  EXPECT_EQ(plant->locked_joints(), 7);
  for (int i = 1; i <= 7; ++i) {
    EXPECT_EQ(t.column("qd_" + std::to_string(i)).back(), 0.0);
  }
  const std::vector<double> locked = t.column("locked_joints");
  const std::size_t all = static_cast<std::size_t>(std::find(locked.begin(), locked.end(), 7.0) - locked.begin());
  ASSERT_LT(all, t.rows.size());
  std::printf("all joints locked after %.3f s, E0 = %.3f J, lock loss %.2e J\n", t.rows[all][0],
              e0, plant->brake_lock_energy());
  for (std::size_t k = all; k < t.rows.size(); ++k) {
    for (int i = 1; i <= 7; ++i) {
      EXPECT_EQ(t.rows[k][static_cast<std::size_t>(i)], t.rows[all][static_cast<std::size_t>(i)]);
    }
  }
  // Zeroing u_j (|u_j| < 2 v_s) changes T = 1/2 u^T M u by at most
  // |u_j| |p_j| + 1/2 M_jj u_j^2, and |p_j| = |e_j^T M u| <= sqrt(M_jj 2 T)
  // <= sqrt(2 M_jj E0) (Cauchy-Schwarz). M at q0 (the robot moves a few
  // mrad before it locks), rotors included.
  const Vector q0 = f1_configuration();
  double bound = 0.0;
  for (int j = 0; j < 7; ++j) {
    const double mjj = iiwa::mass_matrix(q0)(j, j) + ex::kAssumedReflectedInertia[static_cast<std::size_t>(j)];
    bound += 0.02 * std::sqrt(2.0 * mjj * e0) + 0.5 * mjj * 0.02 * 0.02;
  }
  EXPECT_LT(std::fabs(plant->brake_lock_energy()), bound);
}

// The observer's C(q, qd)^T qd from the engine's reference model (Simbody,
// M' by a central difference) against the generated iiwa code's exact one,
// on random states: 1e-11 relative, as simbody_plant.h states, with margin.
TEST(MomentumObserver, SimbodyCoriolisTransposeIsTheGeneratedOne) {
  const auto robot = robot_model();
  ASSERT_NE(robot, nullptr);
  std::srand(7);
  double worst = 0.0;
  for (int k = 0; k < 20; ++k) {
    const Vector q = Vector::Random() * 2.0, qd = Vector::Random() * 1.5;
    const Vector exact = ex::Iiwa14Model::coriolis_transpose(q, qd);
    const Vector simbody = robot->coriolis_transpose(Eigen::VectorXd(q), Eigen::VectorXd(qd));
    worst = std::max(worst, (simbody - exact).norm() / exact.norm());
  }
  std::printf("C^T qd, Simbody against the generated code: %.2e relative at worst\n", worst);
  EXPECT_LT(worst, 1e-9);
  EXPECT_EQ(robot->coriolis_transpose(Eigen::VectorXd(f1_configuration()), Eigen::VectorXd::Zero(7)).norm(), 0.0);
}

// A constant external torque on joint 2 while a PD holds the robot: at rest
// the observer's fixed point is the external torque exactly, and before
// that it follows r' = K_O (tau_ext - r).
struct ConstantJointTorque final : validation::ExternalForceElement {
  Eigen::VectorXd tau;
  void apply(double, const Eigen::VectorXd&, const Eigen::VectorXd&,
             validation::ExternalLoads& loads) const override {
    loads.joint_torques = tau;
  }
};

TEST(MomentumObserver, EstimatesAConstantExternalTorque) {
  auto push = std::make_shared<ConstantJointTorque>();
  push->tau = Eigen::VectorXd::Zero(7);
  push->tau[1] = 15.0;
  push->tau[3] = -6.0;
  validation::PlantOptions options;
  options.external_forces = {push};
  std::string error;
  const auto plant = validation::SimbodyPlant::create(kUrdf, options, error);
  ASSERT_NE(plant, nullptr) << error;
  const Vector q0 = f1_configuration();
  plant->reset(Eigen::VectorXd(q0), Eigen::VectorXd::Zero(7));
  auto controller = pd_controller(q0, q0, Vector::Zero());
  closedloop::LoopSetup loop;
  loop.duration = 4.0;
  loop.collision_stop = observer_only();
  const ex::Table t = run_engine(*plant, controller, loop);
  Vector r_end;
  for (int i = 0; i < 7; ++i) {
    r_end[i] = t.rows.back()[static_cast<std::size_t>(t.index("tau_ext_" + std::to_string(i + 1)))];
  }
  const Vector qd = Eigen::Map<const Vector>(&t.rows.back()[8]);
  std::printf("estimate at rest (|qd| = %.1e): %s\n", qd.norm(),
              [&] { std::ostringstream s; s << r_end.transpose(); return s.str(); }().c_str());
  EXPECT_LT((r_end - Vector(push->tau)).norm(), 1e-3);
}

// ---------------------------------------------------------------------------
// Trajectories of sec. 3.5.

TEST(LineTrajectory, AmplitudePeriodAndContinuity) {
  const Eigen::Vector3d p0(0.5, -0.1, 0.6);
  const Eigen::Matrix3d R0 = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const control::LineTrajectory line = control::LineTrajectory::experiment1(p0, R0);
  EXPECT_DOUBLE_EQ(line.duration(), 18.0);
  // Extremes: start, A = 0.15 m at 3 s, 9 s, 15 s; back at 6 s, 12 s, 18 s.
  for (int k = 0; k <= 6; ++k) {
    const control::CartesianReference r = line.at(3.0 * k);
    const double expected = (k % 2 == 1) ? 0.15 : 0.0;
    EXPECT_NEAR((r.p - p0).x(), expected, 1e-15) << "t = " << 3.0 * k;
    EXPECT_NEAR(r.v.norm(), 0.0, 1e-15);
  }
  double reach = 0.0;
  for (double t = -1.0; t < 20.0; t += 0.001) {
    const control::CartesianReference r = line.at(t);
    reach = std::max(reach, (r.p - p0).norm());
    EXPECT_NEAR((r.p - p0).y(), 0.0, 1e-15);
    EXPECT_NEAR((r.p - p0).z(), 0.0, 1e-15);
    EXPECT_TRUE(r.R.isApprox(R0, 0.0) || r.R == R0);
    EXPECT_EQ(r.w.norm(), 0.0);
    // Period 6 s within the motion.
    if (t > 0.0 && t + 6.0 < line.duration()) {
      EXPECT_NEAR((line.at(t + 6.0).p - r.p).norm(), 0.0, 1e-14);
    }
    // Velocity and acceleration are the derivatives (central differences,
    // away from the acceleration's jumps at the start and the end).
    const double e = 1e-5;
    if (std::fabs(t) < 2 * e || std::fabs(t - line.duration()) < 2 * e) {
      continue;
    }
    EXPECT_NEAR((line.at(t + e).p - line.at(t - e).p).x() / (2 * e), r.v.x(), 1e-8);
    EXPECT_NEAR((line.at(t + e).v - line.at(t - e).v).x() / (2 * e), r.a.x(), 1e-6);
  }
  EXPECT_NEAR(reach, 0.15, 1e-6);
  // Continuity at the start and the end of the motion (pose and velocity).
  for (const double t : {0.0, 18.0}) {
    EXPECT_NEAR((line.at(t + 1e-9).p - line.at(t - 1e-9).p).norm(), 0.0, 1e-12);
    EXPECT_NEAR((line.at(t + 1e-9).v - line.at(t - 1e-9).v).norm(), 0.0, 1e-9);
  }
}

TEST(CircleTrajectory, DiameterPeriodAndContinuity) {
  const Eigen::Vector3d p0(0.45, 0.2, 0.5);
  const Eigen::Matrix3d R0 = Eigen::Matrix3d::Identity();
  const control::CircleTrajectory circle = control::CircleTrajectory::experiment2(p0, R0);
  EXPECT_DOUBLE_EQ(circle.duration(), 20.0);
  EXPECT_NEAR((circle.centre() - p0).norm(), 0.035, 1e-15);
  const double speed = std::numbers::pi * 0.07 / 5.0;
  double min_r = 1.0;
  double max_r = 0.0;
  for (double t = 0.001; t < 20.0; t += 0.0137) {
    const control::CartesianReference r = circle.at(t);
    const double radius = (r.p - circle.centre()).norm();
    min_r = std::min(min_r, radius);
    max_r = std::max(max_r, radius);
    EXPECT_NEAR(r.p.z(), p0.z(), 1e-15);  // horizontal plane
    EXPECT_NEAR(r.v.norm(), speed, 1e-14);
    EXPECT_NEAR(r.v.dot(r.p - circle.centre()), 0.0, 1e-15);
    if (t + 5.0 < 20.0) {
      EXPECT_NEAR((circle.at(t + 5.0).p - r.p).norm(), 0.0, 1e-14);  // period 5 s
    }
    const double e = 1e-6;
    EXPECT_NEAR((circle.at(t + e).p - circle.at(t - e).p).norm() / (2 * e), speed, 1e-8);
    EXPECT_NEAR(((circle.at(t + e).v - circle.at(t - e).v) / (2 * e) - r.a).norm(), 0.0, 1e-6);
    EXPECT_EQ(r.R, R0);
  }
  EXPECT_NEAR(min_r, 0.035, 1e-15);
  EXPECT_NEAR(max_r, 0.035, 1e-15);
  // Diameter 0.07 m: the point opposite the start, half a turn in.
  EXPECT_NEAR((circle.at(2.5).p - p0).norm(), 0.07, 1e-15);
  // Position continuous at start and end; the start point after every turn.
  for (const double t : {0.0, 5.0, 10.0, 15.0, 20.0}) {
    EXPECT_NEAR((circle.at(t + 1e-9).p - circle.at(t - 1e-9).p).norm(), 0.0, 1e-9);
    EXPECT_NEAR((circle.at(t).p - p0).norm(), 0.0, 1e-15);
  }
}

// ---------------------------------------------------------------------------
// Metrics.

TEST(Metrics, RmseIsEquation353) {
  EXPECT_EQ(ex::rmse({}), 0.0);
  const std::vector<double> constant(10, 0.25);
  EXPECT_DOUBLE_EQ(ex::rmse(constant), 0.25);
  const std::vector<double> e = {3.0, 4.0};
  EXPECT_DOUBLE_EQ(ex::rmse(e), std::sqrt(12.5));
  // A sine's RMSE over whole periods is its amplitude / sqrt(2).
  std::vector<double> s;
  for (int k = 0; k < 1000; ++k) {
    s.push_back(std::fabs(2.0 * std::sin(2.0 * std::numbers::pi * k / 100.0)));
  }
  EXPECT_NEAR(ex::rmse(s), 2.0 / std::sqrt(2.0), 1e-12);
}

TEST(Metrics, EnergyBalanceSumsSuppliedMinusStored) {
  const std::vector<double> supplied = {1.0, 0.5, -0.25};
  const std::vector<double> storage = {2.0, 2.5, 2.75, 2.0};
  const std::vector<double> b = ex::energy_balance(supplied, storage);
  ASSERT_EQ(b.size(), 4u);
  EXPECT_DOUBLE_EQ(b[0], 0.0);
  EXPECT_DOUBLE_EQ(b[1], 1.0 - 0.5);
  EXPECT_DOUBLE_EQ(b[2], 1.5 - 0.75);
  EXPECT_DOUBLE_EQ(b[3], 1.25 - 0.0);
  // Work of a held torque: tau . dq.
  Eigen::VectorXd tau(2), a(2), c(2);
  tau << 2.0, -1.0;
  a << 0.1, 0.2;
  c << 0.4, -0.3;
  EXPECT_DOUBLE_EQ(ex::held_torque_work(tau, a, c), 2.0 * 0.3 + 0.5);
}

// ---------------------------------------------------------------------------
// Shortened experiments.

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs of `duration` s (<= 0: the file's) without plots, on the scenario
// files of the source tree (the tests run in its root).
ex::ExperimentOptions options_for(double duration) {
  ex::ExperimentOptions options;
  options.duration = duration;
  options.plots = false;
  options.scenario_dir = "models/scenarios";
  return options;
}

// A shortened run of experiment `name` without plots.
ex::ExperimentResult shortened(const char* name, double duration) {
  return ex::run_experiment(name, options_for(duration));
}

// ch4-collision up to 0.6 s after contact (2.7 s): no stop in free motion,
// the stop after contact, the brakes dissipate and lock the robot, after
// which the device holds the quasi-static force; two runs are identical.
TEST(Experiments, Ch4CollisionClassicalStop) {
  const ex::ExperimentResult r = shortened("ch4-collision", 2.7);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.runs.size(), 2u);
  ASSERT_EQ(r.runs[0].name, "classical_stop");
  const ex::Table& t = r.runs[0].table;
  const std::vector<double> force = t.column("contact_force");
  const std::vector<double> stopped = t.column("stopped");
  const std::vector<double> tau_ext = t.column("tau_ext_max");
  const std::vector<double> locked = t.column("locked_joints");
  const std::vector<double> balance = t.column("plant_balance");
  const auto at = [](const std::vector<double>& v, double x) {
    return static_cast<std::size_t>(std::find(v.begin(), v.end(), x) - v.begin());
  };
  const std::size_t contact = static_cast<std::size_t>(
      std::find_if(force.begin(), force.end(), [](double f) { return f > 0.0; }) - force.begin());
  const std::size_t stop = at(stopped, 1.0);
  const std::size_t all = at(locked, 7.0);
  ASSERT_LT(contact, force.size());
  ASSERT_LT(stop, force.size());
  ASSERT_LT(all, force.size());
  EXPECT_GE(stop, contact);  // never a false stop in free motion
  for (std::size_t k = 0; k < contact; ++k) {
    EXPECT_LT(tau_ext[k], 20.0);
  }
  const double peak = *std::max_element(force.begin(), force.end());
  std::printf("contact %.3f s, stop %.3f s, all locked %.3f s, peak %.2f N, end %.2f N\n",
              t.rows[contact][0], t.rows[stop][0], t.rows[all][0], peak, force.back());
  // Before the stop the plant's energy changes by the held torques' work.
  const double scale = std::fabs(t.column("plant_work")[stop]);
  for (std::size_t k = 0; k < stop; ++k) {
    EXPECT_LT(std::fabs(balance[k]), 1e-6 * scale);
  }
  // After it the brakes only dissipate.
  for (std::size_t k = stop + 1; k < balance.size(); ++k) {
    EXPECT_GE(balance[k] - balance[k - 1], -1e-9 * scale);
  }
  // Locked: the device keeps its force (quasi-static, no release).
  for (std::size_t k = all; k < force.size(); ++k) {
    EXPECT_EQ(force[k], force[all]);
  }
  EXPECT_LE(force.back(), peak);

  // Determinism: two runs write byte-identical CSVs.
  ex::ExperimentOptions options = options_for(2.7);
  const auto dir = std::filesystem::temp_directory_path() / "bondc_experiments_test";
  std::filesystem::remove_all(dir);
  std::string warning;
  for (const char* sub : {"a", "b"}) {
    options.out_dir = (dir / sub).string();
    const ex::ExperimentResult again = ex::run_experiment("ch4-collision", options);
    ASSERT_TRUE(ex::write_experiment(again, options, warning).empty());
  }
  EXPECT_EQ(slurp(dir / "a" / "classical_stop.csv"), slurp(dir / "b" / "classical_stop.csv"));
  EXPECT_EQ(slurp(dir / "a" / "energy_budget.csv"), slurp(dir / "b" / "energy_budget.csv"));
  EXPECT_EQ(slurp(dir / "a" / "summary.md"), slurp(dir / "b" / "summary.md"));
  EXPECT_FALSE(slurp(dir / "a" / "classical_stop.csv").empty());
  std::filesystem::remove_all(dir);
}

// ch4-collision with the energy budget (sec. 4.3.4): the controlled energy
// stays within L_max, and the quasi-static force below the bound the budget
// implies, sqrt(2 k L_max) for the stiffness k = 1500 N/m along the push, and
// below the classical stop's (which brakes the arm wherever it is).
TEST(Experiments, Ch4EnergyBudgetBoundsTheEnergyAndTheForce) {
  const ex::ExperimentResult r = shortened("ch4-collision", 3.5);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.runs.size(), 2u);
  ASSERT_EQ(r.runs[1].name, "energy_budget");
  const double L_max = 0.52;
  const std::vector<double> l_c = r.runs[1].table.column("tm_l_c");
  ASSERT_FALSE(l_c.empty());
  const double l_c_max = *std::max_element(l_c.begin(), l_c.end());
  auto quasi_static = [](const ex::Table& t) {
    const std::vector<double> time = t.column("t"), force = t.column("contact_force");
    const auto contact = std::size_t(std::find_if(force.begin(), force.end(), [](double f) { return f > 0.0; }) -
                                     force.begin());
    if (contact >= force.size()) return std::nan("");
    const std::size_t k = ex::first_sample_at(time, time[contact] + 0.5);
    return k < force.size() ? force[k] : std::nan("");
  };
  const double budget_force = quasi_static(r.runs[1].table), classical_force = quasi_static(r.runs[0].table);
  const double bound = std::sqrt(2.0 * 1500.0 * L_max);
  std::printf("ch4 energy budget: max L_c %.4f J (L_max %.2f J); quasi-static force %.2f N (bound %.2f N, "
              "classical %.2f N)\n", l_c_max, L_max, budget_force, bound, classical_force);
  EXPECT_LE(l_c_max, 1.01 * L_max);
  ASSERT_TRUE(std::isfinite(budget_force)) << "no contact within the run";
  EXPECT_LT(budget_force, bound);
  EXPECT_LT(budget_force, classical_force);
}

// ch3-line and ch3-circle, 1 s each: without brakes and device the plant's
// energy changes exactly by the work of the held torques, and the
// controller's telemetry is logged.
TEST(Experiments, Ch3RunsAccountThePlantEnergy) {
  for (const char* name : {"ch3-line", "ch3-circle"}) {
    const ex::ExperimentResult r = shortened(name, 1.0);
    ASSERT_TRUE(r.error.empty()) << r.error;
    const ex::Table& t = r.runs.at(0).table;
    EXPECT_EQ(t.rows.size(), 201u);
    ASSERT_GE(t.index("tm_e_flange"), 0);
    ASSERT_GE(t.index("controller_balance"), 0);
    double worst = 0.0;
    for (const double b : t.column("plant_balance")) {
      worst = std::max(worst, std::fabs(b));
    }
    const std::vector<double> kinetic = t.column("kinetic");
    const double t_max = *std::max_element(kinetic.begin(), kinetic.end());
    std::printf("%s: max kinetic %.4f J, plant balance drift %.3e J\n", name, t_max, worst);
    EXPECT_GT(t_max, 0.0);
    EXPECT_LT(worst, 1e-6 * t_max);
  }
}

// ch3-line, one stroke (3 s): the nullspace projection keeps the elbow
// task out of the main task's accelerations (eq. 3.58), and impedance
// shaping softens the elbow where it conflicts with the flange (eq. 3.60),
// so with either the flange follows its line better than under
// superposition (sec. 3.5.1, fig. 3.12b), at the cost of the elbow.
TEST(Experiments, Ch3LinePriorityImprovesTheMainTask) {
  const ex::ExperimentResult r = shortened("ch3-line", 3.0);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.runs.size(), 4u);
  ASSERT_EQ(r.runs[0].name, "superposition");
  ASSERT_EQ(r.runs[1].name, "nullspace_projection");
  ASSERT_EQ(r.runs[2].name, "impedance_shaping");
  double flange[3], elbow[3];
  for (int k = 0; k < 3; ++k) {
    flange[k] = ex::rmse(r.runs[std::size_t(k)].table.column("tm_e_flange"));
    elbow[k] = ex::rmse(r.runs[std::size_t(k)].table.column("tm_e_elbow"));
  }
  std::printf("ch3-line 3 s: flange RMSE %.2f / %.2f / %.2f mm (superposition / nullspace / shaping); "
              "elbow %.2f / %.2f / %.2f mm\n",
              1e3 * flange[0], 1e3 * flange[1], 1e3 * flange[2], 1e3 * elbow[0], 1e3 * elbow[1], 1e3 * elbow[2]);
  EXPECT_LT(flange[1], flange[0]);
  EXPECT_LT(flange[2], flange[0]);
}

// ch3-circle, one turn (5 s), one run of the five controllers for two
// findings. With the hierarchical passivity check the shaping controller's
// energy balance over its two ports (the robot's and the trajectory's) never
// goes negative (sec. 3.4.6, fig. 3.18); without it the run reports whatever
// happens. With the plain task torques J^T F the nullspace projection does
// not follow the circle (table F.2's gains had to be reduced, sec. 3.5.2);
// with the dynamic decoupling of eq. (3.63) it does, better than
// superposition (fig. 3.15: -51 % on the main task).
TEST(Experiments, Ch3CircleCheckedShapingIsPassiveAndDecouplingStabilisesTheProjection) {
  const ex::ExperimentResult r = shortened("ch3-circle", 5.0);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.runs.size(), 5u);
  ASSERT_EQ(r.runs[0].name, "superposition");
  ASSERT_EQ(r.runs[1].name, "nullspace_projection");
  ASSERT_EQ(r.runs[2].name, "impedance_shaping");
  ASSERT_EQ(r.runs[3].name, "impedance_shaping_unchecked");
  ASSERT_EQ(r.runs[4].name, "nullspace_projection_decoupled");
  auto min_balance = [](const ex::Table& t) {
    const std::vector<double> b = t.column("controller_balance");
    return *std::min_element(b.begin(), b.end());
  };
  const double checked = min_balance(r.runs[2].table), unchecked = min_balance(r.runs[3].table);
  std::printf("ch3-circle 5 s: min controller balance %.3e J (checked), %.3e J (unchecked)\n", checked, unchecked);
  EXPECT_GE(checked, -1e-6);
  double flange[3];
  for (int k = 0; k < 2; ++k) flange[k] = ex::rmse(r.runs[std::size_t(k)].table.column("tm_e_flange"));
  flange[2] = ex::rmse(r.runs[4].table.column("tm_e_flange"));
  std::printf("ch3-circle 5 s: flange RMSE %.2f / %.2f / %.2f mm (superposition / nullspace / decoupled)\n",
              1e3 * flange[0], 1e3 * flange[1], 1e3 * flange[2]);
  EXPECT_LT(flange[2], flange[0]);
  EXPECT_LT(flange[2], flange[1]);
}

}  // namespace
}  // namespace bondc::test
