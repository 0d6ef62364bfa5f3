// The interconnection: power continuity of the Dirac structure and the
// matrices of the port-Hamiltonian form.

#include "passivity/checks.h"
#include "passivity/psd.h"

namespace bondc::passivity {
namespace {

constexpr std::size_t kShownEntries = 3;

bool is_zero(const symbolic::SparseMatrix& m) {
  for (unsigned r = 0; r < m.rows(); ++r)
    for (const auto& [c, v] : m.row(r))
      if (!v.normal().is_zero()) return false;
  return true;
}

// Whether `v` holds an entry of the modulus of a NullspaceProjection or a
// DynamicDecoupling, whose lack of power continuity
// check_controller_element() reports at the element.
bool through_projection(const Context& cx, const GiNaC::ex& v) {
  for (const equations::ControllerTerms& c : cx.equations.controllers)
    if (ir::is_controller_mtf(c.kind))
      for (unsigned r = 0; r < c.N.rows(); ++r)
        for (unsigned k = 0; k < c.N.cols(); ++k)
          if (v.has(c.N(r, k))) return true;
  return false;
}

}  // namespace

void check_power_continuity(const Context& cx, Report& out) {
  const symbolic::SparseMatrix& psi = cx.equations.psi;
  symbolic::SparseMatrix sum = psi.add(psi.transpose());
  std::vector<std::string> entries;
  std::size_t projected = 0;
  for (unsigned r = 0; r < sum.rows(); ++r)
    for (const auto& [c, entry] : sum.row(r)) {
      if (c < r) continue;
      GiNaC::ex v = entry.normal();
      if (v.is_zero()) continue;
      if (through_projection(cx, v))
        ++projected;
      else
        entries.push_back("(" + cx.equations.psi_labels[r] + ", " + cx.equations.psi_labels[c] + "): " + text(v));
    }
  std::string ports = std::to_string(psi.rows()) + " port variables";
  if (entries.empty()) {
    out.checks.push_back(projected == 0 ? Check{Check::Subject::kPowerContinuity, -1, Status::kProved,
                                                "Psi + Psi^T = 0 over " + ports}
                                        : Check{Check::Subject::kPowerContinuity, -1, Status::kNotProved,
                                                std::to_string(projected) + " nonzero entries of Psi + Psi^T, all "
                                                "through projections or decouplings (reported there)"});
    return;
  }
  out.checks.push_back({Check::Subject::kPowerContinuity, -1, Status::kNotProved,
                        std::to_string(entries.size()) + " nonzero entries of Psi + Psi^T"});
  Diagnostic& d = out.obstacle("passivity-power-continuity", {},
                               "the junction structure of '" + cx.graph.model +
                                   "' is not power continuous: Psi + Psi^T has " + std::to_string(entries.size()) +
                                   " nonzero entries over " + ports);
  for (std::size_t k = 0; k < entries.size() && k < kShownEntries; ++k) add_note(d, "entry " + entries[k]);
  add_note(d, "power is created or lost inside the interconnection, outside every element and port");
}

void check_ph_form(const Context& cx, bool rest_proved, Report& out) {
  if (!cx.equations.ph) {
    out.checks.push_back({Check::Subject::kPhForm, -1, Status::kNotApplicable,
                          "no matrix form: " + cx.equations.ph_missing_reason});
    return;
  }
  const equations::PhForm& ph = *cx.equations.ph;
  if (!is_zero(ph.J.add(ph.J.transpose()))) {
    out.checks.push_back({Check::Subject::kPhForm, -1, Status::kNotProved, "J + J^T != 0"});
    out.obstacle("passivity-ph-form", {},
                 "the interconnection matrix J of '" + cx.graph.model + "' is not skew-symmetric");
    return;
  }
  // W = [R P; P^T S]: the dissipation z^T R z + 2 z^T P u + u^T S u.
  unsigned nz = ph.R.rows(), nu = ph.S.rows();
  symbolic::SparseMatrix W(nz + nu, nz + nu);
  for (unsigned r = 0; r < nz; ++r) {
    for (const auto& [c, v] : ph.R.row(r)) W.set(r, c, v);
    for (const auto& [c, v] : ph.P.row(r)) {
      W.set(r, nz + c, v);
      W.set(nz + c, r, v);
    }
  }
  for (unsigned r = 0; r < nu; ++r)
    for (const auto& [c, v] : ph.S.row(r)) W.set(nz + r, nz + c, v);
  const std::string what = nu ? "[R P; P^T S]" : "R";
  // Through a robot frame, W holds J_b(q)^T D J_b(q) with J_b's 6n entries as
  // opaque symbols: its principal minors neither expand in reasonable time
  // nor can be evaluated. What the resistors and power continuity imply is
  // then the whole argument.
  symbolic::SymbolColumns jacobians;
  for (const equations::RobotTerms& r : cx.equations.robots)
    for (const auto& f : r.frames)
      for (unsigned i = 0; i < f.J.rows(); ++i)
        for (unsigned j = 0; j < f.J.cols(); ++j) jacobians.emplace(f.J(i, j), 0);
  bool robot_terms = false;
  for (unsigned r = 0; r < W.rows() && !robot_terms; ++r)
    for (const auto& [c, v] : W.row(r)) robot_terms = robot_terms || symbolic::holds_any(v, jacobians);
  if (robot_terms) {
    out.checks.push_back(rest_proved ? Check{Check::Subject::kPhForm, -1, Status::kImplied,
                                             "J = -J^T; " + what + " positive semi-definite, as power continuity "
                                             "and the dissipative resistors imply (it holds robot Jacobians)"}
                                     : Check{Check::Subject::kPhForm, -1, Status::kNotProved,
                                             "J = -J^T; " + what + " holds robot Jacobians, not shown positive "
                                             "semi-definite"});
    return;
  }
  PsdProof proof = prove_psd(W, cx.domain);
  if (proof.proved) {
    out.checks.push_back({Check::Subject::kPhForm, -1, Status::kProved,
                          "J = -J^T, " + what + " positive semi-definite"});
    return;
  }
  if (!rest_proved) {
    out.checks.push_back({Check::Subject::kPhForm, -1, Status::kNotProved,
                          "J = -J^T; " + what + " not shown positive semi-definite" +
                              (proof.limit.empty() ? "" : " (" + proof.limit + ")")});
    return;
  }
  // Power continuity and dissipative resistors imply W >= 0 (docs/design.md):
  // a counterexample means the derived equations contradict the graph.
  auto witness = find_negative(proof.open_minors, cx.graph, cx.symbols);
  if (!witness) {
    out.checks.push_back({Check::Subject::kPhForm, -1, Status::kImplied,
                          "J = -J^T; " + what + " positive semi-definite, as power continuity and the "
                                                "dissipative resistors imply"});
    return;
  }
  out.checks.push_back({Check::Subject::kPhForm, -1, Status::kNotProved, what + " has a negative principal minor"});
  Diagnostic& d = out.obstacle("passivity-ph-form", {},
                               "the dissipation matrix " + what + " of '" + cx.graph.model +
                                   "' is not positive semi-definite, although every resistor is dissipative");
  add_witness_notes(cx, d, *witness, "the principal minor");
}

}  // namespace bondc::passivity
