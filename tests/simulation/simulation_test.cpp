// Simulation of the bundled models' generated code with CVODE and IDA:
// analytic solutions, the energy balance, DAEs against hand-reduced models.

#include <cmath>
#include <complex>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "bondc/simulate/simulator.h"
#include "dc_motor.h"
#include "hierarchical.h"
#include "mass_spring_damper.h"
#include "modulated_spring.h"
#include "planar_mass.h"
#include "quarter_car.h"
#include "rc_circuit.h"
#include "resistor_network.h"
#include "rigid_inertias.h"
#include "rigid_inertias_reduced.h"
#include "rlc_series.h"
#include "tank_guarded_spring.h"
#include "two_tanks.h"

namespace {

using bondc::simulate::InputFunction;
using bondc::simulate::SimulationOptions;
using bondc::simulate::SimulationResult;

/// A finished run with its CSV parsed into columns.
struct Trajectory {
  SimulationResult result;
  std::map<std::string, std::vector<double>> columns;
  const std::vector<double>& operator[](const std::string& name) const { return columns.at(name); }
};

Trajectory run(const bondc_model_abi& m, SimulationOptions o, const InputFunction& u) {
  std::stringstream csv;
  Trajectory r;
  r.result = bondc::simulate::simulate(m, o, u, csv);
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  while (std::getline(csv, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t i = 0; std::getline(row, cell, ','); ++i) r.columns[names[i]].push_back(std::stod(cell));
  }
  return r;
}

InputFunction constant(std::vector<double> values) {
  return [values](double, double* u) {
    for (std::size_t i = 0; i < values.size(); ++i) u[i] = values[i];
  };
}

/// max |a - b| / max |b| over the run: the relative error of a trajectory.
double relative_error(const std::vector<double>& a, const std::vector<double>& b) {
  double err = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    err = std::max(err, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  return err / scale;
}

/// exp(A t) of a 2x2 matrix in closed form (Cayley-Hamilton), for real or
/// complex eigenvalues: the analytic reference, independent of any solver.
Eigen::Matrix2d expm2(const Eigen::Matrix2d& A, double t) {
  const double s = A.trace() / 2.0;
  const std::complex<double> q = std::sqrt(std::complex<double>(s * s - A.determinant()));
  const Eigen::Matrix2d B = A - s * Eigen::Matrix2d::Identity();
  // cosh(qt) and sinh(qt)/q are real for real or imaginary q.
  const double c = std::cosh(q * t).real();
  const double sh = std::abs(q) < 1e-300 ? t : (std::sinh(q * t) / q).real();
  return std::exp(s * t) * (c * Eigen::Matrix2d::Identity() + sh * B);
}

/// x(t) of x' = A x + b (constant b) from x0.
std::vector<Eigen::Vector2d> linear_response(const Eigen::Matrix2d& A, const Eigen::Vector2d& b,
                                             const Eigen::Vector2d& x0, const std::vector<double>& t) {
  const Eigen::Vector2d xs = -A.inverse() * b;  // steady state
  std::vector<Eigen::Vector2d> x;
  for (double ti : t) x.push_back(xs + expm2(A, ti) * (x0 - xs));
  return x;
}

std::vector<double> component(const std::vector<Eigen::Vector2d>& x, int i) {
  std::vector<double> out;
  for (const auto& v : x) out.push_back(v[i]);
  return out;
}

SimulationOptions options(double t_end, double dt_out) {
  SimulationOptions o;
  o.t_end = t_end;
  o.dt_out = dt_out;
  return o;
}

TEST(Analytic, RcChargesExponentially) {
  const bondc_model_abi& m = *bondc_model_RcCircuit();
  Trajectory r = run(m, options(0.5, 0.005), constant({}));
  ASSERT_TRUE(r.result.ok) << r.result.error;
  const double V0 = 5.0, Ra = 1e3, Cc = 100e-6;
  std::vector<double> q;
  for (double t : r["t"]) q.push_back(Cc * V0 * (1.0 - std::exp(-t / (Ra * Cc))));
  EXPECT_LE(relative_error(r["cap_q"], q), 1e-6);
}

// Series RLC driven by a step u: states (q, lambda), q' = lambda/L,
// lambda' = u - q/C - R lambda/L.
void check_rlc(double R) {
  const double C = 10e-6, L = 10e-3, u = 1.0;
  const bondc_model_abi& m = *bondc_model_RlcSeries();
  SimulationOptions o = options(0.01, 1e-5);
  o.params = {R, C, L};
  Trajectory r = run(m, o, constant({u}));
  ASSERT_TRUE(r.result.ok) << r.result.error;
  Eigen::Matrix2d A;
  A << 0.0, 1.0 / L, -1.0 / C, -R / L;
  auto x = linear_response(A, Eigen::Vector2d(0.0, u), Eigen::Vector2d::Zero(), r["t"]);
  EXPECT_LE(relative_error(r["cap_q"], component(x, 0)), 1e-6);
  EXPECT_LE(relative_error(r["ind_lam"], component(x, 1)), 1e-6);
}

TEST(Analytic, RlcUnderdamped) { check_rlc(10.0); }   // zeta = R/2 sqrt(C/L) = 0.16
TEST(Analytic, RlcOverdamped) { check_rlc(200.0); }   // zeta = 3.2

TEST(Analytic, MassSpringDamperFreeVibration) {
  const double m = 2.0, k = 800.0, c = 8.0;
  Trajectory r = run(*bondc_model_MassSpringDamper(), options(2.0, 0.002), constant({0.0}));
  ASSERT_TRUE(r.result.ok) << r.result.error;
  Eigen::Matrix2d A;  // (p, x): p' = -k x - c p/m, x' = p/m
  A << -c / m, -k, 1.0 / m, 0.0;
  auto x = linear_response(A, Eigen::Vector2d::Zero(), Eigen::Vector2d(0.0, 0.01), r["t"]);
  EXPECT_LE(relative_error(r["mass_p"], component(x, 0)), 1e-6);
  EXPECT_LE(relative_error(r["spring_x"], component(x, 1)), 1e-6);
}

TEST(Analytic, DcMotorStepResponse) {
  const double Va = 24.0, Ra = 1.2, La = 2.5e-3, kt = 0.05, Jr = 2e-3, br = 1e-4;
  Trajectory r = run(*bondc_model_DcMotor(), options(1.0, 0.001), constant({}));
  ASSERT_TRUE(r.result.ok) << r.result.error;
  Eigen::Matrix2d A;  // (lambda, p): lambda' = Va - Ra i - kt w, p' = kt i - br w
  A << -Ra / La, -kt / Jr, kt / La, -br / Jr;
  auto x = linear_response(A, Eigen::Vector2d(Va, 0.0), Eigen::Vector2d::Zero(), r["t"]);
  EXPECT_LE(relative_error(r["arm_ind_lam"], component(x, 0)), 1e-6);
  EXPECT_LE(relative_error(r["rotor_p"], component(x, 1)), 1e-6);
}

// H(T) - H(0) = integral of (supplied - dissipated) power, on every bundled
// model driven by a representative input. Relative to the run's energy
// scale (most models start with H = 0).
struct BundledModel {
  const char* name;
  const bondc_model_abi* (*abi)();
  double t_end;
  InputFunction inputs;
};

class EnergyBalance : public ::testing::TestWithParam<BundledModel> {};

TEST_P(EnergyBalance, HoldsToTheSolverTolerance) {
  const BundledModel& b = GetParam();
  Trajectory r = run(*b.abi(), options(b.t_end, b.t_end / 200.0), b.inputs);
  ASSERT_TRUE(r.result.ok) << r.result.error;
  const auto& e = r.result.energy;
  const double scale = std::max({e.H0, e.H_end, std::abs(e.supplied), e.dissipated});
  ASSERT_GT(scale, 0.0) << "the run exchanges no energy: nothing is checked";
  EXPECT_LE(std::abs(e.residual()), 1e-6 * scale)
      << "H0 " << e.H0 << " H(T) " << e.H_end << " supplied " << e.supplied << " dissipated " << e.dissipated;
}

const double kPi = 3.14159265358979323846;

INSTANTIATE_TEST_SUITE_P(
    Bundled, EnergyBalance,
    ::testing::Values(
        BundledModel{"dc_motor", bondc_model_DcMotor, 0.5, constant({})},
        BundledModel{"hierarchical", bondc_model_TwoMassChain, 2.0,
                     [](double time, double* u) { u[0] = 10.0 * std::sin(2.0 * kPi * time); }},
        BundledModel{"mass_spring_damper", bondc_model_MassSpringDamper, 2.0, constant({5.0})},
        BundledModel{"planar_mass", bondc_model_PlanarMass, 3.0, constant({1.0, 2.0})},
        BundledModel{"quarter_car", bondc_model_QuarterCar, 2.0,
                     [](double time, double* u) { u[0] = 0.1 * std::cos(2.0 * kPi * 1.5 * time); }},
        BundledModel{"rc_circuit", bondc_model_RcCircuit, 0.5, constant({})},
        BundledModel{"resistor_network", bondc_model_ResistorNetwork, 0.5, constant({})},
        BundledModel{"rigid_inertias", bondc_model_RigidInertias, 2.0, constant({1.0})},
        BundledModel{"rlc_series", bondc_model_RlcSeries, 0.01, constant({1.0})},
        BundledModel{"two_tanks", bondc_model_TwoTanks, 20.0, constant({1e-3})},
        // H includes the tank's energy: the modulation only moves energy between them.
        BundledModel{"tank_guarded_spring", bondc_model_TankGuardedSpring, 10.0,
                     [](double time, double* u) { u[0] = -0.5 * std::sin(10.0 * time); }}),
    [](const auto& test) { return std::string(test.param.name); });

// Storage in derivative causality (IDA) against the same drive train with
// the load reflected to the motor by hand (CVODE).
TEST(Dae, RigidInertiasMatchTheReducedModel) {
  const double Jm = 1.5e-4, Jl = 0.8, n = 50.0;
  Trajectory dae = run(*bondc_model_RigidInertias(), options(2.0, 0.01), constant({1.0}));
  Trajectory ode = run(*bondc_model_RigidInertiasReduced(), options(2.0, 0.01), constant({1.0}));
  ASSERT_TRUE(dae.result.ok) << dae.result.error;
  ASSERT_TRUE(ode.result.ok) << ode.result.error;
  std::vector<double> w_dae, w_ode, w_load;
  for (std::size_t i = 0; i < dae["t"].size(); ++i) {
    w_dae.push_back(dae["motor_p"][i] / Jm);
    w_load.push_back(dae["load_p"][i] / Jl * n);  // the load follows the motor through the gear
    w_ode.push_back(ode["shaft_p"][i] / (Jm + Jl / (n * n)));
  }
  EXPECT_LE(relative_error(w_dae, w_ode), 1e-6);
  EXPECT_LE(relative_error(w_load, w_ode), 1e-6);
}

// The algebraic loop (IDA) against the node voltage eliminated by hand:
// v_a = Ra (Rb i_L + v_c) / (Ra + Rb), then an explicit ODE.
namespace reduced_network {
constexpr double V0 = 12.0, Ls = 50e-3, Ra = 100.0, Rb = 47.0, Cc = 220e-6, Rl = 1e3;
double node_a(const double* x) { return Ra * (Rb * x[0] / Ls + x[1] / Cc) / (Ra + Rb); }
void derivatives(const double*, double, const double* x, const double*, double* xdot) {
  const double va = node_a(x), vc = x[1] / Cc;
  xdot[0] = V0 - va;
  xdot[1] = (va - vc) / Rb - vc / Rl;
}
double hamiltonian(const double*, double, const double* x, const double*) { return x[0] * x[0] / (2 * Ls) + x[1] * x[1] / (2 * Cc); }
void outputs(const double*, double, const double* x, const double*, const double*, double* y) { y[0] = x[0] / Ls; }
void port_variables(const double*, double, const double* x, const double*, const double*, double* e, double* f) {
  e[0] = V0;
  f[0] = x[0] / Ls;
}
void port_powers(const double*, double, const double* x, const double*, const double*, double* p) { p[0] = V0 * x[0] / Ls; }
double dissipated(const double*, double, const double* x, const double*, const double*) {
  const double iL = x[0] / Ls, va = node_a(x), vc = x[1] / Cc;
  return va * (iL - (va - vc) / Rb) + (va - vc) * (va - vc) / Rb + vc * vc / Rl;
}
const char* const kStates[] = {"ind_lam", "cap_q"};
const char* const kUnits[] = {"Wb", "C"};
const int kOnes[] = {1, 1};
const double kZero[] = {0.0, 0.0};
const char* const kPort[] = {"src"};
const char* const kOut[] = {"y_src"};
const bondc_model_abi kAbi = {BONDC_MODEL_ABI_VERSION, "ReducedNetwork", 2, 0, 0, 1, 0, 1, 0, kStates, kUnits,
                              kOnes, kZero, nullptr, kPort, kOut, nullptr, nullptr, derivatives, nullptr, kOnes,
                              hamiltonian, outputs, port_variables, port_powers, dissipated};
}  // namespace reduced_network

TEST(Dae, ResistorNetworkMatchesTheEliminatedLoop) {
  Trajectory dae = run(*bondc_model_ResistorNetwork(), options(0.5, 0.005), constant({}));
  Trajectory ode = run(reduced_network::kAbi, options(0.5, 0.005), constant({}));
  ASSERT_TRUE(dae.result.ok) << dae.result.error;
  ASSERT_TRUE(ode.result.ok) << ode.result.error;
  EXPECT_LE(relative_error(dae["ind_lam"], ode["ind_lam"]), 1e-6);
  EXPECT_LE(relative_error(dae["cap_q"], ode["cap_q"]), 1e-6);
}

// The energy tank: with the stiffness pumped at parametric resonance and the
// environment pulling at the natural frequency, the energy supplied at the
// port never falls below minus the initial energy (storage and tank), and
// the tank never goes below T_min. Without the tank the storage gains more
// energy from the modulation than the tank ever held.
TEST(Tank, GuardBoundsTheEnergyTheEnvironmentCanExtract) {
  const double T_min = 0.1, T0 = 2.0;
  auto pull = [](double time, double* u) { u[0] = -0.5 * std::sin(10.0 * time); };
  Trajectory guarded = run(*bondc_model_TankGuardedSpring(), options(10.0, 0.001), pull);
  ASSERT_TRUE(guarded.result.ok) << guarded.result.error;
  const double initial = guarded.result.energy.H0;  // storage and tank
  double min_supplied = 0.0, min_tank = T0;
  for (std::size_t i = 0; i < guarded["t"].size(); ++i) {
    min_supplied = std::min(min_supplied, guarded["E_supplied"][i]);
    min_tank = std::min(min_tank, 0.5 * guarded["T_x"][i] * guarded["T_x"][i]);
  }
  EXPECT_GE(min_supplied, -initial - 1e-6);
  // To the solver's tolerance on x_t (rtol 1e-10 of |x_t| <= 2 sqrt(J)).
  EXPECT_GE(min_tank, T_min - 1e-9);
  EXPECT_LE(min_tank, T_min + 1e-2) << "the run never drained the tank: the guard was not exercised";

  Trajectory free = run(*bondc_model_ModulatedSpring(), options(10.0, 0.001), pull);
  ASSERT_TRUE(free.result.ok) << free.result.error;
  const auto& e = free.result.energy;
  const double from_modulation = e.H_end - e.H0 - (e.supplied - e.dissipated);
  EXPECT_GT(from_modulation, T0) << "unguarded, the modulation should inject more than the tank's energy";
}

TEST(Simulator, AdamsAgreesWithBdf) {
  SimulationOptions o = options(2.0, 0.01);
  o.method = bondc::simulate::Method::kAdams;
  Trajectory adams = run(*bondc_model_MassSpringDamper(), o, constant({1.0}));
  Trajectory bdf = run(*bondc_model_MassSpringDamper(), options(2.0, 0.01), constant({1.0}));
  ASSERT_TRUE(adams.result.ok) << adams.result.error;
  EXPECT_LE(relative_error(adams["spring_x"], bdf["spring_x"]), 1e-6);
}

// A failing run names the time and the state, and keeps the rows so far.
TEST(Simulator, FailureNamesTimeAndStateAndKeepsTheCsv) {
  SimulationOptions o = options(1.0, 0.01);
  o.max_steps = 20;
  Trajectory r = run(*bondc_model_QuarterCar(), o, [](double t, double* u) { u[0] = std::sin(1e4 * t); });
  ASSERT_FALSE(r.result.ok);
  EXPECT_NE(r.result.error.find("failed at t = "), std::string::npos) << r.result.error;
  EXPECT_NE(r.result.error.find("state '"), std::string::npos) << r.result.error;
  EXPECT_GE(r["t"].size(), 1u);
}

}  // namespace
