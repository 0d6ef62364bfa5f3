// The Simbody plant in simulation: energy conservation of free motion, the
// closed-loop runner with CSV logging, and the joint-space PD + gravity
// compensation controller holding the iiwa.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "bondc/control/joint_pd_gravity.h"
#include "bondc/robot/urdf_loader.h"
#include "bondc/validation/closed_loop.h"
#include "robots.h"

namespace bondc::test {
namespace {

namespace iiwa = bondc::robots::iiwa14;

// A controller that applies no torque: free motion.
struct ZeroTorque {
  using Vector = iiwa::Vector;
  void step(double /*t*/, const Vector& /*q*/, const Vector& /*qd*/, Vector& tau) noexcept {
    tau.setZero();
  }
};

iiwa::Vector test_configuration() {
  iiwa::Vector q;
  q << 0.3, 0.7, -0.4, -1.2, 0.5, 0.9, -0.2;
  return q;
}

// Free motion under gravity with zero torque and no damping conserves
// kinetic + potential energy. Acceptance threshold of issue 4: drift below
// 1e-8 relative over 2 s. The integrator accuracy is set two orders tighter
// (1e-10), the "tight accuracy" the check calls for.
TEST(SimbodyPlant, FreeMotionConservesEnergy) {
  validation::PlantOptions options;
  options.integrator_accuracy = 1e-10;
  std::string error;
  const auto plant = validation::SimbodyPlant::create(Iiwa14::kUrdf, options, error);
  ASSERT_NE(plant, nullptr) << error;
  iiwa::Vector qd;
  qd << 0.5, -0.4, 0.6, 0.3, -0.8, 0.7, 1.0;
  plant->reset(test_configuration(), qd);
  ZeroTorque controller;
  const validation::SimulationLog log =
      validation::run_closed_loop(plant.get()[0], controller, {2.0, 0.005});
  ASSERT_EQ(log.samples.size(), 401u);
  const double e0 = log.samples.front().kinetic + log.samples.front().potential;
  double drift = 0.0;
  double kinetic_max = 0.0;
  for (const validation::SimulationSample& s : log.samples) {
    drift = std::max(drift, std::fabs(s.kinetic + s.potential - e0));
    kinetic_max = std::max(kinetic_max, s.kinetic);
  }
  // The potential's zero (world z = 0) is arbitrary, so the drift is also
  // compared with the largest kinetic energy, which does not depend on it.
  std::printf("energy drift over 2 s: %.3e J, relative to E(0) = %.3f J: %.3e, "
              "relative to max kinetic energy %.3f J: %.3e\n",
              drift, e0, drift / std::fabs(e0), kinetic_max, drift / kinetic_max);
  EXPECT_GT(kinetic_max, 1.0);  // the robot really moved
  EXPECT_LE(drift / std::fabs(e0), 1e-8);
  EXPECT_LE(drift / kinetic_max, 1e-8);
}

// Simbody's energies agree with the generated model: T = 1/2 qd^T M(q) qd.
TEST(SimbodyPlant, KineticEnergyMatchesGeneratedMassMatrix) {
  std::string error;
  const auto plant = validation::SimbodyPlant::create(Iiwa14::kUrdf, {}, error);
  ASSERT_NE(plant, nullptr) << error;
  Sampler<Iiwa14> sampler(5u);
  for (int k = 0; k < 100; ++k) {
    const iiwa::Vector q = sampler.configuration();
    const iiwa::Vector qd = sampler.symmetric(1.0);
    const double t_generated = 0.5 * qd.dot(iiwa::mass_matrix(q) * qd);
    EXPECT_LE(std::fabs(plant->kinetic_energy(q, qd) - t_generated) / t_generated, 1e-10);
  }
}

TEST(SimbodyPlant, WritesCsvLog) {
  std::string error;
  const auto plant = validation::SimbodyPlant::create(Iiwa14::kUrdf, {}, error);
  ASSERT_NE(plant, nullptr) << error;
  plant->reset(test_configuration(), iiwa::Vector::Zero());
  ZeroTorque controller;
  const validation::SimulationLog log =
      validation::run_closed_loop(plant.get()[0], controller, {0.02, 0.005});
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "bondc_robot_simulation_test.csv";
  ASSERT_EQ(log.write_csv(path.string()), "");
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t,q_iiwa_joint_1,", 0), 0u);
  EXPECT_NE(header.find(",qd_iiwa_joint_7,tau_iiwa_joint_1,"), std::string::npos);
  EXPECT_EQ(header.substr(header.size() - 18), ",kinetic,potential");
  int rows = 0;
  for (std::string line; std::getline(in, line);) {
    ++rows;
  }
  EXPECT_EQ(rows, 5);  // t = 0, 5, 10, 15, 20 ms
  std::filesystem::remove(path);
}

// The weight of a point mass at the flange origin, which the controller's
// gravity model does not know.
class FlangePayload final : public validation::ExternalForceElement {
 public:
  explicit FlangePayload(double mass) : mass_(mass) {}
  void apply(double /*t*/, const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& /*qd*/,
             validation::ExternalLoads& loads) const override {
    loads.link_wrenches.push_back(
        {"iiwa_link_ee", spatial::Wrench{Eigen::Vector3d(0.0, 0.0, -9.81 * mass_),
                                         Eigen::Vector3d::Zero()}});
  }

