#ifndef BONDC_CONTROL_CONTROLLER_ABI_H_
#define BONDC_CONTROL_CONTROLLER_ABI_H_
/* @file
 * The C interface of a generated controller, the controllers' counterpart
 * of bondc/sim/model_abi.h: a closed-loop runner (bondc run, a user's
 * harness) drives any generated controller through this one table, also
 * from a shared object loaded at run time. BONDC_EXPORT_CONTROLLER
 * (controller_abi_export.h) fills it from a generated class.
 *
 * All arrays are SI and in the controller's joint order (joint_names).
 * create() and destroy() allocate and free the instance; step() does not
 * allocate, throw or perform I/O (it is the class's step()). */

#ifdef __cplusplus
extern "C" {
#endif

#define BONDC_CONTROLLER_ABI_VERSION 1

typedef struct bondc_controller_abi {
  int abi_version;
  const char* name;       /* the generated class */
  const char* robot_name; /* the model's robot declaration */
  int dof;
  const char* const* joint_names;
  const double* q0;            /* the robot's initial configuration */
  const double* torque_limits; /* per joint: the URDF's effort limit */
  const double* lower_limits;  /* joint position limits (-inf/+inf: none) */
  const double* upper_limits;
  int n_params;
  const char* const* param_names;
  const double* param_defaults;
  int n_telemetry;
  const char* const* telemetry_names; /* the Telemetry fields, in order */
  /* A new instance with the given parameters (n_params values); null when
   * out of memory. */
  void* (*create)(const double* params);
  void (*destroy)(void* controller);
  /* tau = the torque command at t for (q, qd); telemetry, when not null,
   * receives n_telemetry values. */
  void (*step)(void* controller, double t, const double* q, const double* qd, double* tau,
               double* telemetry);
} bondc_controller_abi;

/* The exported entry point: BONDC_EXPORT_CONTROLLER defines it. */
typedef const bondc_controller_abi* (*bondc_controller_abi_fn)(void);
#define BONDC_CONTROLLER_ABI_SYMBOL "bondc_controller_entry"

#ifdef __cplusplus
}
#endif

#endif /* BONDC_CONTROL_CONTROLLER_ABI_H_ */
