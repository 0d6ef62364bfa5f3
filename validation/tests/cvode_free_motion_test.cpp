// Free motion under gravity with zero torque: the iiwa's bond graph
// (models/bondgraphs/robots/iiwa_free*.bg, compiled by bondc at build time)
// simulated by CVODE through bondc's simulator agrees with the independent
// Simbody plant, and without damping conserves its energy H.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bondc/validation/closed_loop.h"
#include "iiwa_free.h"
#include "iiwa_free_undamped.h"
#include "robots.h"
#include "simulated_rows.h"

namespace bondc::test {
namespace {

namespace iiwa = bondc::robots::iiwa14;
constexpr int kN = iiwa::kDof;
constexpr double kDt = 0.005;
constexpr double kDuration = 2.0;

// One output row of the simulator's CSV: the states (q, p) and H.
struct Row {
  iiwa::Vector q;
  double H = 0.0;
};

// Simulates the generated bond-graph model and reads q and H back from
// its rows (t, 7 q, 7 p, H, ...).
std::vector<Row> simulate_bond_graph(const bondc_model_abi& model) {
  simulate::SimulationOptions options;
  options.t_end = kDuration;
  options.dt_out = kDt;
  options.rtol = 1e-11;
  options.atol = 1e-12;
  std::string error;
  std::vector<Row> rows;
  for (const std::vector<double>& v : testing::simulated_rows(model, options, error)) {
    Row r;
    for (int i = 0; i < kN; ++i) r.q[i] = v[std::size_t(1 + i)];
    r.H = v[std::size_t(1 + 2 * kN)];
    rows.push_back(r);
  }
  EXPECT_EQ(error, "");
  return rows;
}

struct ZeroTorque {
  using Vector = iiwa::Vector;
  void step(double /*t*/, const Vector& /*q*/, const Vector& /*qd*/, Vector& tau) noexcept { tau.setZero(); }
};

// Acceptance threshold of issue 4: agreement within 1e-6 rad over 2 s, with
// both integrators four or more orders tighter. The URDF's joint damping
// (0.5 N m s/rad) is on in both: undamped, the falling arm whips its light
// wrist (link 7: 0.001 kg m^2) so fast that the trajectory's sensitivity to
// the integration error rules out a 1e-6 rad comparison.
TEST(FreeMotion, BondGraphOnCvodeAgreesWithSimbody) {
  const std::vector<Row> bond_graph = simulate_bond_graph(*bondc_model_iiwa_free());
  const Eigen::Map<const iiwa::Vector> q0(bondc_model_iiwa_free()->initial_state);

  validation::PlantOptions options;
  options.integrator_accuracy = 1e-10;
  options.joint_damping = true;
  std::string error;
  const auto plant = validation::SimbodyPlant::create(Iiwa14::kUrdf, options, error);
  ASSERT_NE(plant, nullptr) << error;
  plant->reset(q0, iiwa::Vector::Zero());
  ZeroTorque controller;
  const validation::SimulationLog log = validation::run_closed_loop(*plant, controller, {kDuration, kDt});
  ASSERT_EQ(log.samples.size(), bond_graph.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < bond_graph.size(); ++k)
    worst = std::max(worst, (bond_graph[k].q - log.samples[k].q).cwiseAbs().maxCoeff());
  std::printf("max |q_bond_graph - q_Simbody| over 2 s: %.3e rad\n", worst);
  EXPECT_LE(worst, 1e-6);
}

// Energy drift of the undamped bond graph's solution, relative to H(0) and
// to the largest kinetic energy H - U_g(q) (datum-free).
TEST(FreeMotion, UndampedBondGraphConservesEnergy) {
  const std::vector<Row> rows = simulate_bond_graph(*bondc_model_iiwa_free_undamped());
  ASSERT_FALSE(rows.empty());
  const double H0 = rows.front().H;
  double drift = 0.0, kinetic_max = 0.0;
  for (const Row& r : rows) {
    drift = std::max(drift, std::fabs(r.H - H0));
    kinetic_max = std::max(kinetic_max, r.H - iiwa::potential_energy(r.q));
  }
  std::printf("energy drift over 2 s: %.3e J, relative to H(0) %.3e, to max kinetic %.3e (%.3f J)\n", drift,
              drift / std::fabs(H0), drift / kinetic_max, kinetic_max);
  EXPECT_GT(kinetic_max, 1.0);  // the arm does fall
  EXPECT_LE(drift / std::fabs(H0), 1e-8);
  EXPECT_LE(drift / kinetic_max, 1e-8);
}

}  // namespace
}  // namespace bondc::test
