#pragma once
/// @file
/// Simulation of a generated model (any bondc_model_abi table) with
/// SUNDIALS: CVODES (CVODE with quadratures; BDF or Adams) for explicit
/// models, IDAS for DAEs, with
/// consistent initial values from IDACalcIC. The supplied and dissipated
/// energies are integrated as quadratures alongside the state, which gives
/// the energy balance H(T) - H(0) - integral(P_in - P_diss) dt to the
/// solver's accuracy rather than to the output grid's.

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "bondc/sim/model_abi.h"

namespace bondc::simulate {

enum class Method { kBdf, kAdams };

/// The most output intervals (CSV rows) one run writes: t_end / dt_out
/// past this is refused rather than truncated.
inline constexpr double kMaxOutputIntervals = 1e7;

/// Why `t_end` and `dt_out` cannot be simulated (not finite, not
/// positive, too many rows, an interval too short to advance t_end's
/// floating-point time); empty when they can.
std::string check_time_grid(double t_end, double dt_out);

struct SimulationOptions {
  double t_end = 1.0;   ///< s
  double dt_out = 0.01; ///< output interval, s
  Method method = Method::kBdf;  ///< CVODE's method (IDA is always BDF)
  double rtol = 1e-10;
  double atol = 1e-12;
  /// Parameter values in the model's order; empty = the model's defaults.
  std::vector<double> params;
  /// Initial state; empty = the model's declared initial state.
  std::vector<double> initial_state;
  long max_steps = 1000000;  ///< per output interval
  /// Called with the simulated time after every output row (progress lines).
  std::function<void(double t)> progress;
};

/// The model's inputs as functions of time: fills u (n_inputs entries).
using InputFunction = std::function<void(double t, double* u)>;

struct EnergyBalance {
  double H0 = 0.0, H_end = 0.0;
  double supplied = 0.0;    ///< integral of the port powers, J
  double dissipated = 0.0;  ///< integral of the dissipated power, J
  /// H(T) - H(0) - (supplied - dissipated): zero up to the solver's error
  /// for a model whose storage is not modulated.
  double residual() const { return H_end - H0 - (supplied - dissipated); }
};

struct SimulationResult {
  bool ok = false;
  std::string error;   ///< why the solver stopped (with time and state), when !ok
  double t_reached = 0.0;
  int rows = 0;        ///< CSV rows written (t = 0 included)
  EnergyBalance energy;
  long steps = 0;      ///< internal solver steps
  std::vector<double> final_y;  ///< [x; w] at t_reached
};

/// Simulates from t = 0 to options.t_end and writes CSV rows to `csv` as it
/// goes (a failure keeps what was written): time, states, algebraic
/// unknowns, the effort and flow of each external port, H, the supplied
/// power per port, the dissipated power, and the two energy integrals.
SimulationResult simulate(const bondc_model_abi& model, const SimulationOptions& options,
                          const InputFunction& inputs, std::ostream& csv);

}  // namespace bondc::simulate
