#include "bondc/simulate/simulator.h"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>

#include <Eigen/Dense>
#include <cvodes/cvodes.h>
#include <idas/idas.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

namespace bondc::simulate {
namespace {

/// What the SUNDIALS callbacks need: the model, its parameters and inputs.
struct Problem {
  const bondc_model_abi* m = nullptr;
  std::vector<double> params;
  const InputFunction* inputs = nullptr;
  std::vector<double> u, power, effort, flow;

  void eval_inputs(double t) {
    if (m->n_inputs > 0) (*inputs)(t, u.data());
  }
  // Quadratures: [sum of port powers, dissipated power].
  void quadratures(double t, const double* y, const double* yp, double* q) {
    eval_inputs(t);
    m->port_powers(params.data(), t, y, yp, u.data(), power.data());
    q[0] = 0.0;
    for (double p : power) q[0] += p;
    q[1] = m->dissipated_power(params.data(), t, y, yp, u.data());
  }
};

int cvode_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
  auto* p = static_cast<Problem*>(data);
  p->eval_inputs(t);
  p->m->derivatives(p->params.data(), t, N_VGetArrayPointer(y), p->u.data(), N_VGetArrayPointer(ydot));
  for (sunindextype i = 0; i < N_VGetLength(ydot); ++i)
    if (!std::isfinite(N_VGetArrayPointer(ydot)[i])) return 1;  // recoverable: CVODE retries smaller
  return 0;
}

int cvode_quad(sunrealtype t, N_Vector y, N_Vector q, void* data) {
  auto* p = static_cast<Problem*>(data);
  p->quadratures(t, N_VGetArrayPointer(y), nullptr, N_VGetArrayPointer(q));
  return 0;
}

int ida_res(sunrealtype t, N_Vector y, N_Vector yp, N_Vector r, void* data) {
  auto* p = static_cast<Problem*>(data);
  p->eval_inputs(t);
  p->m->residual(p->params.data(), t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), p->u.data(),
                 N_VGetArrayPointer(r));
  for (sunindextype i = 0; i < N_VGetLength(r); ++i)
    if (!std::isfinite(N_VGetArrayPointer(r)[i])) return 1;
  return 0;
}

int ida_quad(sunrealtype t, N_Vector y, N_Vector yp, N_Vector q, void* data) {
  auto* p = static_cast<Problem*>(data);
  p->quadratures(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(q));
  return 0;
}

/// Consistent initial values of F(t, y, y') = 0 when the algebraic rows
/// are constraints g(t, y) = 0 but derivatives of algebraic components
/// appear in the differential rows (storage in derivative causality), which
/// IDACalcIC does not handle. Newton on g for the algebraic components of y,
/// then y' from the differential rows (linear in y') together with the
/// constraints differentiated once, g_y y' + g_t = 0 (finite differences).
/// Returns false when the constraints cannot be met.
bool initialize_dae(Problem& p, double* y, double* yp, int n) {
  auto residual = [&](double t, const double* yy, const double* yyp) {
    Eigen::VectorXd r(n);
    p.eval_inputs(t);
    p.m->residual(p.params.data(), t, yy, yyp, p.u.data(), r.data());
    return r;
  };
  std::vector<int> alg;
  for (int i = 0; i < n; ++i)
    if (!p.m->differential[i]) alg.push_back(i);
  const int na = int(alg.size());
  auto step_for = [](double v) { return 1e-7 * std::max(1.0, std::abs(v)); };
  for (int it = 0; it < 50; ++it) {
    Eigen::VectorXd r = residual(0.0, y, yp);
    Eigen::VectorXd g(na);
    for (int a = 0; a < na; ++a) g[a] = r[alg[std::size_t(a)]];
    if (g.lpNorm<Eigen::Infinity>() < 1e-14 * std::max(1.0, r.lpNorm<Eigen::Infinity>())) break;
    Eigen::MatrixXd J(na, na);
    for (int b = 0; b < na; ++b) {
      int j = alg[std::size_t(b)];
      double h = step_for(y[j]), keep = y[j];
      y[j] = keep + h;
      Eigen::VectorXd rh = residual(0.0, y, yp);
      y[j] = keep;
      for (int a = 0; a < na; ++a) J(a, b) = (rh[alg[std::size_t(a)]] - r[alg[std::size_t(a)]]) / h;
    }
    Eigen::VectorXd dy = J.fullPivLu().solve(g);
    if (!dy.allFinite()) return false;
    for (int b = 0; b < na; ++b) y[alg[std::size_t(b)]] -= dy[b];
  }
  // y': differential rows F_i(y, y') = 0 are linear in y'; algebraic rows
  // differentiated: (dg/dy) y' = -dg/dt.
  std::vector<double> zero(std::size_t(n), 0.0);
  Eigen::VectorXd r0 = residual(0.0, y, zero.data());
  Eigen::MatrixXd M(n, n);
  Eigen::VectorXd b(n);
  std::vector<double> probe(zero);
  std::vector<double> yy(y, y + n);
  for (int j = 0; j < n; ++j) {
    probe[std::size_t(j)] = 1.0;
    Eigen::VectorXd rp = residual(0.0, y, probe.data());
    probe[std::size_t(j)] = 0.0;
    double h = step_for(y[j]);
    yy[std::size_t(j)] = y[j] + h;
    Eigen::VectorXd ry = residual(0.0, yy.data(), zero.data());
    yy[std::size_t(j)] = y[j];
    for (int i = 0; i < n; ++i) M(i, j) = p.m->differential[i] ? rp[i] - r0[i] : (ry[i] - r0[i]) / h;
  }
  const double ht = 1e-7;
  Eigen::VectorXd rt = residual(ht, y, zero.data());
  for (int i = 0; i < n; ++i) b[i] = p.m->differential[i] ? -r0[i] : -(rt[i] - r0[i]) / ht;
  Eigen::VectorXd v = M.fullPivLu().solve(b);
  if (!v.allFinite() || (M * v - b).lpNorm<Eigen::Infinity>() > 1e-8 * std::max(1.0, b.lpNorm<Eigen::Infinity>()))
    return false;
  for (int i = 0; i < n; ++i) yp[i] = v[i];
  return true;
}