 private:
  double mass_;
};

// PD + gravity compensation holds the iiwa at q_d. With an unmodelled payload
// of weight W at the flange the gravity error is dg(q) = -J_v(q)^T f, and at
// the equilibrium q* Kp (q_d - q*) = dg(q*) (see JointPdGravity). Column i of
// J_v is a_i x (p_flange - p_i), whose norm is at most the distance from
// joint i to the flange, itself at most the sum rho_i of the lengths of the
// fixed placements between them. Hence the derived bound
//   |q_d,i - q*_i| <= W rho_i / Kp_i.
// Gains: Kp_i = w^2 M_ii(q_d), Kd_i = 2 w M_ii(q_d) (each joint critically
// damped when the others are locked). Linearised at q_d the loop is
// M e'' + Kd e' + Kp e = 0; in the modes of L = M^-1 diag(M_ii), with
// eigenvalues l, it is e'' + 2 w l e' + w^2 l e = 0. The fastest rate 2 w l_max
// must stay below the limit 2 / T of velocity feedback sampled every T, so
// w = 0.35 / (l_max T) keeps 2 w l_max T = 0.7. The slowest mode decays at
// about w min(l, 1/2) per second, so 10 s suffice to settle.
TEST(JointPdGravity, HoldsIiwaWithinTheGainBound) {
  constexpr double kPayload = 1.0;  // kg
  constexpr double kPeriod = 0.005;
  const robot::UrdfLoadResult model = robot::load_urdf(Iiwa14::kUrdf);
  ASSERT_TRUE(model) << model.error;
  validation::PlantOptions options;
  options.external_forces.push_back(std::make_shared<FlangePayload>(kPayload));
  std::string error;
  const auto plant = validation::SimbodyPlant::create(Iiwa14::kUrdf, options, error);
  ASSERT_NE(plant, nullptr) << error;

  const iiwa::Vector q_d = test_configuration();
  const iiwa::Matrix M = iiwa::mass_matrix(q_d);
  const iiwa::Vector m_diag = M.diagonal();
  // L is similar to the symmetric D^1/2 M^-1 D^1/2, D = diag(M_ii).
  const iiwa::Matrix S = m_diag.cwiseSqrt().asDiagonal() * M.inverse() *
                         m_diag.cwiseSqrt().asDiagonal();
  const double l_max = Eigen::SelfAdjointEigenSolver<iiwa::Matrix>(S).eigenvalues().maxCoeff();
  const double omega = 0.35 / (l_max * kPeriod);
  const iiwa::Vector kp = omega * omega * m_diag;
  const iiwa::Vector kd = 2.0 * omega * m_diag;
  control::JointPdGravity<iiwa::kDof> controller(&iiwa::gravity_torques, kp, kd, q_d);

  // Start away from the target, at rest.
  plant->reset(q_d + iiwa::Vector::Constant(0.05), iiwa::Vector::Zero());
  const validation::SimulationLog log =
      validation::run_closed_loop(plant.get()[0], controller, {10.0, kPeriod});
  const validation::SimulationSample& last = log.samples.back();

  const auto& joints = model.model->joints();
  const robot::Frame* flange = model.model->find_frame("iiwa_link_ee");
  ASSERT_NE(flange, nullptr);
  for (int i = 0; i < iiwa::kDof; ++i) {
    double rho = flange->placement.p.norm();
    for (int k = i + 1; k < iiwa::kDof; ++k) {
      rho += joints[static_cast<std::size_t>(k)].placement.p.norm();
    }
    const double bound = 9.81 * kPayload * rho / kp[i];
    const double e = std::fabs(q_d[i] - last.q[i]);
    std::printf("joint %d: |e| = %.3e rad, bound W rho / Kp = %.3e rad (Kp = %.2f)\n", i + 1, e,
                bound, kp[i]);
    EXPECT_LE(e, bound) << "joint " << i + 1;
  }
  // It has settled: the remaining motion is negligible against the error.
  EXPECT_LE(last.qd.cwiseAbs().maxCoeff(), 1e-6);
}

}  // namespace
}  // namespace bondc::test
