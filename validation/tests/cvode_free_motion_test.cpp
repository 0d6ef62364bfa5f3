// Free motion under gravity with zero torque: the generated dynamics
// (qdd = M(q)^-1 (-C(q, qd) qd - g(q) - D qd)) integrated by CVODE agree with
// the independent Simbody plant, and without damping conserve energy.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <cvode/cvode.h>
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "bondc/validation/closed_loop.h"
#include "robots.h"

namespace bondc::test {
namespace {

namespace iiwa = bondc::robots::iiwa14;
constexpr int kN = iiwa::kDof;

// dx/dt for x = (q, qd); `user` points to the joint damping D (diagonal).
int rhs(sunrealtype /*t*/, N_Vector x, N_Vector dx, void* user) {
  const iiwa::Vector& damping = *static_cast<const iiwa::Vector*>(user);
  const Eigen::Map<const Eigen::Matrix<double, 2 * kN, 1>> s(N_VGetArrayPointer(x));
  Eigen::Map<Eigen::Matrix<double, 2 * kN, 1>> ds(N_VGetArrayPointer(dx));
  const iiwa::Vector q = s.head<kN>();
  const iiwa::Vector qd = s.tail<kN>();
  ds.head<kN>() = qd;
  ds.tail<kN>() = iiwa::mass_matrix(q).llt().solve(
      -iiwa::coriolis_torques(q, qd) - iiwa::gravity_torques(q) - damping.cwiseProduct(qd));
  return 0;
}

// Integrates with CVODE (Adams, fixed-point iteration: the problem is not
// stiff) and returns q at t = k * dt, k = 0..steps.
std::vector<iiwa::Vector> cvode_trajectory(const iiwa::Vector& q0, const iiwa::Vector& qd0,
                                           iiwa::Vector damping, double dt, int steps,
                                           double tolerance) {
  SUNContext ctx = nullptr;
  EXPECT_EQ(SUNContext_Create(nullptr, &ctx), 0);
  N_Vector x = N_VNew_Serial(2 * kN, ctx);
  Eigen::Map<Eigen::Matrix<double, 2 * kN, 1>> s(N_VGetArrayPointer(x));
  s << q0, qd0;
  void* mem = CVodeCreate(CV_ADAMS, ctx);
  EXPECT_EQ(CVodeInit(mem, rhs, 0.0, x), CV_SUCCESS);
  EXPECT_EQ(CVodeSetUserData(mem, &damping), CV_SUCCESS);
  EXPECT_EQ(CVodeSStolerances(mem, tolerance, tolerance), CV_SUCCESS);
  EXPECT_EQ(CVodeSetMaxNumSteps(mem, 1000000), CV_SUCCESS);
  SUNNonlinearSolver nls = SUNNonlinSol_FixedPoint(x, 0, ctx);
  EXPECT_EQ(CVodeSetNonlinearSolver(mem, nls), CV_SUCCESS);
  std::vector<iiwa::Vector> out{q0};
  for (int k = 1; k <= steps; ++k) {
    sunrealtype t = 0.0;
    EXPECT_EQ(CVode(mem, k * dt, x, &t, CV_NORMAL), CV_SUCCESS);
    out.emplace_back(s.head<kN>());
  }
  CVodeFree(&mem);
  SUNNonlinSolFree(nls);
  N_VDestroy(x);
  SUNContext_Free(&ctx);
  return out;
}

struct ZeroTorque {
  using Vector = iiwa::Vector;
  void step(double /*t*/, const Vector& /*q*/, const Vector& /*qd*/, Vector& tau) noexcept {
    tau.setZero();
  }
};

// Acceptance threshold of issue 4: agreement within 1e-6 rad over 2 s. Both
// integrators run at 1e-10 relative accuracy, four orders tighter. The URDF's
// joint damping (0.5 N m s/rad) is on in both: without it the falling arm
// whips its light wrist (link 7: 0.001 kg m^2) to ~90 rad/s, and the
// trajectory becomes so sensitive that halving an RK4 step from 1e-4 s to
// 5e-5 s still moves q(2 s) by 2e-5 rad; with it the same test gives 1e-12.
TEST(FreeMotion, CvodeOnGeneratedDynamicsAgreesWithSimbody) {
  constexpr double kDt = 0.005;
  constexpr int kSteps = 400;  // 2 s
  iiwa::Vector q0, qd0;
  q0 << 0.3, 0.7, -0.4, -1.2, 0.5, 0.9, -0.2;
  qd0 << 0.5, -0.4, 0.6, 0.3, -0.8, 0.7, 1.0;
  iiwa::Vector damping;
  for (int i = 0; i < kN; ++i) {
    damping[i] = iiwa::kDamping[static_cast<std::size_t>(i)];
  }
  const std::vector<iiwa::Vector> q_cvode =
      cvode_trajectory(q0, qd0, damping, kDt, kSteps, 1e-10);

  validation::PlantOptions options;
  options.integrator_accuracy = 1e-10;
  options.joint_damping = true;
  std::string error;
  const auto plant = validation::SimbodyPlant::create(Iiwa14::kUrdf, options, error);
  ASSERT_NE(plant, nullptr) << error;
  plant->reset(q0, qd0);
  ZeroTorque controller;
  const validation::SimulationLog log =
      validation::run_closed_loop(plant.get()[0], controller, {kSteps * kDt, kDt});
  ASSERT_EQ(log.samples.size(), q_cvode.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < q_cvode.size(); ++k) {
    worst = std::max(worst, (q_cvode[k] - log.samples[k].q).cwiseAbs().maxCoeff());
  }
  std::printf("max |q_CVODE - q_Simbody| over 2 s: %.3e rad\n", worst);
  EXPECT_LE(worst, 1e-6);
}

// Energy drift of the CVODE solution of the generated dynamics, relative to
// the initial energy and to the largest kinetic energy (datum-free).
TEST(FreeMotion, CvodeOnGeneratedDynamicsConservesEnergy) {
  iiwa::Vector q0, qd0;
  q0 << 0.3, 0.7, -0.4, -1.2, 0.5, 0.9, -0.2;
  qd0 << 0.5, -0.4, 0.6, 0.3, -0.8, 0.7, 1.0;
  SUNContext ctx = nullptr;
  ASSERT_EQ(SUNContext_Create(nullptr, &ctx), 0);
  N_Vector x = N_VNew_Serial(2 * kN, ctx);
  Eigen::Map<Eigen::Matrix<double, 2 * kN, 1>> s(N_VGetArrayPointer(x));
  s << q0, qd0;
  void* mem = CVodeCreate(CV_ADAMS, ctx);
  iiwa::Vector no_damping = iiwa::Vector::Zero();
  ASSERT_EQ(CVodeInit(mem, rhs, 0.0, x), CV_SUCCESS);
  ASSERT_EQ(CVodeSetUserData(mem, &no_damping), CV_SUCCESS);
  ASSERT_EQ(CVodeSStolerances(mem, 1e-10, 1e-10), CV_SUCCESS);
  ASSERT_EQ(CVodeSetMaxNumSteps(mem, 1000000), CV_SUCCESS);
  SUNNonlinearSolver nls = SUNNonlinSol_FixedPoint(x, 0, ctx);
  ASSERT_EQ(CVodeSetNonlinearSolver(mem, nls), CV_SUCCESS);
  const auto energy = [&s](double& kinetic) {
    const iiwa::Vector q = s.head<kN>();
    const iiwa::Vector qd = s.tail<kN>();
    kinetic = 0.5 * qd.dot(iiwa::mass_matrix(q) * qd);
    return kinetic + iiwa::potential_energy(q);
  };
  double kinetic = 0.0;
  const double e0 = energy(kinetic);
  double drift = 0.0, kinetic_max = kinetic;
  for (int k = 1; k <= 400; ++k) {
    sunrealtype t = 0.0;
    ASSERT_EQ(CVode(mem, k * 0.005, x, &t, CV_NORMAL), CV_SUCCESS);
    drift = std::max(drift, std::fabs(energy(kinetic) - e0));
    kinetic_max = std::max(kinetic_max, kinetic);
  }
  CVodeFree(&mem);
  SUNNonlinSolFree(nls);
  N_VDestroy(x);
  SUNContext_Free(&ctx);
  std::printf("CVODE energy drift over 2 s: %.3e J, relative to E(0) %.3e, to max kinetic %.3e\n",
              drift, drift / std::fabs(e0), drift / kinetic_max);
  EXPECT_LE(drift / std::fabs(e0), 1e-8);
  EXPECT_LE(drift / kinetic_max, 1e-8);
}

}  // namespace
}  // namespace bondc::test
