// Generated model code against a hand-written Eigen version of the same
// quarter car, the iiwa's bond graph (state (q, p)) against the classical
// (q, q') form on the same generated kinematics, and simulation throughput
// of every bundled model (simulated seconds per wall-clock second with
// CVODE/IDA at rtol 1e-8).

#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include "bondc/simulate/simulator.h"
#include "dc_motor.h"
#include "hierarchical.h"
#include "iiwa_free.h"
#include "robots/iiwa14.h"
#include "mass_spring_damper.h"
#include "planar_mass.h"
#include "quarter_car.h"
#include "rc_circuit.h"
#include "resistor_network.h"
#include "rigid_inertias.h"
#include "rlc_series.h"
#include "two_tanks.h"

namespace {

using QuarterCar = bondc::models::QuarterCar;

// What an engineer writes by hand: forces from deflections and velocities.
// State (p_body, p_wheel, x_spring, x_tyre), road velocity input.
struct HandQuarterCar {
  double ms = 250.0, mu = 35.0, ks = 16000.0, cs = 1500.0, kt = 160000.0;
  void derivatives(const Eigen::Vector4d& x, double vr, Eigen::Vector4d& xdot) const noexcept {
    const double vb = x[0] / ms, vw = x[1] / mu;
    const double f_susp = ks * x[2] + cs * (vw - vb);
    xdot[0] = f_susp;
    xdot[1] = kt * x[3] - f_susp;
    xdot[2] = vw - vb;
    xdot[3] = vr - vw;
  }
};

void BM_QuarterCarGenerated(benchmark::State& state) {
  QuarterCar m;
  QuarterCar::State x(0.01, -0.02, 0.003, 0.001), xdot;
  QuarterCar::Input u(0.1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    m.derivatives(0.0, x, u, xdot);
    benchmark::DoNotOptimize(xdot);
  }
}
BENCHMARK(BM_QuarterCarGenerated);

void BM_QuarterCarHandWritten(benchmark::State& state) {
  HandQuarterCar m;
  Eigen::Vector4d x(0.01, -0.02, 0.003, 0.001), xdot;
  double vr = 0.1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(vr);
    m.derivatives(x, vr, xdot);
    benchmark::DoNotOptimize(xdot);
  }
}
BENCHMARK(BM_QuarterCarHandWritten);

// The robot element's right-hand side: M(q) by CRBA, a Cholesky solve for
// q' = M^-1 p, g(q) and dT/dq.
void BM_IiwaBondGraphDerivatives(benchmark::State& state) {
  bondc::models::iiwa_free m;
  bondc::models::iiwa_free::State x = bondc::models::iiwa_free::initial_state(), xdot;
  x.tail<7>() << 0.5, -0.4, 0.6, 0.3, -0.8, 0.7, 1.0;
  const bondc::models::iiwa_free::Input u;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    m.derivatives(0.0, x, u, xdot);
    benchmark::DoNotOptimize(xdot);
  }
}
BENCHMARK(BM_IiwaBondGraphDerivatives);

// The textbook form x = (q, q'): q'' = M^-1 (-C(q, q') q' - g(q) - D q').
void BM_IiwaClassicalDerivatives(benchmark::State& state) {
  namespace iiwa = bondc::robots::iiwa14;
  iiwa::Vector q, qd, d = iiwa::Vector::Constant(0.5), qdd;
  q << 0.3, 0.6, -0.4, -1.2, 0.5, 0.8, -0.2;
  qd << 0.5, -0.4, 0.6, 0.3, -0.8, 0.7, 1.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    qdd = iiwa::mass_matrix(q).llt().solve(-iiwa::coriolis_torques(q, qd) - iiwa::gravity_torques(q) -
                                           d.cwiseProduct(qd));
    benchmark::DoNotOptimize(qdd);
  }
}
BENCHMARK(BM_IiwaClassicalDerivatives);

// 10 simulated seconds; the counter is simulated s per wall s.
void simulation(benchmark::State& state, const bondc_model_abi* (*abi)(), double t_end) {
  const bondc_model_abi& m = *abi();
  bondc::simulate::SimulationOptions o;
  o.t_end = t_end;
  o.dt_out = t_end / 100.0;
  o.rtol = 1e-8;
  o.atol = 1e-10;
  auto inputs = [&](double, double* u) {
    for (int i = 0; i < m.n_inputs; ++i) u[i] = 1e-3;
  };
  long steps = 0;
  for (auto _ : state) {
    std::ostringstream csv;
    auto r = bondc::simulate::simulate(m, o, inputs, csv);
    if (!r.ok) state.SkipWithError(r.error.c_str());
    steps = r.steps;
  }
  state.counters["sim_s_per_s"] = benchmark::Counter(t_end, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["steps"] = double(steps);
}
BENCHMARK_CAPTURE(simulation, dc_motor, bondc_model_DcMotor, 10.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulation, hierarchical, bondc_model_TwoMassChain, 10.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulation, robots_iiwa_free, bondc_model_iiwa_free, 2.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulation, mass_spring_damper, bondc_model_MassSpringDamper, 10.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulation, planar_mass, bondc_model_PlanarMass, 10.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulation, quarter_car, bondc_model_QuarterCar, 10.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulation, rc_circuit, bondc_model_RcCircuit, 10.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulation, resistor_network, bondc_model_ResistorNetwork, 10.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulation, rigid_inertias, bondc_model_RigidInertias, 10.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulation, rlc_series, bondc_model_RlcSeries, 10.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulation, two_tanks, bondc_model_TwoTanks, 10.0)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