/// Owns the SUNDIALS objects of one run.
struct Sundials {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr, yp = nullptr, q = nullptr, id = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver ls = nullptr;
  SUNNonlinearSolver nls = nullptr;
  void* cvode = nullptr;
  void* ida = nullptr;
  Sundials() { SUNContext_Create(nullptr, &ctx); }
  ~Sundials() {
    if (cvode) CVodeFree(&cvode);
    if (ida) IDAFree(&ida);
    if (nls) SUNNonlinSolFree(nls);
    if (ls) SUNLinSolFree(ls);
    if (A) SUNMatDestroy(A);
    for (N_Vector v : {y, yp, q, id})
      if (v) N_VDestroy(v);
    SUNContext_Free(&ctx);
  }
  Sundials(const Sundials&) = delete;
  Sundials& operator=(const Sundials&) = delete;
};

/// SUNDIALS' *GetReturnFlagName functions return a string the caller frees.
std::string flag_name(char* name) {
  std::string out = name ? name : "unknown flag";
  std::free(name);
  return out;
}

std::string number(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

void write_header(std::ostream& csv, const bondc_model_abi& m) {
  csv << "t";
  for (int i = 0; i < m.n_states; ++i) csv << "," << m.state_names[i];
  for (int j = 0; j < m.n_algebraic; ++j) csv << ",w" << j;
  for (int k = 0; k < m.n_outputs; ++k) csv << ",e_" << m.output_names[k] << ",f_" << m.output_names[k];
  csv << ",H";
  for (int k = 0; k < m.n_ports; ++k) csv << ",P_" << m.port_names[k];
  csv << ",P_diss,E_supplied,E_dissipated\n";
}

}  // namespace

std::string check_time_grid(double t_end, double dt_out) {
  if (!std::isfinite(t_end) || !(t_end > 0.0)) return "--t-end must be a positive finite number of seconds";
  if (!std::isfinite(dt_out) || !(dt_out > 0.0)) return "--dt-out must be a positive finite number of seconds";
  if (t_end / dt_out > kMaxOutputIntervals)
    return "--t-end / --dt-out asks for " + number(t_end / dt_out) + " output rows, more than " +
           number(kMaxOutputIntervals) + "; raise --dt-out";
  // Each output time k dt_out must be a time the integrator can tell from
  // the previous one.
  if (t_end + dt_out == t_end) return "--dt-out is too small to advance the time near --t-end";
  return {};
}

