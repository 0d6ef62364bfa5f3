#include "passivity/witness.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace bondc::passivity {

GiNaC::numeric exact_rational(double v) {
  int exponent = 0;
  double mantissa = std::frexp(v, &exponent);  // v = mantissa * 2^exponent, |mantissa| in [0.5, 1)
  auto scaled = static_cast<long>(std::ldexp(mantissa, 53));
  return GiNaC::numeric(scaled) * GiNaC::numeric(2).power(exponent - 53);
}

namespace {

// The exact value of `e` at `at`, when e is a rational function of the
// substituted symbols alone: its numerator and denominator are then
// polynomials, whose substitution cannot meet a pole. (GiNaC throws at a
// pole and leaks what it had built, so a pole is never evaluated.)
std::optional<GiNaC::numeric> exact_value(const GiNaC::ex& e, const GiNaC::exmap& at) {
  GiNaC::lst vars;
  for (const auto& [symbol, value] : at) vars.append(symbol);
  GiNaC::ex fraction = e.normal().numer_denom();
  GiNaC::ex num = fraction.op(0), den = fraction.op(1);
  if (!num.is_polynomial(vars) || !den.is_polynomial(vars)) return std::nullopt;
  GiNaC::ex n = num.subs(at), d = den.subs(at);
  if (!GiNaC::is_a<GiNaC::numeric>(n) || !GiNaC::is_a<GiNaC::numeric>(d) || d.is_zero()) return std::nullopt;
  GiNaC::numeric v = GiNaC::ex_to<GiNaC::numeric>(n) / GiNaC::ex_to<GiNaC::numeric>(d);
  if (!v.is_rational()) return std::nullopt;
  return v;
}

// The parameters an expression depends on, or nullopt when it depends on
// any other symbol.
std::optional<std::vector<int>> parameters_of(const GiNaC::ex& e, const std::map<GiNaC::ex, int, GiNaC::ex_is_less>& index) {
  std::vector<int> out;
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
    auto p = index.find(*it);
    if (p == index.end()) return std::nullopt;
    if (std::find(out.begin(), out.end(), p->second) == out.end()) out.push_back(p->second);
  }
  std::sort(out.begin(), out.end());  // declaration order, not GiNaC's term order
  return out;
}

}  // namespace

std::optional<PortWitness> find_negative_port_value(const GiNaC::ex& e, const std::vector<GiNaC::realsymbol>& port,
                                                    const ir::Graph& graph, const symbolic::Symbols& symbols) {
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> index;
  for (std::size_t p = 0; p < graph.params.size(); ++p) index.emplace(symbols.param(int(p)), int(p));
  GiNaC::exmap at;
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
    auto p = index.find(*it);
    bool is_port = std::any_of(port.begin(), port.end(), [&](const GiNaC::realsymbol& s) { return it->is_equal(s); });
    if (p == index.end() && !is_port) return std::nullopt;
    if (p != index.end()) {
      double value = graph.params[std::size_t(p->second)].value;
      if (!std::isfinite(value)) return std::nullopt;
      at[*it] = exact_rational(value);
    }
  }
  for (const GiNaC::numeric& magnitude : {GiNaC::numeric(1, 1000), GiNaC::numeric(1, 10), GiNaC::numeric(1),
                                          GiNaC::numeric(10), GiNaC::numeric(1000)})
    for (int sign : {1, -1}) {
      GiNaC::numeric v = sign * magnitude;
      for (const GiNaC::realsymbol& s : port) at[s] = v;
      auto value = exact_value(e, at);
      if (value && value->is_negative()) return PortWitness{v, *value};
    }
  return std::nullopt;
}

std::optional<Witness> find_negative(const std::vector<GiNaC::ex>& expressions, const ir::Graph& graph,
                                     const symbolic::Symbols& symbols) {
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> index;
  for (std::size_t p = 0; p < graph.params.size(); ++p) index.emplace(symbols.param(int(p)), int(p));

  for (const GiNaC::ex& e : expressions) {
    auto involved = parameters_of(e, index);
    if (!involved || std::any_of(involved->begin(), involved->end(), [&](int p) {
          return !std::isfinite(graph.params[std::size_t(p)].value);
        }))
      continue;
    // The finite ends of the declared ranges, per involved parameter.
    std::vector<std::vector<double>> ends;
    for (int p : *involved) {
      const ir::Param& param = graph.params[std::size_t(p)];
      std::vector<double> v;
      for (double end : {param.lower, param.upper})
        if (param.has_range && std::isfinite(end) && end != param.value) v.push_back(end);
      ends.push_back(v);
    }
    auto try_point = [&](const std::vector<std::pair<int, double>>& moved) -> std::optional<Witness> {
      GiNaC::exmap at;
      for (int p : *involved) at[symbols.param(p)] = exact_rational(graph.params[std::size_t(p)].value);
      for (const auto& [p, v] : moved) at[symbols.param(p)] = exact_rational(v);
      auto value = exact_value(e, at);
      if (value && value->is_negative()) return Witness{moved, e, *value};
      return std::nullopt;
    };
    if (auto w = try_point({})) return w;
    for (std::size_t k = 0; k < involved->size(); ++k)
      for (double v : ends[k])
        if (auto w = try_point({{(*involved)[k], v}})) return w;
    if (involved->size() > std::size_t(kMaxWitnessParams)) continue;
    // Every corner: each parameter at its value or at one of its ends.
    std::vector<std::size_t> choice(involved->size(), 0);
    while (true) {
      std::size_t k = 0;
      while (k < choice.size() && ++choice[k] > ends[k].size()) choice[k++] = 0;
      if (k == choice.size()) break;
      std::vector<std::pair<int, double>> moved;
      for (std::size_t j = 0; j < choice.size(); ++j)
        if (choice[j] > 0) moved.emplace_back((*involved)[j], ends[j][choice[j] - 1]);
      if (auto w = try_point(moved)) return w;
    }
  }
  return std::nullopt;
}

}  // namespace bondc::passivity
