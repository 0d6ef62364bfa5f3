#ifndef BONDC_SIM_MODEL_ABI_H_
#define BONDC_SIM_MODEL_ABI_H_
/* @file
 * The C interface every generated model exports next to its C++ class, so
 * that a simulator (bondc simulate, tests, a user's tool) can drive any
 * model through one table of functions, also from a shared object loaded at
 * run time. All arrays are SI; `params` has n_params entries in the order of
 * param_names; y = [x; w] (states, then algebraic unknowns) and yp its time
 * derivative (DAE models; ODE models ignore yp and have n_algebraic = 0).
 * The functions do not allocate, throw or perform I/O. */

#ifdef __cplusplus
extern "C" {
#endif

#define BONDC_MODEL_ABI_VERSION 1

typedef struct bondc_model_abi {
  int abi_version;
  const char* name;
  int n_states;     /* x */
  int n_algebraic;  /* w (DAE only) */
  int n_inputs;     /* model inputs u, in declaration order */
  int n_ports;      /* external ports (sources and top-level ports) */
  int n_params;
  int n_outputs;    /* conjugate port variables, all components */
  int is_dae;
  const char* const* state_names;
  const char* const* state_units;
  const int* state_independent; /* 0 for storage in derivative causality */
  const double* initial_state;
  const char* const* input_names;
  const char* const* port_names;
  const char* const* output_names;
  const char* const* param_names;
  const double* param_defaults;
  /* ODE: xdot = f(t, x, u). Null for DAE models. */
  void (*derivatives)(const double* params, double t, const double* x, const double* u, double* xdot);
  /* DAE: res = F(t, y, yp, u), n_states + n_algebraic entries. Null for ODEs. */
  void (*residual)(const double* params, double t, const double* y, const double* yp, const double* u,
                   double* res);
  /* 1 where y component is differential, 0 where algebraic (IDA's id vector). */
  const int* differential;
  double (*hamiltonian)(const double* params, double t, const double* x, const double* u);
  void (*outputs)(const double* params, double t, const double* y, const double* yp, const double* u,
                  double* out);
  /* Effort and flow of every external port component (n_outputs each), in
   * the port's natural orientation (positive power flows into the model). */
  void (*port_variables)(const double* params, double t, const double* y, const double* yp, const double* u,
                         double* effort, double* flow);
  /* Power supplied to the model at each external port, W. */
  void (*port_powers)(const double* params, double t, const double* y, const double* yp, const double* u,
                      double* power);
  /* Power dissipated in the resistors, W (>= 0 for a passive model). */
  double (*dissipated_power)(const double* params, double t, const double* y, const double* yp,
                             const double* u);
} bondc_model_abi;

#ifdef __cplusplus
}
#endif

#endif /* BONDC_SIM_MODEL_ABI_H_ */