SimulationResult simulate(const bondc_model_abi& m, const SimulationOptions& o, const InputFunction& inputs,
                          std::ostream& csv) {
  SimulationResult r;
  auto fail = [&](const std::string& why) {
    r.error = why;
    return r;
  };
  if (m.abi_version != BONDC_MODEL_ABI_VERSION) return fail("the model was generated for another ABI version");
  if (m.n_states + m.n_algebraic == 0) return fail("model '" + std::string(m.name) + "' has no state to simulate");
  if (std::string why = check_time_grid(o.t_end, o.dt_out); !why.empty()) return fail(why);
  Problem p;
  p.m = &m;
  p.params = o.params.empty() ? std::vector<double>(m.param_defaults, m.param_defaults + m.n_params) : o.params;
  if (int(p.params.size()) != m.n_params) return fail("expected " + std::to_string(m.n_params) + " parameter values");
  p.inputs = &inputs;
  p.u.assign(std::size_t(m.n_inputs), 0.0);
  p.power.assign(std::size_t(m.n_ports), 0.0);
  p.effort.assign(std::size_t(m.n_outputs), 0.0);
  p.flow.assign(std::size_t(m.n_outputs), 0.0);

  Sundials s;
  const sunindextype n = m.n_states + m.n_algebraic;
  s.y = N_VNew_Serial(n, s.ctx);
  s.yp = N_VNew_Serial(n, s.ctx);
  s.q = N_VNew_Serial(2, s.ctx);
  double* y = N_VGetArrayPointer(s.y);
  double* yp = N_VGetArrayPointer(s.yp);
  for (sunindextype i = 0; i < n; ++i) {
    y[i] = i < m.n_states ? (o.initial_state.empty() ? m.initial_state[i] : o.initial_state[std::size_t(i)]) : 0.0;
    yp[i] = 0.0;
  }
  if (!o.initial_state.empty() && int(o.initial_state.size()) != m.n_states)
    return fail("expected " + std::to_string(m.n_states) + " initial state values");
  N_VConst(0.0, s.q);
  s.A = SUNDenseMatrix(n, n, s.ctx);
  s.ls = SUNLinSol_Dense(s.y, s.A, s.ctx);

  const bool dae = m.is_dae != 0;
  if (!dae) {
    s.cvode = CVodeCreate(o.method == Method::kBdf ? CV_BDF : CV_ADAMS, s.ctx);
    CVodeInit(s.cvode, cvode_rhs, 0.0, s.y);
    CVodeSStolerances(s.cvode, o.rtol, o.atol);
    CVodeSetUserData(s.cvode, &p);
    CVodeSetMaxNumSteps(s.cvode, o.max_steps);
    CVodeSetLinearSolver(s.cvode, s.ls, s.A);
    if (o.method == Method::kAdams) {
      // Adams-Moulton for non-stiff models: fixed-point iteration, no Jacobian.
      s.nls = SUNNonlinSol_FixedPoint(s.y, 0, s.ctx);
      CVodeSetNonlinearSolver(s.cvode, s.nls);
    }
    CVodeQuadInit(s.cvode, cvode_quad, s.q);
    CVodeQuadSStolerances(s.cvode, o.rtol, o.atol);
    CVodeSetQuadErrCon(s.cvode, SUNTRUE);
  } else {
    s.id = N_VNew_Serial(n, s.ctx);
    for (sunindextype i = 0; i < n; ++i) N_VGetArrayPointer(s.id)[i] = m.differential[i] ? 1.0 : 0.0;
    bool dependent_states = false;
    for (int i = 0; i < m.n_states; ++i) dependent_states = dependent_states || !m.state_independent[i];
    if (!initialize_dae(p, y, yp, int(n)))
      return fail("no consistent initial values: the constraints of the DAE cannot be met from the given state");
    s.ida = IDACreate(s.ctx);
    IDAInit(s.ida, ida_res, 0.0, s.y, s.yp);
    IDASStolerances(s.ida, o.rtol, o.atol);
    IDASetUserData(s.ida, &p);
    IDASetMaxNumSteps(s.ida, o.max_steps);
    IDASetLinearSolver(s.ida, s.ls, s.A);
    IDASetId(s.ida, s.id);
    // A semi-explicit DAE (algebraic loops only): IDACalcIC refines the
    // algebraic components and the derivatives to IDA's own tolerances.
    if (!dependent_states) {
      int ic = IDACalcIC(s.ida, IDA_YA_YDP_INIT, std::min(o.dt_out, o.t_end));
      if (ic < 0)
        return fail("IDACalcIC found no consistent initial values (" + flag_name(IDAGetReturnFlagName(ic)) + ")");
      IDAGetConsistentIC(s.ida, s.y, s.yp);
    }
    IDAQuadInit(s.ida, ida_quad, s.q);
    IDAQuadSStolerances(s.ida, o.rtol, o.atol);
    IDASetQuadErrCon(s.ida, SUNTRUE);
  }

  p.eval_inputs(0.0);
  r.energy.H0 = m.hamiltonian(p.params.data(), 0.0, y, p.u.data());
  write_header(csv, m);
  auto write_row = [&](double t) {
    const double* q = N_VGetArrayPointer(s.q);
    p.eval_inputs(t);
    const double* ypp = dae ? yp : nullptr;
    m.port_variables(p.params.data(), t, y, ypp, p.u.data(), p.effort.data(), p.flow.data());
    m.port_powers(p.params.data(), t, y, ypp, p.u.data(), p.power.data());
    double diss = m.dissipated_power(p.params.data(), t, y, ypp, p.u.data());
    csv << number(t);
    for (sunindextype i = 0; i < n; ++i) csv << "," << number(y[i]);
    for (int k = 0; k < m.n_outputs; ++k) csv << "," << number(p.effort[std::size_t(k)]) << "," << number(p.flow[std::size_t(k)]);
    csv << "," << number(m.hamiltonian(p.params.data(), t, y, p.u.data()));
    for (double pw : p.power) csv << "," << number(pw);
    csv << "," << number(diss) << "," << number(q[0]) << "," << number(q[1]) << "\n";
    ++r.rows;
  };
  write_row(0.0);

  const long intervals = std::lround(std::ceil(o.t_end / o.dt_out - 1e-9));
  double t = 0.0;
  for (long k = 1; k <= intervals; ++k) {
    double tout = std::min(double(k) * o.dt_out, o.t_end);
    int flag = dae ? IDASolve(s.ida, tout, &t, s.y, s.yp, IDA_NORMAL) : CVode(s.cvode, tout, s.y, &t, CV_NORMAL);
    if (flag < 0) {
      // Name the state component with the largest weighted local error
      // (or the first non-finite one): where the solution went bad.
      N_Vector ele = N_VClone(s.y), ewt = N_VClone(s.y);
      double tcur = t;
      if (dae) {
        IDAGetCurrentTime(s.ida, &tcur);
        IDAGetEstLocalErrors(s.ida, ele);
        IDAGetErrWeights(s.ida, ewt);
      } else {
        CVodeGetCurrentTime(s.cvode, &tcur);
        CVodeGetEstLocalErrors(s.cvode, ele);
        CVodeGetErrWeights(s.cvode, ewt);
      }
      sunindextype worst = 0;
      double worst_err = -1.0;
      for (sunindextype i = 0; i < n; ++i) {
        double e = std::isfinite(y[i]) ? std::abs(N_VGetArrayPointer(ele)[i] * N_VGetArrayPointer(ewt)[i])
                                       : std::numeric_limits<double>::infinity();
        if (e > worst_err) {
          worst_err = e;
          worst = i;
        }
      }
      N_VDestroy(ele);
      N_VDestroy(ewt);
      std::string name = worst < m.n_states ? m.state_names[worst] : "w" + std::to_string(worst - m.n_states);
      r.t_reached = tcur;
      csv.flush();
      return fail(std::string(dae ? "IDA" : "CVODE") + " failed at t = " + number(tcur) + " s (" +
                  flag_name(dae ? IDAGetReturnFlagName(flag) : CVodeGetReturnFlagName(flag)) + "): state '" + name +
                  "' = " + number(y[worst]) + " went bad; the CSV holds the rows up to t = " +
                  number(double(k - 1) * o.dt_out) + " s");
    }
    if (dae)
      IDAGetQuad(s.ida, &t, s.q);
    else
      CVodeGetQuad(s.cvode, &t, s.q);
    write_row(t);
    if (o.progress) o.progress(t);
  }
  // A balance is only reported for the interval that was integrated.
  if (!(t >= o.t_end * (1.0 - 1e-12))) {
    r.t_reached = t;
    return fail("the integration ended at t = " + number(t) + " s, before --t-end " + number(o.t_end) + " s");
  }
  long steps = 0;
  if (dae)
    IDAGetNumSteps(s.ida, &steps);
  else
    CVodeGetNumSteps(s.cvode, &steps);
  r.steps = steps;
  r.ok = true;
  r.t_reached = t;
  p.eval_inputs(t);
  r.energy.H_end = m.hamiltonian(p.params.data(), t, y, p.u.data());
  r.energy.supplied = N_VGetArrayPointer(s.q)[0];
  r.energy.dissipated = N_VGetArrayPointer(s.q)[1];
  r.final_y.assign(y, y + n);
  csv.flush();
  return r;
}

}  // namespace bondc::simulate
