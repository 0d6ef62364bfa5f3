#pragma once
/// @file
/// The C table of model_abi.h for a generated model class. Every generated
/// source instantiates this one template (with its class and its parameter
/// unpacking) instead of repeating the wrappers.

#include <Eigen/Core>

#include "bondc/sim/model_abi.h"

namespace bondc::sim {

/// `Model` is a generated class; `params_from` builds its Params from the
/// C parameter array. The static functions have the signatures of the
/// bondc_model_abi members; y = [x; w] and yp = [x'; w'] for DAE models.
template <class Model, typename Model::Params (*params_from)(const double*) noexcept>
struct AbiAdapter {
  using State = Eigen::Map<const typename Model::State>;
  using Input = Eigen::Map<const typename Model::Input>;

  template <class Vector>
  static void store(const Vector& v, double* out) noexcept {
    for (Eigen::Index i = 0; i < v.size(); ++i) out[i] = v[i];
  }

  /// Calls f(model, solution arguments...) with the arguments of this
  /// model's kind: (t, x, u) for an ODE, (t, x, x', w, u) for a DAE.
  template <class F>
  static auto with_solution(const double* params, double t, const double* y, const double* yp, const double* u,
                            F&& f) noexcept {
    const Model m(params_from(params));
    if constexpr (Model::kIsDae) {
      return f(m, t, State(y), State(yp), Eigen::Map<const typename Model::Algebraic>(y + Model::kStates), Input(u));
    } else {
      (void)yp;
      return f(m, t, State(y), Input(u));
    }
  }

  static double hamiltonian(const double* params, double t, const double* x, const double* u) noexcept {
    return Model(params_from(params)).hamiltonian(t, State(x), Input(u));
  }
  static void outputs(const double* params, double t, const double* y, const double* yp, const double* u,
                      double* out) noexcept {
    typename Model::Output v;
    with_solution(params, t, y, yp, u, [&](const Model& m, auto... a) { m.outputs(a..., v); });
    store(v, out);
  }
  static void port_variables(const double* params, double t, const double* y, const double* yp, const double* u,
                             double* effort, double* flow) noexcept {
    typename Model::Output e, f;
    with_solution(params, t, y, yp, u, [&](const Model& m, auto... a) { m.port_variables(a..., e, f); });
    store(e, effort);
    store(f, flow);
  }
  static void port_powers(const double* params, double t, const double* y, const double* yp, const double* u,
                          double* power) noexcept {
    typename Model::PortPowers v;
    with_solution(params, t, y, yp, u, [&](const Model& m, auto... a) { m.port_powers(a..., v); });
    store(v, power);
  }
  static double dissipated_power(const double* params, double t, const double* y, const double* yp,
                                 const double* u) noexcept {
    return with_solution(params, t, y, yp, u, [](const Model& m, auto... a) { return m.dissipated_power(a...); });
  }
  static void derivatives(const double* params, double t, const double* x, const double* u, double* xdot) noexcept {
    typename Model::State v;
    Model(params_from(params)).derivatives(t, State(x), Input(u), v);
    store(v, xdot);
  }
  static void residual(const double* params, double t, const double* y, const double* yp, const double* u,
                       double* res) noexcept {
    typename Model::Residual r;
    with_solution(params, t, y, yp, u, [&](const Model& m, auto... a) { m.residual(a..., r); });
    store(r, res);
  }

  /// The table, given the model's name and metadata arrays.
  static constexpr bondc_model_abi table(const char* name, int n_params, const char* const* state_names,
                                         const char* const* state_units, const int* state_independent,
                                         const double* initial_state, const char* const* input_names,
                                         const char* const* port_names, const char* const* output_names,
                                         const char* const* param_names, const double* param_defaults,
                                         const int* differential) noexcept {
    bondc_model_abi t{};
    t.abi_version = BONDC_MODEL_ABI_VERSION;
    t.name = name;
    t.n_states = Model::kStates;
    t.n_algebraic = Model::kAlgebraic;
    t.n_inputs = Model::kInputs;
    t.n_ports = Model::kPorts;
    t.n_params = n_params;
    t.n_outputs = Model::kOutputs;
    t.is_dae = Model::kIsDae ? 1 : 0;
    t.state_names = state_names;
    t.state_units = state_units;
    t.state_independent = state_independent;
    t.initial_state = initial_state;
    t.input_names = input_names;
    t.port_names = port_names;
    t.output_names = output_names;
    t.param_names = param_names;
    t.param_defaults = param_defaults;
    if constexpr (Model::kIsDae)
      t.residual = &residual;
    else
      t.derivatives = &derivatives;
    t.differential = differential;
    t.hamiltonian = &hamiltonian;
    t.outputs = &outputs;
    t.port_variables = &port_variables;
    t.port_powers = &port_powers;
    t.dissipated_power = &dissipated_power;
    return t;
  }
};

}  // namespace bondc::sim
