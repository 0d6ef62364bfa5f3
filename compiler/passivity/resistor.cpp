// Resistors: dissipative when e^T f >= 0 for every value of their port
// variables (and of the states, inputs and parameters their law reads).

#include <map>

#include "passivity/checks.h"
#include "passivity/psd.h"
#include "symbolic/lower.h"

namespace bondc::passivity {
namespace {

std::vector<GiNaC::realsymbol> port_symbols(const std::string& name, int n) {
  std::vector<GiNaC::realsymbol> out;
  for (int k = 0; k < n; ++k) out.emplace_back(n == 1 ? name : name + "_" + std::to_string(k));
  return out;
}

}  // namespace

void check_resistor(const Context& cx, int element, Report& out) {
  const ir::Element& el = cx.graph.elements[std::size_t(element)];
  if (!el.law) return;
  int n = std::max(el.dim, 1);
  std::vector<GiNaC::realsymbol> e = port_symbols("e", n), f = port_symbols("f", n);
  symbolic::LowerContext lcx;
  lcx.symbols = &cx.symbols;
  lcx.port = [&](int, bool effort) {
    const auto& v = effort ? e : f;
    GiNaC::matrix m(unsigned(v.size()), 1);
    for (unsigned k = 0; k < v.size(); ++k) m(k, 0) = v[k];
    return m;
  };
  symbolic::Lowered law = symbolic::lower(*el.law, lcx);
  if (!law.value || law.value->rows() != unsigned(n) || law.value->cols() != 1) return;
  bool gives_effort = el.law_kind == ir::LawKind::kEffort;
  const std::vector<GiNaC::realsymbol>& in = gives_effort ? f : e;
  const char* in_name = gives_effort ? "f" : "e";
  const char* out_name = gives_effort ? "e" : "f";

  // Linear through the origin: out = K in, and e^T f = in^T K in. Linear
  // means a polynomial of degree 1 in the port variables, not a zero second
  // derivative: sign(f) has derivative 0 but is no linear law.
  symbolic::SparseMatrix K(static_cast<unsigned>(n), static_cast<unsigned>(n));
  symbolic::SymbolColumns column_of;
  GiNaC::exmap origin;
  for (unsigned k = 0; k < unsigned(n); ++k) {
    origin[in[k]] = 0;
    column_of.emplace(in[k], k);
  }
  bool linear = true;
  bool defined = true;  // the law has a value for every port value (e = c/f has none at f = 0)
  GiNaC::exvector products;
  std::vector<GiNaC::ex> at_origin;
  for (unsigned r = 0; r < unsigned(n); ++r) {
    auto small = expanded_if_small((*law.value)(r, 0));
    GiNaC::ex o = small.value_or((*law.value)(r, 0));
    defined = defined && bound((*law.value)(r, 0), cx.domain).defined;
    products.push_back(o * in[r]);
    // Only the port variables that occur in o are differentiated by (K is
    // sparse for a component-wise law), and only they can make o non-polynomial.
    symbolic::SparseMatrix::Row row = symbolic::sparse_gradient(o, column_of);
    GiNaC::lst vars;
    for (const auto& [c, d] : row) vars.append(in[c]);
    // A law polynomial in its port variable can be evaluated at 0 (no pole).
    bool polynomial = small && o.is_polynomial(vars);
    at_origin.push_back(polynomial ? o.subs(origin, GiNaC::subs_options::no_pattern).normal() : GiNaC::ex(0));
    linear = linear && polynomial && at_origin.back().is_zero();
    for (const auto& [c, d] : row) {
      if (!linear) break;
      GiNaC::ex entry = d.normal();
      linear = !symbolic::holds_any(entry, column_of);
      K.set(r, c, entry);
    }
  }

  const GiNaC::ex power = symbolic::sum(products);  // e^T f
  auto origin_note = [&](Diagnostic& d) {
    for (unsigned r = 0; r < unsigned(n); ++r)
      if (!at_origin[r].is_zero()) {
        add_note(d, std::string("at ") + in_name + " = 0 its law gives " + out_name + " = " + text(at_origin[r]) +
                        ": a dissipative law passes through the origin");
        return;
      }
  };
  std::string limit;  // why the matrix test was not attempted, when it was not
  if (linear) {
    PsdProof psd = prove_psd(K, cx.domain);
    limit = psd.limit;
    if (psd.proved) {
      out.checks.push_back({Check::Subject::kResistor, element, Status::kProved,
                            n == 1 ? "linear, coefficient >= 0" : "linear, coefficient matrix positive semi-definite"});
      return;
    }
    if (auto w = find_negative(psd.open_minors, cx.graph, cx.symbols)) {
      out.checks.push_back({Check::Subject::kResistor, element, Status::kNotProved, "negative resistance"});
      Diagnostic& d = out.obstacle("passivity-negative-resistance", el.law_range,
                                   "resistor '" + el.name + "' can supply energy: its law is linear and " +
                                       (n == 1 ? "its coefficient" : "the symmetric part of its coefficient matrix") +
                                       " can be negative");
      add_witness_notes(cx, d, *w, n == 1 ? std::string("d") + out_name + "/d" + in_name + " =" : "the principal minor");
      return;
    }
  } else if (defined && proves_nonnegative(power, cx.domain)) {
    out.checks.push_back({Check::Subject::kResistor, element, Status::kProved, "e*f >= 0"});
    return;
  } else if (auto w = find_negative_port_value(power, in, cx.graph, cx.symbols)) {
    out.checks.push_back({Check::Subject::kResistor, element, Status::kNotProved, "negative resistance"});
    Diagnostic& d = out.obstacle("passivity-negative-resistance", el.law_range,
                                 "resistor '" + el.name + "' can supply energy: e*f < 0 for some " + in_name);
    add_note(d, "e*f = " + text(expanded_if_small(power).value_or(power)));
    add_note(d, std::string("at ") + in_name + " = " + text(w->at) + " (SI) with the parameters at their values, e*f = " +
                    text(GiNaC::ex_to<GiNaC::numeric>(w->value).to_double()) + " < 0");
    origin_note(d);
    return;
  }
  out.checks.push_back({Check::Subject::kResistor, element, Status::kNotProved, "e*f >= 0 not shown"});
  Diagnostic& d = out.obstacle("passivity-unproved-dissipation", el.law_range,
                               "resistor '" + el.name + "' is not shown to be dissipative (e*f >= 0)");
  add_note(d, "e*f = " + text(expanded_if_small(power).value_or(power)) + ", with " + assumptions(cx, power));
  if (!limit.empty()) add_note(d, "the coefficient matrix is not shown positive semi-definite: " + limit);
  if (!defined)
    add_note(d, std::string("the law has no value for some ") + in_name +
                    " (a division by a value that may be 0, the root or logarithm of one that may be negative)");
  origin_note(d);
}

}  // namespace bondc::passivity
