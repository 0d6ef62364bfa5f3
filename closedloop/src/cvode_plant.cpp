#include "bondc/closedloop/cvode_plant.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/LU>
#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace bondc::closedloop {

namespace {

// The index of `name` among the first `count` of `names`, or -1.
int index_of(const char* const* names, int count, const std::string& name) {
  for (int i = 0; i < count; ++i)
    if (name == names[i]) return i;
  return -1;
}

}  // namespace

struct CvodePlant::Impl {
  PlantModel model;
  const bondc_model_abi& m;
  int n = 0;
  // Where the model keeps joint i's q and p (states), torque (input) and
  // friction (parameter); its q' is output i (the drive's flow).
  std::vector<int> q_at, p_at, tau_at, friction_at;
  std::vector<double> params, u, effort, flow;
  double t = 0.0;
  // The history must restart before the next step (a reset, new torques).
  bool restart = true;

  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver ls = nullptr;
  void* cvode = nullptr;

  Impl(PlantModel plant, int dof) : model(std::move(plant)), m(*model.abi), n(dof) {}
  ~Impl() {
    if (cvode) CVodeFree(&cvode);
    if (ls) SUNLinSolFree(ls);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  double* x() const { return N_VGetArrayPointer(y); }
  // The drive's flow: q' at the current state.
  Eigen::VectorXd joint_velocities() {
    m.port_variables(params.data(), t, x(), nullptr, u.data(), effort.data(), flow.data());
    Eigen::VectorXd qd(n);
    for (int i = 0; i < n; ++i) qd[i] = flow[std::size_t(i)];
    return qd;
  }
  Eigen::VectorXd p() const {
    Eigen::VectorXd out(n);
    for (int i = 0; i < n; ++i) out[i] = x()[p_at[std::size_t(i)]];
    return out;
  }

  static int rhs(sunrealtype time, N_Vector state, N_Vector rate, void* data) {
    const Impl& self = *static_cast<const Impl*>(data);
    double* xdot = N_VGetArrayPointer(rate);
    self.m.derivatives(self.params.data(), time, N_VGetArrayPointer(state), self.u.data(), xdot);
    for (sunindextype i = 0; i < N_VGetLength(rate); ++i)
      if (!std::isfinite(xdot[i])) return 1;  // recoverable: CVODE retries with a smaller step
    return 0;
  }
};

std::unique_ptr<CvodePlant> CvodePlant::create(PlantModel model, const Eigen::VectorXd& friction, double accuracy,
                                               std::string& error) {
  const int n = static_cast<int>(friction.size());
  auto impl = std::make_unique<Impl>(std::move(model), n);
  Impl& s = *impl;
  const bondc_model_abi& m = s.m;
  // The drive is the only external port: its n flows are the outputs.
  if (m.is_dae || m.derivatives == nullptr || m.n_states != 2 * n || m.n_inputs != n || m.n_ports != 1 ||
      std::string(m.port_names[0]) != kPlantDrive || m.n_outputs != n) {
    error = "the CVODE plant's model '" + std::string(m.name) + "' is not the driven robot of " + std::to_string(n) +
            " joints of plant_model.h";
    return nullptr;
  }
  // The generated state names: <robot>_q_q_<k> and <robot>_p_p_<k>.
  const std::string robot = kPlantRobot;
  for (int i = 0; i < n; ++i) {
    const std::string k = std::to_string(i), joint = std::to_string(i + 1);
    s.q_at.push_back(index_of(m.state_names, m.n_states, robot + "_q_q_" + k));
    s.p_at.push_back(index_of(m.state_names, m.n_states, robot + "_p_p_" + k));
    s.tau_at.push_back(index_of(m.input_names, m.n_inputs, "tau_" + joint));
    s.friction_at.push_back(index_of(m.param_names, m.n_params, kPlantFrictionParam + joint));
    for (const std::vector<int>* found : {&s.q_at, &s.p_at, &s.tau_at, &s.friction_at})
      if (found->back() < 0) {
        error = "the CVODE plant's model '" + std::string(m.name) + "' lacks a state, input or parameter of joint " +
                joint;
        return nullptr;
      }
  }
  s.params.assign(m.param_defaults, m.param_defaults + m.n_params);
  for (int i = 0; i < n; ++i) s.params[std::size_t(s.friction_at[std::size_t(i)])] = friction[i];
  s.u.assign(std::size_t(n), 0.0);
  s.effort.assign(std::size_t(m.n_outputs), 0.0);
  s.flow.assign(std::size_t(m.n_outputs), 0.0);

  if (SUNContext_Create(nullptr, &s.ctx) != 0) {
    error = "cannot create a SUNDIALS context";
    return nullptr;
  }
  s.y = N_VNew_Serial(m.n_states, s.ctx);
  for (int i = 0; i < m.n_states; ++i) s.x()[i] = m.initial_state[i];
  s.A = SUNDenseMatrix(m.n_states, m.n_states, s.ctx);
  s.ls = SUNLinSol_Dense(s.y, s.A, s.ctx);
  s.cvode = CVodeCreate(CV_BDF, s.ctx);
  if (s.y == nullptr || s.A == nullptr || s.ls == nullptr || s.cvode == nullptr ||
      CVodeInit(s.cvode, Impl::rhs, 0.0, s.y) != CV_SUCCESS ||
      CVodeSStolerances(s.cvode, accuracy, 1e-3 * accuracy) != CV_SUCCESS ||
      CVodeSetUserData(s.cvode, &s) != CV_SUCCESS || CVodeSetLinearSolver(s.cvode, s.ls, s.A) != CV_SUCCESS ||
      CVodeSetMaxNumSteps(s.cvode, 1000000) != CV_SUCCESS) {
    error = "cannot set up CVODE for the plant";
    return nullptr;
  }
  return std::unique_ptr<CvodePlant>(new CvodePlant(std::move(impl)));
}

CvodePlant::CvodePlant(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
CvodePlant::~CvodePlant() = default;

void CvodePlant::reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double t) {
  Impl& s = *impl_;
  s.t = t;
  std::fill(s.u.begin(), s.u.end(), 0.0);
  for (int i = 0; i < s.n; ++i) s.x()[s.q_at[std::size_t(i)]] = q[i];
  // M(q)^-1 column by column: q' at the unit momenta.
  Eigen::MatrixXd inverse_mass(s.n, s.n);
  for (int j = 0; j < s.n; ++j) {
    for (int i = 0; i < s.n; ++i) s.x()[s.p_at[std::size_t(i)]] = i == j ? 1.0 : 0.0;
    inverse_mass.col(j) = s.joint_velocities();
  }
  const Eigen::VectorXd p = inverse_mass.partialPivLu().solve(qd);
  for (int i = 0; i < s.n; ++i) s.x()[s.p_at[std::size_t(i)]] = p[i];
  s.restart = true;
}

void CvodePlant::set_joint_torques(const Eigen::VectorXd& tau) {
  Impl& s = *impl_;
  for (int i = 0; i < s.n; ++i) {
    double& held = s.u[std::size_t(s.tau_at[std::size_t(i)])];
    if (held != tau[i]) s.restart = true;
    held = tau[i];
  }
}

void CvodePlant::advance_to(double t) {
  Impl& s = *impl_;
  if (!(t > s.t)) return;
  if (s.restart && CVodeReInit(s.cvode, s.t, s.y) != CV_SUCCESS) throw std::runtime_error("CVodeReInit failed");
  s.restart = false;
  CVodeSetStopTime(s.cvode, t);
  double reached = s.t;
  const int flag = CVode(s.cvode, t, s.y, &reached, CV_NORMAL);
  if (flag < 0) {
    // The state is CVODE's at the time it reached; its history is lost.
    s.t = reached;
    s.restart = true;
    char* name = CVodeGetReturnFlagName(flag);
    const std::string why = name ? name : "unknown flag";
    std::free(name);
    throw std::runtime_error("CVODE failed at t = " + std::to_string(reached) + " s (" + why + ")");
  }
  s.t = t;
}

double CvodePlant::time() const { return impl_->t; }

Eigen::VectorXd CvodePlant::q() const {
  Eigen::VectorXd out(impl_->n);
  for (int i = 0; i < impl_->n; ++i) out[i] = impl_->x()[impl_->q_at[std::size_t(i)]];
  return out;
}

Eigen::VectorXd CvodePlant::qd() const { return impl_->joint_velocities(); }

double CvodePlant::current_kinetic_energy() const { return 0.5 * impl_->p().dot(qd()); }

double CvodePlant::current_potential_energy() const {
  const Impl& s = *impl_;
  return s.m.hamiltonian(s.params.data(), s.t, s.x(), s.u.data()) - current_kinetic_energy();
}

void CvodePlant::engage_brakes(const Eigen::VectorXd&, double) {
  throw std::logic_error("the CVODE plant has no brakes (engine = \"simbody\" has them)");
}

}  // namespace bondc::closedloop
