#include "ir/elaborate.h"

#include <cmath>
#include <algorithm>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <sstream>

#include "bondc/robot/urdf_loader.h"
#include "ir/robot_element.h"
#include "support/spelling.h"

namespace bondc {
namespace {

using ir::ElementKind;

// A submodel port while elaborating: a placeholder with an inner bond (from
// inside the model) and an outer bond (from the instantiating model). The two
// are joined into one bond once everything is connected. Bond ends refer to
// proxies with negative indices (see proxy_ref).
struct Proxy {
  std::string name;       // qualified: "front.hub"
  std::string port;       // as declared: "hub"
  SourceRange decl;       // the port declaration
  SourceRange instance;   // the instance declaration
  int bonds[2] = {-1, -1};  // [inner, outer]
};
constexpr int proxy_ref(int k) { return -2 - k; }
constexpr int proxy_index(int ref) { return -2 - ref; }

struct Symbol {
  // kBoundParam: a parameter whose value is an expression of other
  // parameters (an override `c = c_top` or a default `b = 2*c`); it is no
  // parameter of its own, every use reads that expression.
  enum class Kind { kParam, kBoundParam, kInput, kElement, kInstance, kPort, kGuard, kRobot, kReserved };
  Kind kind;
  int index;  // param, bound param, input, element, scope (instance), proxy/element (port), guard or robot
  SourceRange range;
};

struct Scope {
  std::string prefix;  // "" for the top model, "front." inside instance front
  const ast::Model* model = nullptr;
  int instance = -1;
  bool top = false;
  std::map<std::string, Symbol, std::less<>> names;  // transparent: AST names are views
};

// What a bond end resolved to.
struct End {
  int node = -1;  // element index, or proxy_ref(k)
  int slot = -1;  // index into the node's bond list; -1 appends (junctions)
};

const char* symbol_kind_name(Symbol::Kind k) {
  switch (k) {
    case Symbol::Kind::kParam:
    case Symbol::Kind::kBoundParam: return "parameter";
    case Symbol::Kind::kInput: return "input";
    case Symbol::Kind::kElement: return "element";
    case Symbol::Kind::kInstance: return "submodel instance";
    case Symbol::Kind::kPort: return "port";
    case Symbol::Kind::kGuard: return "guard";
    case Symbol::Kind::kRobot: return "robot";
    case Symbol::Kind::kReserved: return "reserved declaration";
  }
  return "name";
}

// "a parameter", "an element", "an input".
std::string a_symbol_kind(Symbol::Kind k) {
  std::string name = symbol_kind_name(k);
  return (std::string("aeiou").find(name[0]) != std::string::npos ? "an " : "a ") + name;
}

const std::vector<std::string>& allowed_fields(ElementKind k) {
  static const std::map<ElementKind, std::vector<std::string>> table = {
      {ElementKind::kSe, {"e"}},     {ElementKind::kSf, {"f"}},
      {ElementKind::kC, {"state", "H", "guard"}}, {ElementKind::kI, {"state", "H", "guard"}},
      {ElementKind::kR, {"e", "f"}}, {ElementKind::kTF, {"r"}},
      {ElementKind::kGY, {"r"}},     {ElementKind::kMTF, {"r"}},
      {ElementKind::kMGY, {"r"}},    {ElementKind::kZero, {}},
      {ElementKind::kOne, {}},
  };
  return table.at(k);
}

std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", '" : "'") + items[i] + "'";
  return s;
}

// The element kind of a declaration's type: a primitive kind, or the Se or R
// a controller element is.
std::optional<ElementKind> node_kind(const std::string& text) {
  if (auto k = ir::parse_kind(text)) return k;
  if (auto c = ir::parse_controller_kind(text)) {
    if (*c == ir::ControllerKind::kCartesianDamper || *c == ir::ControllerKind::kNullspaceDamper) return ElementKind::kR;
    if (ir::is_controller_mtf(*c)) return ElementKind::kMTF;
    return ElementKind::kSe;
  }
  return std::nullopt;
}

// The fields of a controller element, each with what it holds.
struct ControllerField {
  const char* name;
  int size;  // components of a list (0: one per joint); 1 for a scalar (a scalar also fills a list)
};
const std::vector<ControllerField>& controller_fields(ir::ControllerKind k) {
  static const std::vector<ControllerField> spring = {
      {"K_p", 3},         {"K_eps", 3},     {"position", 3},     {"orientation", 3}, {"shaped_under", 1},
      {"mass_ratio", 1},  {"robot_mass", 1}, {"eccentricity", 1}, {"guard", 1}};
  static const std::vector<ControllerField> damper = {
      {"spring", 1}, {"zeta_p", 3}, {"zeta_eps", 3}, {"max_mass", 1}, {"max_inertia", 1}};
  static const std::vector<ControllerField> joint_spring = {{"K", 0}, {"q_rest", 0}};
  static const std::vector<ControllerField> projection = {{"task", 1}};
  static const std::vector<ControllerField> nullspace_damper = {{"beta_ns", 1}};
  static const std::vector<ControllerField> budget = {{"L_max", 1}, {"Omega", 1}, {"K_star", 1}, {"rho_max", 1}};
  static const std::vector<ControllerField> decoupling = {{"task", 1}, {"task_mass", 1}, {"task_inertia", 1}};
  static const std::vector<ControllerField> none = {};
  switch (k) {
    case ir::ControllerKind::kCartesianSpring: return spring;
    case ir::ControllerKind::kCartesianDamper: return damper;
    case ir::ControllerKind::kJointSpring: return joint_spring;
    case ir::ControllerKind::kNullspaceProjection: return projection;
    case ir::ControllerKind::kNullspaceDamper: return nullspace_damper;
    case ir::ControllerKind::kEnergyBudget: return budget;
    case ir::ControllerKind::kDynamicDecoupling: return decoupling;
    default: return none;
  }
}

class Elaborator {
 public:
  Elaborator(const LoadedProgram& program, DiagnosticEngine& diags, const ElaborateOptions& options)
      : program_(program), diags_(diags), options_(options) {}

  std::optional<ir::Graph> run() {
    if (program_.root < 0) return std::nullopt;
    collect_models();
    const ast::Model* top = find_top();
    if (!top) return std::nullopt;
    graph_.model = top->name.text;
    active_.insert(top);
    instantiate(*top, "", -1, nullptr, nullptr, 0);
    active_.erase(top);
    if (diags_.limit_reached()) return graph_;
    check_connected();
    join_ports();
    compact_bonds();
    infer_dimensions();
    bind_controller_elements();
    return std::move(graph_);
  }

 private:
  // --- models ------------------------------------------------------------------
  void collect_models() {
    for (const ast::Module& m : program_.modules) {
      for (const ast::Model& model : m.models) {
        auto [it, inserted] = models_.emplace(model.name.text, &model);
        if (!inserted) {
          diags_.error("duplicate-model", model.name.range, "redefinition of model '" + model.name.text + "'")
              .note(it->second->name.range, "previous definition is here");
        }
      }
    }
  }

  const ast::Model* find_top() {
    const ast::Module& root = program_.modules[static_cast<std::size_t>(program_.root)];
    if (!options_.top.empty()) {
      auto it = models_.find(options_.top);
      if (it != models_.end()) return it->second;
      std::vector<std::string> names;
      for (auto& [n, _] : models_) names.push_back(n);
      auto d = diags_.error("unknown-top-model", {}, "no model named '" + options_.top + "' (from --top)");
      if (auto s = closest_spelling(options_.top, names)) d.note("did you mean '" + *s + "'?");
      return nullptr;
    }
    if (root.models.empty()) {
      diags_.error("no-model", SourceRange{SourceLocation{root.file, 0}, 0},
                   "this file declares no model; write 'model Name { ... }'");
      return nullptr;
    }
    return &root.models.back();
  }

  // --- scopes ------------------------------------------------------------------
  bool declare(Scope& scope, const ast::Name& name, Symbol symbol) {
    if (name.text.empty() || reserved(name)) return false;
    auto [it, inserted] = scope.names.emplace(name.text, symbol);
    if (!inserted) {
      diags_.error("duplicate-name", name.range, "redefinition of '" + name.text + "'")
          .note(it->second.range, std::string("previous declaration of the ") +
                                      symbol_kind_name(it->second.kind) + " is here");
    }
    return inserted;
  }

  // The built-in names (dsl/reference.md, 2): a declaration of one would be
  // read as the built-in by some passes and as the declaration by others.
  bool reserved(const ast::Name& name) {
    static const std::map<std::string_view, const char*> kBuiltins = {
        {"t", "the time (s)"},
        {"pi", "the constant pi"},
        {"inf", "infinity (in ranges)"},
        {"e", "the effort of an element's own port"},
        {"f", "the flow of an element's own port"}};
    auto it = kBuiltins.find(name.text);
    if (it == kBuiltins.end()) return false;
    diags_.error("reserved-name", name.range, "'" + name.text + "' is a built-in name and cannot be declared")
        .note(std::string("'") + name.text + "' is " + it->second + "; choose another name");
    return true;
  }

  // Reports an unknown name, suggesting a close spelling among the names of
  // the kinds that fit where it was used.
  void undefined(const Scope& scope, const ast::Name& name, const char* what,
                 std::vector<std::string> extra, std::initializer_list<Symbol::Kind> kinds) {
    auto d = diags_.error("undefined-name", name.range,
                          std::string("use of undeclared ") + what + " '" + name.text + "'");
    std::vector<std::string> candidates;
    for (const auto& [n, s] : scope.names)
      if (std::find(kinds.begin(), kinds.end(), s.kind) != kinds.end()) candidates.push_back(n);
    candidates.insert(candidates.end(), extra.begin(), extra.end());
    if (auto s = closest_spelling(name.text, candidates)) {
      auto it = scope.names.find(*s);
      if (it != scope.names.end())
        d.note(it->second.range, "did you mean '" + *s + "'?");
      else
        d.note("did you mean '" + *s + "'?");
    }
  }

  // --- units and constants -------------------------------------------------------
  std::optional<ScaledUnit> eval_unit(const ast::UnitExpr& u) {
    using K = ast::UnitExpr::Kind;
    switch (u.kind) {
      case K::kOne: return ScaledUnit{};
      case K::kSymbol: {
        if (auto s = lookup_unit_symbol(u.symbol)) return s;
        auto d = diags_.error("unknown-unit", u.range, "unknown unit '" + std::string(u.symbol) + "'");
        static const std::vector<std::string> kKnown = {
            "kg", "m", "s", "A", "K", "mol", "cd", "rad", "N", "J", "W", "V", "Ohm", "C", "F",
            "H", "Wb", "Pa", "Hz", "S", "T", "bar", "L", "min", "h", "deg", "mm", "cm", "km", "ms"};
        if (auto s = closest_spelling(std::string(u.symbol), kKnown)) d.note("did you mean '" + *s + "'?");
        return std::nullopt;
      }
      case K::kMul:
      case K::kDiv: {
        auto a = eval_unit(*u.lhs);
        auto b = eval_unit(*u.rhs);
        if (!a || !b) return std::nullopt;
        if (u.kind == K::kMul) return ScaledUnit{a->scale * b->scale, a->unit * b->unit};
        return ScaledUnit{a->scale / b->scale, a->unit / b->unit};
      }
      case K::kPow: {
        auto a = eval_unit(*u.lhs);
        if (!a) return std::nullopt;
        ScaledUnit out{std::pow(a->scale, double(u.power.num) / u.power.den), a->unit.pow(u.power)};
        if (out.unit.valid()) return out;
        diags_.error("unit-exponent-range", u.range, "this unit's exponents are out of range");
        return std::nullopt;
      }
    }
    return std::nullopt;
  }

  struct Quantity {
    double value;
    Unit unit;
  };

  // Evaluates a parameter expression: numbers, earlier parameters, pi, inf and
  // the pure math functions. Anything that varies in time is rejected.
  std::optional<Quantity> eval_constant(const ast::Expr& e, const Scope& scope) {
    using K = ast::Expr::Kind;
    switch (e.kind) {
      case K::kError: return std::nullopt;
      case K::kNumber: return Quantity{e.number, {}};
      case K::kName: {
        auto it = scope.names.find(e.name);
        if (it != scope.names.end() && it->second.kind == Symbol::Kind::kParam) {
          const ir::Param& p = graph_.params[static_cast<std::size_t>(it->second.index)];
          return Quantity{p.value, p.unit};
        }
        if (it != scope.names.end() && it->second.kind == Symbol::Kind::kBoundParam)
          return bound_params_[static_cast<std::size_t>(it->second.index)].value;
        if (it == scope.names.end() && e.name == "pi") return Quantity{std::numbers::pi, {}};
        if (it == scope.names.end() && e.name == "inf")
          return Quantity{std::numeric_limits<double>::infinity(), {}};
        if (it != scope.names.end()) {
          diags_.error("param-not-constant", e.range,
                       std::string("a parameter value must be constant, but '") + std::string(e.name) + "' is " +
                           a_symbol_kind(it->second.kind))
              .note(it->second.range, "'" + std::string(e.name) + "' declared here");
        } else {
          undefined(scope, {std::string(e.name), e.range}, "parameter", {"pi", "inf"},
                    {Symbol::Kind::kParam, Symbol::Kind::kBoundParam});
        }
        return std::nullopt;
      }
      case K::kUnary: {
        auto a = eval_constant(*e.args[0], scope);
        if (!a) return std::nullopt;
        if (e.op == '-') a->value = -a->value;
        return a;
      }
      case K::kBinary: {
        auto a = eval_constant(*e.args[0], scope);
        auto b = eval_constant(*e.args[1], scope);
        if (!a || !b) return std::nullopt;
        switch (e.op) {
          case '+':
          case '-':
            if (!(a->unit == b->unit)) {
              diags_.error("unit-mismatch", e.range,
                           "cannot add '" + a->unit.str() + "' and '" + b->unit.str() + "'");
              return std::nullopt;
            }
            return Quantity{e.op == '+' ? a->value + b->value : a->value - b->value, a->unit};
          case '*': return Quantity{a->value * b->value, a->unit * b->unit};
          case '/': return Quantity{a->value / b->value, a->unit / b->unit};
          case '^': {
            if (!b->unit.is_dimensionless()) {
              diags_.error("unit-mismatch", e.args[1]->range, "an exponent must be dimensionless");
              return std::nullopt;
            }
            if (a->unit.is_dimensionless()) return Quantity{std::pow(a->value, b->value), {}};
            Rational p = Rational::twelfths(b->value);
            if (!p.valid() || !a->unit.pow(p).valid()) {
              diags_.error("unit-exponent-range", e.args[1]->range,
                           "this exponent takes the unit '" + a->unit.str() + "' past the range of unit exponents");
              return std::nullopt;
            }
            if (std::abs(double(p.num) / p.den - b->value) > 1e-12) {
              diags_.error("unit-mismatch", e.args[1]->range,
                           "a quantity with unit '" + a->unit.str() + "' needs a rational exponent");
              return std::nullopt;
            }
            return Quantity{std::pow(a->value, b->value), a->unit.pow(p)};
          }
          default: return std::nullopt;
        }
      }
      case K::kCall: {
        const ir::Builtin* b = ir::find_builtin(e.name);
        if (!b || b->arity != 1 || e.name == "norm" || e.name == "sum") {
          diags_.error("param-not-constant", e.range,
                       "'" + std::string(e.name) + "' cannot be used in a parameter value");
          return std::nullopt;
        }
        if (e.args.size() != 1) {
          diags_.error("wrong-arity", e.range, "'" + std::string(e.name) + "' takes 1 argument");
          return std::nullopt;
        }
        auto a = eval_constant(*e.args[0], scope);
        if (!a) return std::nullopt;
        // sqrt and abs keep (a power of) the unit, sign drops it; the others
        // take a dimensionless argument.
        if (e.name == "sqrt") return Quantity{std::sqrt(a->value), a->unit.pow({1, 2})};
        if (e.name == "abs") return Quantity{std::abs(a->value), a->unit};
        if (e.name == "sign") return Quantity{double((a->value > 0) - (a->value < 0)), {}};
        static const std::map<std::string, double (*)(double), std::less<>> kFns = {
            {"sin", [](double x) { return std::sin(x); }},   {"cos", [](double x) { return std::cos(x); }},
            {"tan", [](double x) { return std::tan(x); }},   {"asin", [](double x) { return std::asin(x); }},
            {"acos", [](double x) { return std::acos(x); }}, {"atan", [](double x) { return std::atan(x); }},
            {"exp", [](double x) { return std::exp(x); }},   {"log", [](double x) { return std::log(x); }},
            {"tanh", [](double x) { return std::tanh(x); }},
        };
        if (!a->unit.is_dimensionless()) {
          diags_.error("unit-mismatch", e.args[0]->range,
                       "the argument of '" + std::string(e.name) + "' must be dimensionless, not '" + a->unit.str() + "'");
          return std::nullopt;
        }
        return Quantity{kFns.find(e.name)->second(a->value), {}};
      }
      case K::kMember:
      case K::kIndex:
      case K::kList:
        diags_.error("param-not-constant", e.range, "a parameter value must be a scalar constant");
        return std::nullopt;
    }
    return std::nullopt;
  }

  // A number written next to a unit is in that unit; an expression that
  // carries a unit of its own must carry the declared one and is SI already.
  std::optional<double> value_in_unit(const ast::Expr& e, const Scope& scope, const ScaledUnit& unit,
                                      const std::string& what) {
    auto q = eval_constant(e, scope);
    if (!q) return std::nullopt;
    return in_unit(*q, e, unit, what);
  }
  // The SI value of `q`, the value of `e`, declared in `unit`.
  std::optional<double> in_unit(const Quantity& q, const ast::Expr& e, const ScaledUnit& unit, const std::string& what) {
    if (q.unit.is_dimensionless()) return q.value * unit.scale;
    if (q.unit == unit.unit) return q.value;
    diags_.error("unit-mismatch", e.range,
                 what + " has unit '" + q.unit.str() + "', but '" + unit.unit.str() + "' is declared");
    return std::nullopt;
  }

  // --- instantiation ---------------------------------------------------------------
  // Reserves room for `extra` more entries, keeping the growth geometric (a
  // submodel instantiated many times must not reallocate every time).
  template <typename T, typename Allocator>
  static void grow(std::vector<T, Allocator>& v, std::size_t extra) {
    if (v.size() + extra > v.capacity()) v.reserve(std::max(v.size() + extra, 2 * v.capacity()));
  }

  void instantiate(const ast::Model& model, const std::string& prefix, int instance,
                   const std::vector<ast::Field>* overrides, const Scope* parent, int depth) {
    auto scope_owner = std::make_unique<Scope>();
    Scope& scope = *scope_owner;
    scope.prefix = prefix;
    scope.model = &model;
    scope.instance = instance;
    scope.top = instance < 0;
    scopes_.push_back(std::move(scope_owner));
    if (instance >= 0) instance_scope_[instance] = &scope;
    // Large flat models are the common case: grow the tables once.
    std::size_t hops = 0;
    for (const ast::Bond& b : model.bonds) hops += b.chain.size() - 1;
    grow(graph_.elements, model.declarations.size() + model.ports.size());
    grow(graph_.bonds, hops);
    grow(graph_.params, model.params.size());

    // Inputs first, so that a parameter that reads one is told why it cannot.
    for (const ast::Input& in : model.inputs) {
      auto unit = in.unit ? eval_unit(*in.unit) : std::nullopt;
      int index = static_cast<int>(graph_.inputs.size());
      if (declare(scope, in.name, {Symbol::Kind::kInput, index, in.name.range}))
        graph_.inputs.push_back({prefix + in.name.text, unit ? unit->unit : Unit{}, in.range});
    }
    declare_params(model, scope, overrides, parent);
    for (const ast::Port& port : model.ports) declare_port(scope, port);
    for (const ast::Declaration& d : model.declarations) declare_node(scope, d, depth);
    for (const ast::Robot& r : model.robots) declare_robot(scope, r);
    for (const ast::Declaration& d : model.declarations) declare_state(scope, d);
    std::size_t first_guard = graph_.guards.size();
    for (const ast::Guard& g : model.guards) declare_guard(scope, g);
    for (const ast::Declaration& d : model.declarations) resolve_fields(scope, d);
    warn_unused_guards(first_guard);
    for (const ast::Bond& b : model.bonds) declare_bonds(scope, b);
  }

  void declare_params(const ast::Model& model, Scope& scope, const std::vector<ast::Field>* overrides,
                      const Scope* parent) {
    std::map<std::string, const ast::Field*> given;
    if (overrides) {
      for (const ast::Field& f : *overrides) {
        if (f.is_state) {
          diags_.error("unknown-field", f.range, "a submodel instance takes parameter values, not states");
          continue;
        }
        given.emplace(f.name.text, &f);
      }
    }
    for (const ast::Param& p : model.params) {
      auto unit = p.unit ? eval_unit(*p.unit) : std::nullopt;
      ir::Param param;
      param.name = scope.prefix + p.name.text;
      param.unit = unit ? unit->unit : Unit{};
      param.range = p.range;
      ScaledUnit su = unit.value_or(ScaledUnit{});
      auto it = given.find(p.name.text);
      const ast::Field* override_field = it != given.end() ? it->second : nullptr;
      if (override_field) given.erase(it);
      // The value: the instance's override (read in the instantiating
      // scope) or the default.
      const ast::Expr* value_expr = override_field ? override_field->value : p.value;
      const Scope& value_scope = override_field ? *parent : scope;
      std::string what = (override_field ? "the value of '" : "the default of '") + p.name.text + "'";
      // Evaluated once: for the value and, when it reads parameters, the binding.
      const std::optional<Quantity> given_value = value_expr ? eval_constant(*value_expr, value_scope) : std::nullopt;
      std::optional<double> value;
      if (given_value) value = finite(in_unit(*given_value, *value_expr, su, what), *value_expr, what);
      param.value = value.value_or(0.0);
      if (p.lower && p.upper) {
        auto lo = value_in_unit(*p.lower, scope, su, "the lower bound");
        auto hi = value_in_unit(*p.upper, scope, su, "the upper bound");
        if (lo && hi && (std::isnan(*lo) || std::isnan(*hi))) {
          diags_.error("bad-range", (std::isnan(*lo) ? p.lower : p.upper)->range,
                       "the range of '" + p.name.text + "' has a bound that is not a number");
        } else if (lo && hi) {
          param.lower = *lo;
          param.upper = *hi;
          param.has_range = true;
          if (*lo > *hi) {
            diags_.error("bad-range", p.lower->range, "empty parameter range: lower bound exceeds upper bound");
          } else if (value && (*value < *lo || *value > *hi)) {
            diags_.error("value-out-of-range", value_expr->range,
                         "value of '" + p.name.text + "' lies outside its declared range")
                .note(p.lower->range, "range declared here");
          }
        }
      }
      // A value that reads other parameters binds this one to them: laws
      // read the expression, so the ranges and the generated code are those
      // of the parameters it was bound to, not of a copy of their value.
      if (value && mentions_param(*value_expr, value_scope)) {
        if (auto bound = bind(param, su, *given_value, *value_expr, value_scope, p.name.text)) {
          int index = static_cast<int>(bound_params_.size());
          if (declare(scope, p.name, {Symbol::Kind::kBoundParam, index, p.name.range}))
            bound_params_.push_back({std::move(*bound), {param.value, param.unit}});
          continue;
        }
      }
      int index = static_cast<int>(graph_.params.size());
      if (declare(scope, p.name, {Symbol::Kind::kParam, index, p.name.range})) graph_.params.push_back(param);
    }
    for (auto& [name, field] : given) {
      std::vector<std::string> names;
      for (const ast::Param& p : model.params) names.push_back(p.name.text);
      auto d = diags_.error("unknown-parameter", field->name.range,
                            "model '" + model.name.text + "' has no parameter '" + name + "'");
      if (auto s = closest_spelling(name, names)) d.note("did you mean '" + *s + "'?");
      d.note(model.name.range, "model '" + model.name.text + "' declared here");
    }
  }

  // A parameter value must be a number: 0/0 or inf would reach every law
  // that reads it (inf belongs in ranges only).
  std::optional<double> finite(std::optional<double> v, const ast::Expr& e, const std::string& what) {
    if (v && !std::isfinite(*v)) {
      diags_.error("non-finite-value", e.range, what + " is " + (std::isnan(*v) ? "not a number" : "infinite"))
          .note("values must be finite numbers; 'inf' is meant for ranges");
      return std::nullopt;
    }
    return v;
  }

  // True when `e` reads a parameter of `scope`.
  static bool mentions_param(const ast::Expr& e, const Scope& scope) {
    if (e.kind == ast::Expr::Kind::kName) {
      auto it = scope.names.find(e.name);
      return it != scope.names.end() &&
             (it->second.kind == Symbol::Kind::kParam || it->second.kind == Symbol::Kind::kBoundParam);
    }
    for (const ast::Expr* a : e.args)
      if (mentions_param(*a, scope)) return true;
    return false;
  }

  // The expression parameter `param` (declared in `unit`) is bound to: `e`,
  // whose value is `value`, over the parameters of `scope`, in SI. A plain
  // number next to a scaled unit is in that unit, as in_unit() reads it. A
  // binding to a single parameter with a range must stay inside the bound
  // parameter's own range.
  std::optional<ir::Expr> bind(const ir::Param& param, const ScaledUnit& unit, const Quantity& value, const ast::Expr& e,
                               const Scope& scope, const std::string& name) {
    if (value.unit.is_dimensionless() && !unit.unit.is_dimensionless()) {
      diags_.error("unit-mismatch", e.range,
                   "'" + name + "' has unit '" + unit.unit.str() + "', but the parameters its value reads give '" +
                       value.unit.str() + "'")
          .note("declare the parameters it reads with units, or multiply by the unit");
      return std::nullopt;
    }
    auto definition = resolve(e, ExprContext{&scope});
    if (!definition) return std::nullopt;
    if (value.unit.is_dimensionless() && unit.scale != 1.0) {
      ir::Expr scaled;
      scaled.kind = ir::Expr::Kind::kBinary;
      scaled.op = '*';
      scaled.range = e.range;
      scaled.args = {std::move(*definition), ir::Expr::constant(unit.scale, e.range)};
      definition = std::move(scaled);
    }
    if (param.has_range && definition->kind == ir::Expr::Kind::kParam) {
      const ir::Param& to = graph_.params[static_cast<std::size_t>(definition->index)];
      if (to.has_range && (to.lower < param.lower || to.upper > param.upper))
        diags_.error("value-out-of-range", e.range,
                     "'" + to.name + "' may take values outside the range of '" + name + "'")
            .note(to.range, "'" + to.name + "' ranges over " + ir::range_text(to))
            .note(param.range, "'" + name + "' is declared in " + ir::range_text(param));
    }
    return definition;
  }

  // --- guards ------------------------------------------------------------------
  // `guard tank NAME { x0 = ...; T_min = ...; T_max = ...; }` and `guard
  // passivity_check NAME { budget_max = ...; }`: constants, x0 in sqrt(J)
  // and the energies in J (a plain number is read in that unit, as a
  // parameter default is in the parameter's).
  void declare_guard(Scope& scope, const ast::Guard& g) {
    const bool tank = g.kind.text == "tank";
    if (!tank && g.kind.text != "passivity_check") {
      diags_.error("unknown-kind", g.kind.range, "unknown guard kind '" + g.kind.text + "'")
          .note("the guard kinds are 'tank', an energy tank, and 'passivity_check', the hierarchical passivity "
                "check of shaped impedances (sec. 3.4.6)");
      declare(scope, g.name, {Symbol::Kind::kGuard, -1, g.name.range});
      return;
    }
    ir::Guard guard;
    guard.name = scope.prefix + g.name.text;
    guard.kind = tank ? ir::GuardKind::kTank : ir::GuardKind::kPassivityCheck;
    guard.instance = scope.instance;
    guard.range = g.range;
    guard.name_range = g.name.range;
    struct Slot {
      const char* name;
      ScaledUnit unit;
      double* value;
      bool required;
      const ast::Field* field = nullptr;
    };
    std::vector<Slot> slots;
    if (tank)
      slots = {{"x0", {1.0, Unit::joule().pow({1, 2})}, &guard.x0, true},
               {"T_min", {1.0, Unit::joule()}, &guard.T_min, true},
               {"T_max", {1.0, Unit::joule()}, &guard.T_max, true}};
    else
      slots = {{"budget_max", {1.0, Unit::joule()}, &guard.budget_max, false}};
    const std::string what = (tank ? "energy tank '" : "passivity check '") + g.name.text + "'";
    std::vector<std::string> names;
    for (const Slot& s : slots) names.push_back(s.name);
    for (const ast::Field& f : g.fields) {
      Slot* slot = nullptr;
      for (Slot& s : slots)
        if (!f.is_state && f.name.text == s.name) slot = &s;
      if (!slot) {
        diags_.error("unknown-field", f.is_state ? f.range : f.name.range,
                     what + " has no field '" + (f.is_state ? "state" : f.name.text) + "'")
            .note("its fields are " + join(names));
      } else if (slot->field) {
        diags_.error("duplicate-field", f.range, "'" + g.name.text + "' already has '" + slot->name + "'")
            .note(slot->field->range, "previous one is here");
      } else {
        slot->field = &f;
      }
    }
    bool ok = true;
    for (Slot& s : slots) {
      if (!s.field) {
        if (!s.required) continue;
        diags_.error("missing-field", g.name.range, what + " needs a field '" + s.name + " = ...'")
            .note("x0 (in sqrt(J)) is the initial tank state, T_min and T_max (in J) its limits");
        ok = false;
        continue;
      }
      auto v = value_in_unit(*s.field->value, scope, s.unit, std::string("'") + s.name + "'");
      if (v) *s.value = *v;
      ok = ok && v;
    }
    if (ok && tank)
      ok = tank_limits_valid(guard, slots[0].field->value->range, slots[1].field->value->range,
                             slots[2].field->value->range);
    if (ok && !tank && !(guard.budget_max >= 0 && std::isfinite(guard.budget_max))) {
      diags_.error("bad-guard", slots[0].field->value->range,
                   "budget_max of " + what + " must be non-negative and finite")
          .note("it is the dissipated energy (J) the check keeps for later stiffness increases; 0 pays each "
                "period's increases from that period's dissipation only (eq. 3.52)");
      ok = false;
    }
    int index = ok ? static_cast<int>(graph_.guards.size()) : -1;
    if (declare(scope, g.name, {Symbol::Kind::kGuard, index, g.name.range}) && ok) graph_.guards.push_back(guard);
  }

  // 0 < T_min < T_max and T_min <= x0^2/2 <= T_max, x0 > 0: the tank state
  // x_t = sqrt(2 T) divides the modulation power, so it must stay away from 0.
  bool tank_limits_valid(const ir::Guard& g, SourceRange x0, SourceRange t_min, SourceRange t_max) {
    auto text = [](double v) {
      std::ostringstream s;
      s << v;
      return s.str();
    };
    double level = g.x0 * g.x0 / 2;
    if (!(g.T_min > 0) || !std::isfinite(g.T_min)) {
      diags_.error("bad-guard", t_min, "T_min of energy tank '" + g.name + "' must be positive and finite, not " +
                                           text(g.T_min) + " J")
          .note("the tank state x_t = sqrt(2 T) divides the modulation power; T_min keeps it away from 0");
      return false;
    }
    if (!(g.T_max > g.T_min)) {
      diags_.error("bad-guard", t_max, "T_max of energy tank '" + g.name + "' (" + text(g.T_max) +
                                           " J) must exceed T_min (" + text(g.T_min) + " J)");
      return false;
    }
    if (!(g.x0 > 0) || !std::isfinite(g.x0) || level < g.T_min || level > g.T_max) {
      diags_.error("bad-guard", x0, "the initial energy x0^2/2 = " + text(level) + " J of energy tank '" + g.name +
                                        "' lies outside [T_min, T_max] = [" + text(g.T_min) + ", " + text(g.T_max) +
                                        "] J")
          .note("x0 is the positive initial tank state in sqrt(J): x0 = sqrt(2 * T0) starts the tank at T0");
      return false;
    }
    return true;
  }

  void warn_unused_guards(std::size_t first) {
    for (std::size_t k = first; k < graph_.guards.size(); ++k) {
      bool used = std::any_of(graph_.elements.begin(), graph_.elements.end(),
                              [&](const ir::Element& e) { return e.guard == int(k); });
      if (used) continue;
      const ir::Guard& g = graph_.guards[k];
      const std::string local = g.name.substr(g.name.rfind('.') + 1);
      if (g.kind == ir::GuardKind::kTank)
        diags_.warning("unused-guard", g.name_range, "energy tank '" + g.name + "' guards no storage element")
            .note("name it in the storage it pays for: 'C spring { ...; guard = " + local + "; }'");
      else
        diags_.warning("unused-guard", g.name_range, "passivity check '" + g.name + "' guards no shaped spring")
            .note("name it in the shaped springs it checks: 'CartesianSpring elbow { ...; shaped_under = "
                  "MAIN; guard = " + local + "; }'");
    }
  }

  void declare_port(Scope& scope, const ast::Port& port) {
    if (scope.top) {
      ir::Element e;
      e.kind = ElementKind::kPort;
      e.name = port.name.text;
      e.range = port.range;
      e.name_range = port.name.range;
      e.dim = port.dim.value_or(0);
      e.bonds = {-1};
      e.port_causality = port.causality == ast::PortCausality::kEffortIn ? ir::PortCausality::kEffortIn
                         : port.causality == ast::PortCausality::kFlowIn ? ir::PortCausality::kFlowIn
                                                                         : ir::PortCausality::kFree;
      int index = static_cast<int>(graph_.elements.size());
      if (declare(scope, port.name, {Symbol::Kind::kPort, index, port.name.range}))
        graph_.elements.push_back(std::move(e));
      return;
    }
    if (port.causality != ast::PortCausality::kFree) {
      diags_.warning("ignored-port-causality", port.range,
                     "the causality of port '" + port.name.text + "' is ignored inside a submodel")
          .note("only the ports of the analysed (top) model meet the environment");
    }
    Proxy proxy;
    proxy.name = scope.prefix + port.name.text;
    proxy.port = port.name.text;
    proxy.decl = port.name.range;
    proxy.instance = graph_.instances[static_cast<std::size_t>(scope.instance)].range;
    int k = static_cast<int>(proxies_.size());
    if (declare(scope, port.name, {Symbol::Kind::kPort, proxy_ref(k), port.name.range}))
      proxies_.push_back(proxy);
  }

  void declare_node(Scope& scope, const ast::Declaration& d, int depth) {
    if (auto kind = node_kind(d.type.text)) {
      ir::Element e;
      e.kind = *kind;
      e.controller = ir::parse_controller_kind(d.type.text).value_or(ir::ControllerKind::kNone);
      e.name = scope.prefix + d.name.text;
      e.range = d.range;
      e.name_range = d.name.range;
      e.instance = scope.instance;
      e.dim = d.dim.value_or(ir::is_junction(*kind) || ir::is_two_port(*kind) ? 0 : 1);
      // A Cartesian element carries a twist and a wrench; joint-space ones
      // take the dimension of the joint port they are bonded to.
      if (e.controller == ir::ControllerKind::kGravityCompensation || e.controller == ir::ControllerKind::kJointSpring ||
          e.controller == ir::ControllerKind::kNullspaceProjection || e.controller == ir::ControllerKind::kNullspaceDamper ||
          e.controller == ir::ControllerKind::kEnergyBudget)
        e.dim = 0;
      else if (e.controller != ir::ControllerKind::kNone) e.dim = 6;
      if (d.dim && e.controller != ir::ControllerKind::kNone)
        diags_.error("bad-dimension", d.dim_range,
                     std::string("a ") + ir::controller_kind_name(e.controller) + " takes no dimension")
            .note(e.dim ? "it carries a twist and a wrench (dimension 6)"
                        : "it has the dimension of the robot's joint port it is bonded to");
      e.bonds.assign(ir::is_junction(*kind) ? 0 : ir::is_two_port(*kind) ? 2 : 1, -1);
      int index = static_cast<int>(graph_.elements.size());
      if (declare(scope, d.name, {Symbol::Kind::kElement, index, d.name.range}))
        graph_.elements.push_back(std::move(e));
      return;
    }
    auto it = models_.find(d.type.text);
    if (it == models_.end()) {
      std::vector<std::string> names = {"Se", "Sf", "C", "I", "R", "TF", "GY", "MTF", "MGY",
                                        "CartesianSpring", "CartesianDamper", "GravityCompensation",
                                        "JointSpring", "NullspaceProjection", "NullspaceDamper", "EnergyBudget"};
      for (auto& [n, _] : models_) names.push_back(n);
      auto diag = diags_.error("unknown-kind", d.type.range,
                               "unknown element kind or model '" + d.type.text + "'");
      if (auto s = closest_spelling(d.type.text, names)) diag.note("did you mean '" + *s + "'?");
      declare(scope, d.name, {Symbol::Kind::kReserved, -1, d.name.range});
      return;
    }
    const ast::Model& sub = *it->second;
    if (d.dim) diags_.error("bad-dimension", d.dim_range, "a submodel instance takes no dimension");
    if (active_.count(&sub)) {
      diags_.error("recursive-instance", d.type.range,
                   "model '" + sub.name.text + "' instantiates itself (directly or through other models)")
          .note(sub.name.range, "model '" + sub.name.text + "' declared here");
      declare(scope, d.name, {Symbol::Kind::kReserved, -1, d.name.range});
      return;
    }
    if (depth + 1 > options_.max_instance_depth) {
      diags_.error("instance-depth-limit", d.type.range,
                   "submodels are nested more than " + std::to_string(options_.max_instance_depth) +
                       " levels deep here (the limit)")
          .note("flatten some levels of the hierarchy into one model");
      declare(scope, d.name, {Symbol::Kind::kReserved, -1, d.name.range});
      return;
    }
    int instance = static_cast<int>(graph_.instances.size());
    graph_.instances.push_back({scope.prefix + d.name.text, sub.name.text, scope.instance, d.range});
    if (!declare(scope, d.name, {Symbol::Kind::kInstance, instance, d.name.range})) return;
    active_.insert(&sub);
    instantiate(sub, scope.prefix + d.name.text + ".", instance, &d.fields, &scope, depth + 1);
    active_.erase(&sub);
  }

  // --- element fields -----------------------------------------------------------
  struct ExprContext {
    const Scope* scope;
    int self = -1;                 // the element whose law this is
    ir::LawKind law = ir::LawKind::kNone;
    bool constant_only = false;    // TF and GY moduli
    /// A robot's reparametrised coordinates: name -> component of self's state.
    const std::map<std::string, int, std::less<>>* coordinates = nullptr;
    /// A CartesianSpring's position: `start.x`, `start.y`, `start.z` name
    /// its frame's position at the robot's q0 (hold_initial_pose fills them).
    bool spring_start = false;
  };


  std::optional<ir::Expr> resolve(const ast::Expr& e, const ExprContext& cx) {
    using K = ast::Expr::Kind;
    ir::Expr out;
    out.range = e.range;
    switch (e.kind) {
      case K::kError: return std::nullopt;
      case K::kNumber:
        out.kind = ir::Expr::Kind::kNumber;
        out.number = e.number;
        return out;
      case K::kName: return resolve_name(e, cx);
      case K::kMember: return resolve_member(e, cx);
      case K::kCall: {
        const ir::Builtin* b = ir::find_builtin(e.name);
        if (!b) {
          auto d = diags_.error("undefined-function", e.range, "unknown function '" + std::string(e.name) + "'");
          if (auto s = closest_spelling(std::string(e.name), ir::builtin_names())) d.note("did you mean '" + *s + "'?");
          return std::nullopt;
        }
        if (int(e.args.size()) != b->arity) {
          diags_.error("wrong-arity", e.range,
                       "'" + std::string(e.name) + "' takes " + std::to_string(b->arity) + " argument" +
                           (b->arity == 1 ? "" : "s") + ", " + std::to_string(e.args.size()) + " given");
          return std::nullopt;
        }
        out.kind = ir::Expr::Kind::kCall;
        out.function = b->name;
        break;
      }
      case K::kUnary:
        out.kind = ir::Expr::Kind::kUnary;
        out.op = e.op;
        break;
      case K::kBinary:
        out.kind = ir::Expr::Kind::kBinary;
        out.op = e.op;
        break;
      case K::kIndex: out.kind = ir::Expr::Kind::kIndex; break;
      case K::kList: out.kind = ir::Expr::Kind::kList; break;
    }
    bool ok = true;
    out.args.reserve(e.args.size());
    for (const auto& a : e.args) {
      auto r = resolve(*a, cx);
      if (r)
        out.args.push_back(std::move(*r));
      else
        ok = false;
    }
    if (!ok) return std::nullopt;
    return out;
  }

  std::optional<ir::Expr> resolve_name(const ast::Expr& e, const ExprContext& cx) {
    ir::Expr out;
    out.range = e.range;
    const ir::Element* self = cx.self >= 0 ? &graph_.elements[static_cast<std::size_t>(cx.self)] : nullptr;
    if (self && self->state && e.name == self->state->name) {
      out.kind = ir::Expr::Kind::kState;
      out.index = cx.self;
      return out;
    }
    if (self && self->kind == ElementKind::kR && (e.name == "e" || e.name == "f")) {
      bool is_e = e.name == "e";
      if ((is_e && cx.law == ir::LawKind::kEffort) || (!is_e && cx.law == ir::LawKind::kFlow)) {
        diags_.error("circular-law", e.range,
                     "the law 'e = ...' of a resistor is a function of its flow 'f', not of 'e'" +
                         std::string(is_e ? "" : " (swap: 'f = ...' is a function of 'e')"));
        return std::nullopt;
      }
      out.kind = is_e ? ir::Expr::Kind::kEffort : ir::Expr::Kind::kFlow;
      out.index = cx.self;
      return out;
    }
    if (cx.coordinates) {
      if (auto c = cx.coordinates->find(e.name); c != cx.coordinates->end()) {
        ir::Expr state;
        state.kind = ir::Expr::Kind::kState;
        state.index = cx.self;
        state.range = e.range;
        out.kind = ir::Expr::Kind::kIndex;
        out.args = {std::move(state), ir::Expr::constant(c->second, e.range)};
        return out;
      }
    }
    auto it = cx.scope->names.find(e.name);
    if (it == cx.scope->names.end()) {
      if (e.name == "t") {
        out.kind = ir::Expr::Kind::kTime;
      } else if (e.name == "pi") {
        out.kind = ir::Expr::Kind::kNumber;
        out.number = std::numbers::pi;
      } else {
        std::vector<std::string> extra = {"t", "pi"};
        if (self && self->state) extra.push_back(self->state->name);
        undefined(*cx.scope, {std::string(e.name), e.range}, "name", extra,
                  {Symbol::Kind::kParam, Symbol::Kind::kBoundParam, Symbol::Kind::kInput});
        return std::nullopt;
      }
    } else if (it->second.kind == Symbol::Kind::kParam) {
      out.kind = ir::Expr::Kind::kParam;
      out.index = it->second.index;
    } else if (it->second.kind == Symbol::Kind::kBoundParam) {
      out = bound_params_[static_cast<std::size_t>(it->second.index)].definition;
      out.range = e.range;
    } else if (it->second.kind == Symbol::Kind::kInput) {
      out.kind = ir::Expr::Kind::kInput;
      out.index = it->second.index;
    } else {
      auto d = diags_.error("not-a-value", e.range,
                            "'" + std::string(e.name) + "' is " + a_symbol_kind(it->second.kind) + ", not a value");
      d.note(it->second.range, "'" + std::string(e.name) + "' declared here");
      if (it->second.kind == Symbol::Kind::kElement) {
        const ir::Element& el = graph_.elements[static_cast<std::size_t>(it->second.index)];
        if (el.state) d.note("use '" + std::string(e.name) + "." + el.state->name + "' for its state");
      }
      return std::nullopt;
    }
    if (cx.constant_only && out.is_signal()) {
      diags_.error("modulated-constant-element", e.range,
                   "the modulus of a " + std::string(ir::kind_name(graph_.elements[std::size_t(cx.self)].kind)) +
                       " must be constant; '" + std::string(e.name) + "' varies in time")
          .note("use a modulated element (MTF or MGY) for a modulus that depends on signals");
      return std::nullopt;
    }
    return out;
  }

  std::optional<ir::Expr> resolve_member(const ast::Expr& e, const ExprContext& cx) {
    auto it = cx.scope->names.find(e.name);
    if (it == cx.scope->names.end() && e.name == "start") {
      if (!cx.spring_start) {
        diags_.error("undefined-name", e.range, "'start' is defined only in a CartesianSpring's 'position'")
            .note("there, start.x, start.y and start.z are its frame's position at the robot's q0");
        return std::nullopt;
      }
      if (e.member != "x" && e.member != "y" && e.member != "z") {
        diags_.error("undefined-name", e.range, "'start' has the components x, y and z, not '" +
                                                    std::string(e.member) + "'");
        return std::nullopt;
      }
      ir::Expr marker = ir::Expr::constant(0.0, e.range);
      marker.function = ir::Expr::kStartMarkers[e.member[0] - 'x'];
      return marker;
    }
    if (it == cx.scope->names.end()) {
      undefined(*cx.scope, {std::string(e.name), e.range}, "element", {}, {Symbol::Kind::kElement});
      return std::nullopt;
    }
    if (it->second.kind == Symbol::Kind::kInstance) {
      diags_.error("not-a-value", e.range,
                   "states inside submodel '" + std::string(e.name) + "' are not visible outside it")
          .note(it->second.range, "'" + std::string(e.name) + "' declared here");
      return std::nullopt;
    }
    if (it->second.kind != Symbol::Kind::kElement) {
      diags_.error("not-a-value", e.range,
                   "'" + std::string(e.name) + "' is " + a_symbol_kind(it->second.kind) + " and has no state")
          .note(it->second.range, "'" + std::string(e.name) + "' declared here");
      return std::nullopt;
    }
    const ir::Element& el = graph_.elements[static_cast<std::size_t>(it->second.index)];
    if (!el.state || el.state->name != e.member) {
      auto d = diags_.error("undefined-name", e.range,
                            "element '" + std::string(e.name) + "' has no state '" + std::string(e.member) + "'");
      if (el.state)
        d.note(el.state->range, "its state is '" + el.state->name + "'");
      else
        d.note(it->second.range, "'" + std::string(e.name) + "' is a " + ir::kind_name(el.kind) + " element, which has no state");
      return std::nullopt;
    }
    if (cx.constant_only) {
      diags_.error("modulated-constant-element", e.range,
                   "the modulus of a " + std::string(ir::kind_name(graph_.elements[std::size_t(cx.self)].kind)) +
                       " must be constant; '" + std::string(e.name) + "." + std::string(e.member) + "' is a state")
          .note("use a modulated element (MTF or MGY) for a modulus that depends on signals");
      return std::nullopt;
    }
    ir::Expr out;
    out.kind = ir::Expr::Kind::kState;
    out.index = it->second.index;
    out.range = e.range;
    return out;
  }

  // The element declared by `d` (not a duplicate of its name), or -1.
  static int element_of(const Scope& scope, const ast::Declaration& d) {
    auto it = scope.names.find(d.name.text);
    if (!node_kind(d.type.text) || it == scope.names.end() || it->second.kind != Symbol::Kind::kElement ||
        it->second.range.begin.offset != d.name.range.begin.offset)
      return -1;
    return it->second.index;
  }

  // The state of a storage element, set before any law is resolved: a law
  // may read the state of an element declared further down ('mass.p').
  void declare_state(const Scope& scope, const ast::Declaration& d) {
    int index = element_of(scope, d);
    if (index < 0 || !ir::is_storage(*node_kind(d.type.text))) return;
    auto field = std::find_if(d.fields.begin(), d.fields.end(), [](const ast::Field& f) { return f.is_state; });
    if (field == d.fields.end()) return;
    const ast::Field* state = &*field;
    ir::Element& el = graph_.elements[static_cast<std::size_t>(index)];
    if (reserved(state->name)) return;
    ir::State st;
    st.name = state->name.text;
    st.range = state->range;
    auto unit = state->unit ? eval_unit(*state->unit) : std::nullopt;
    st.unit = unit ? unit->unit : Unit{};
    // A multibond state takes a list of initial values, one per dimension.
    ScaledUnit su = unit.value_or(ScaledUnit{});
    std::string what = "the initial value of '" + st.name + "'";
    const std::size_t dim = static_cast<std::size_t>(std::max(el.dim, 1));
    st.initial.assign(dim, 0.0);
    if (state->value && state->value->kind == ast::Expr::Kind::kList) {
      if (state->value->args.size() != dim) {
        diags_.error("dimension-mismatch", state->value->range,
                     "'" + d.name.text + "' has dimension " + std::to_string(dim) + ", but " +
                         std::to_string(state->value->args.size()) + " initial values are given");
      } else {
        for (std::size_t i = 0; i < dim; ++i)
          st.initial[i] = finite(value_in_unit(*state->value->args[i], scope, su, what), *state->value->args[i], what)
                              .value_or(0.0);
      }
    } else if (state->value) {
      st.initial.assign(dim, finite(value_in_unit(*state->value, scope, su, what), *state->value, what).value_or(0.0));
    }
    el.state = std::move(st);
  }

  void resolve_fields(Scope& scope, const ast::Declaration& d) {
    int index = element_of(scope, d);
    if (index < 0) return;
    if (graph_.elements[std::size_t(index)].controller != ir::ControllerKind::kNone)
      return resolve_controller_fields(scope, d, index);
    auto kind = ir::parse_kind(d.type.text);
    const std::vector<std::string>& allowed = allowed_fields(*kind);
    const ast::Field* law = nullptr;
    const ast::Field* state = nullptr;
    const ast::Field* guard = nullptr;
    for (const ast::Field& f : d.fields) {
      std::string key = f.is_state ? "state" : f.name.text;
      bool known = std::find(allowed.begin(), allowed.end(), key) != allowed.end();
      if (!known) {
        auto diag = diags_.error("unknown-field", f.is_state ? f.range : f.name.range,
                                 std::string(ir::kind_name(*kind)) + " element '" + d.name.text +
                                     "' has no field '" + key + "'");
        if (allowed.empty())
          diag.note("junctions take no fields");
        else
          diag.note("its fields are " + join(allowed));
        continue;
      }
      const ast::Field*& slot = f.is_state ? state : key == "guard" ? guard : law;
      if (slot) {
        diags_.error("duplicate-field", f.range, "'" + d.name.text + "' already has " +
                                                     (f.is_state ? "a state" : key == "guard" ? "a guard" : "a law"))
            .note(slot->range, "previous one is here");
        continue;
      }
      slot = &f;
    }
    if (ir::is_storage(*kind)) {
      if (!state) {
        diags_.error("missing-field", d.name.range,
                     std::string(ir::kind_name(*kind)) + " element '" + d.name.text + "' needs a state")
            .note(std::string("declare it as 'state ") + (*kind == ElementKind::kC ? "q: m" : "p: N*s") +
                  ";' and give its energy 'H = ...'");
      }
    }
    if (guard) resolve_guard_field(scope, index, *guard);
    if (allowed.empty()) return;
    if (!law) {
      if (!ir::is_storage(*kind) || state) {
        std::string need = *kind == ElementKind::kR ? "'e = ...' or 'f = ...'"
                           : ir::is_storage(*kind)  ? "'H = ...'"
                                                    : "'" + allowed.back() + " = ...'";
        diags_.error("missing-field", d.name.range,
                     std::string(ir::kind_name(*kind)) + " element '" + d.name.text + "' needs a law " + need);
      }
      return;
    }
    ir::LawKind lk = ir::LawKind::kModulus;
    if (law->name.text == "H") lk = ir::LawKind::kEnergy;
    if (law->name.text == "e") lk = ir::LawKind::kEffort;
    if (law->name.text == "f") lk = ir::LawKind::kFlow;
    ExprContext cx{&scope, index, lk,
                   *kind == ElementKind::kTF || *kind == ElementKind::kGY};
    auto expr = resolve(*law->value, cx);
    ir::Element& target = graph_.elements[static_cast<std::size_t>(index)];
    target.law_kind = lk;
    target.law_range = law->range;
    if (expr) target.law = std::move(*expr);
  }

  // The fields of a controller element: lists (or scalars, which fill a
  // list) of parameters and numbers; a CartesianSpring's position may also
  // read t (a moving equilibrium); a CartesianDamper names its spring.
  void resolve_controller_fields(Scope& scope, const ast::Declaration& d, int index) {
    const ir::ControllerKind kind = graph_.elements[std::size_t(index)].controller;
    const std::vector<ControllerField>& allowed = controller_fields(kind);
    std::string what = std::string(ir::controller_kind_name(kind)) + " '" + d.name.text + "'";
    std::set<std::string> seen;
    for (const ast::Field& f : d.fields) {
      std::string key = f.is_state ? "state" : f.name.text;
      auto spec = std::find_if(allowed.begin(), allowed.end(), [&](const ControllerField& c) { return key == c.name; });
      if (spec == allowed.end()) {
        std::vector<std::string> names;
        for (const ControllerField& c : allowed) names.emplace_back(c.name);
        auto diag = diags_.error("unknown-field", f.is_state ? f.range : f.name.range, what + " has no field '" + key + "'");
        if (names.empty())
          diag.note("it takes no fields");
        else if (auto s2 = closest_spelling(key, names))
          diag.note("did you mean '" + *s2 + "'? its fields are " + join(names));
        else
          diag.note("its fields are " + join(names));
        continue;
      }
      if (!seen.insert(key).second) {
        diags_.error("duplicate-field", f.range, what + " already has a field '" + key + "'");
        continue;
      }
      if (key == "spring" || key == "task") {
        graph_.elements[std::size_t(index)].damped_spring = resolve_named_spring(scope, f);
        continue;
      }
      if (key == "shaped_under") {
        ir::Element& el = graph_.elements[std::size_t(index)];
        el.shaped_under = resolve_named_spring(scope, f);
        el.shaped_under_range = f.range;
        if (el.shaped_under == index) {
          diags_.error("controller-binding", f.value->range, what + " cannot be shaped under itself")
              .note("name the CartesianSpring of the next higher-priority task");
          el.shaped_under = -1;
        }
        continue;
      }
      if (key == "guard") {
        resolve_guard_field(scope, index, f);
        continue;
      }
      const ast::Expr& value = *f.value;
      if (value.kind == ast::Expr::Kind::kList && spec->size > 0 && int(value.args.size()) != spec->size) {
        diags_.error("dimension-mismatch", value.range,
                     "'" + key + "' of " + what + " takes " + std::to_string(spec->size) + " values, not " +
                         std::to_string(value.args.size()));
        continue;
      }
      ExprContext cx{&scope, index, ir::LawKind::kNone, false};
      cx.spring_start = kind == ir::ControllerKind::kCartesianSpring && key == "position";
      auto expr = resolve(value, cx);
      if (!expr) continue;
      if (key != "position" && reads_time(*expr)) {
        diags_.error("bad-controller-field", expr->range, "'" + key + "' of " + what + " cannot depend on time")
            .note(kind == ir::ControllerKind::kCartesianSpring
                      ? "only the equilibrium position may move (a trajectory); stiffness modulation is impedance "
                        "shaping, which needs a passivity guard"
                      : "the design parameters are constants");
        continue;
      }
      graph_.elements[std::size_t(index)].controller_fields.emplace_back(key, std::move(*expr));
    }
    if (kind == ir::ControllerKind::kCartesianDamper && !seen.count("spring"))
      diags_.error("missing-field", d.name.range, what + " needs 'spring = NAME;'")
          .note("the damping of eq. (3.34) is designed for a CartesianSpring's stiffness on the same frame");
    if (kind == ir::ControllerKind::kCartesianSpring && !seen.count("K_p") && !seen.count("K_eps"))
      diags_.error("missing-field", d.name.range, what + " needs a stiffness 'K_p = [...]' or 'K_eps = [...]'");
    if (kind == ir::ControllerKind::kNullspaceProjection && !seen.count("task"))
      diags_.error("missing-field", d.name.range, what + " needs 'task = NAME;'")
          .note("the projector of eq. (3.15) is built from the Jacobian of a CartesianSpring's frame, on the rows "
                "its stiffness acts on");
    if (kind == ir::ControllerKind::kDynamicDecoupling && !seen.count("task"))
      diags_.error("missing-field", d.name.range, what + " needs 'task = NAME;'")
          .note("the task inertia Lambda(q) is taken on the rows the stiffness of a CartesianSpring on the same "
                "frame acts on");
    if (kind == ir::ControllerKind::kJointSpring && !seen.count("K"))
      diags_.error("missing-field", d.name.range, what + " needs a stiffness 'K = [...]' (one per joint, or one for all)");
    if (kind == ir::ControllerKind::kNullspaceDamper && !seen.count("beta_ns"))
      diags_.error("missing-field", d.name.range, what + " needs a damping 'beta_ns = ...;' (N*m*s)")
          .note("it damps the joint velocities that move no task, eqs. (3.39)-(3.40)");
    if (kind == ir::ControllerKind::kCartesianSpring && !seen.count("shaped_under"))
      for (const char* shaping : {"mass_ratio", "robot_mass", "eccentricity"})
        if (seen.count(shaping))
          for (const ast::Field& f : d.fields)
            if (f.name.text == shaping)
              diags_.error("bad-controller-field", f.range,
                           "'" + std::string(shaping) + "' of " + what + " applies only to a shaped spring")
                  .note("shape its stiffness under a higher-priority task with 'shaped_under = SPRING;' (sec. 3.4)");
  }

  static bool reads_time(const ir::Expr& e) {
    if (e.kind == ir::Expr::Kind::kTime) return true;
    return std::any_of(e.args.begin(), e.args.end(), [](const ir::Expr& a) { return reads_time(a); });
  }

  // `spring = NAME` of a damper, `task = NAME` of a projection,
  // `shaped_under = NAME` of a spring: a CartesianSpring of the same model
  // (its element index; -1 after an error).
  int resolve_named_spring(const Scope& scope, const ast::Field& f) {
    const ast::Expr& value = *f.value;
    auto it = value.kind == ast::Expr::Kind::kName ? scope.names.find(value.name) : scope.names.end();
    const ir::Element* spring = it != scope.names.end() && it->second.kind == Symbol::Kind::kElement
                                    ? &graph_.elements[std::size_t(it->second.index)]
                                    : nullptr;
    if (!spring || spring->controller != ir::ControllerKind::kCartesianSpring) {
      auto d = diags_.error("bad-controller-field", value.range,
                            "'" + f.name.text + " = ...' takes the name of a CartesianSpring");
      if (spring) d.note(spring->name_range, "'" + spring->name + "' is " + ir::display_kind(*spring) + " element");
      return -1;
    }
    return it->second.index;
  }

  // `guard = NAME;` in a storage element: NAME is a guard of the same model.
  void resolve_guard_field(const Scope& scope, int element, const ast::Field& field) {
    const ast::Expr& value = *field.value;
    if (value.kind != ast::Expr::Kind::kName) {
      diags_.error("bad-guard", value.range, "'guard = ...' takes the name of a guard declared in this model")
          .note("declare one with 'guard tank NAME { x0 = ...; T_min = ...; T_max = ...; }'");
      return;
    }
    auto it = scope.names.find(value.name);
    if (it == scope.names.end()) {
      undefined(scope, {std::string(value.name), value.range}, "guard", {}, {Symbol::Kind::kGuard});
      return;
    }
    if (it->second.kind != Symbol::Kind::kGuard) {
      diags_.error("bad-guard", value.range,
                   "'" + std::string(value.name) + "' is " + a_symbol_kind(it->second.kind) + ", not a guard")
          .note(it->second.range, "'" + std::string(value.name) + "' declared here");
      return;
    }
    ir::Element& el = graph_.elements[static_cast<std::size_t>(element)];
    const int index = it->second.index;
    if (index >= 0 && graph_.guards[std::size_t(index)].kind == ir::GuardKind::kPassivityCheck &&
        el.controller != ir::ControllerKind::kCartesianSpring) {
      diags_.error("bad-guard", value.range,
                   "passivity check '" + std::string(value.name) + "' can guard only shaped CartesianSprings")
          .note(it->second.range, "'" + std::string(value.name) + "' declared here")
          .note("it admits stiffness increases of impedance shaping (sec. 3.4.6); other modulated storage needs "
                "an energy tank: 'guard tank T { x0 = ...; T_min = ...; T_max = ...; }'");
      return;
    }
    el.guard = index;
    el.guard_range = field.range;
  }


  // --- robots --------------------------------------------------------------------
  // A dimensionless scalar field of a robot: stored in `out` when `valid`,
  // else reported with `rule` and `note`. True when the value was read.
  bool scalar_field(const ast::Field& f, const Scope& scope, const char* what, bool (*valid)(double),
                    const std::string& rule, const std::string& note, double& out) {
    auto v = value_in_unit(*f.value, scope, ScaledUnit{}, what);
    if (!v) return false;
    if (valid(*v))
      out = *v;
    else
      diags_.error("bad-range", f.value->range, rule).note(note);
    return true;
  }

  void declare_robot(Scope& scope, const ast::Robot& r) {
    namespace fs = std::filesystem;
    const std::string& file = diags_.sources().path(r.range.begin.file);
    std::string path = (fs::path(file).parent_path() / r.urdf_path).lexically_normal().string();
    const robot::UrdfLoadResult loaded = robot::load_urdf(path);
    if (!loaded) {
      std::string what = loaded.error;  // "FILE[:LINE:COLUMN]: error: WHAT"
      if (auto k = what.find(": error: "); k != std::string::npos) what = what.substr(k + 9);
      auto d = diags_.error("bad-urdf", r.path_range, "cannot load robot '" + r.name.text + "': " + what);
      if (loaded.line > 0)
        d.note("in " + path + ":" + std::to_string(loaded.line) + ":" + std::to_string(loaded.column));
      d.note("URDF paths are relative to the model's file: this one is '" + path + "'");
      declare(scope, r.name, {Symbol::Kind::kReserved, -1, r.name.range});
      return;
    }
    ir::RobotSpec spec;
    spec.name = scope.prefix + r.name.text;
    spec.model = std::make_shared<robot::RobotModel>(std::move(*loaded.model));
    spec.instance = scope.instance;
    spec.range = r.range;
    spec.name_range = r.name.range;
    const auto n = static_cast<std::size_t>(spec.model->dof());
    spec.q0.assign(n, 0.0);
    const ScaledUnit accel{1.0, Unit::base(Unit::kMetre) / Unit::second().pow({2, 1})};
    static const std::vector<std::string> fields = {"gravity", "damping", "q0", "torque_limit", "torque_rate_limit"};
    struct Coordinate {
      const ast::Field* field;
      Unit unit;
      int joint = -1;
    };
    std::map<std::string, Coordinate, std::less<>> coordinates;
    std::vector<std::pair<int, const ast::Field*>> reparametrised;  // joint, `JOINT = theta(s);`
    for (const ast::Field& f : r.fields) {
      const std::string key = f.is_state ? "state" : f.name.text;
      if (f.is_state) {
        // A new coordinate for a reparametrised joint: `state s: m;`.
        auto unit = f.unit ? eval_unit(*f.unit) : std::nullopt;
        if (f.value)
          diags_.error("unknown-field", f.value->range, "a robot coordinate takes its initial value from q0")
              .note("q0 lists the robot's coordinates, reparametrised ones included");
        if (unit && unit->scale != 1.0)
          diags_.error("unit-mismatch", f.unit->range, "a robot coordinate is declared in a coherent SI unit")
              .note("write, e.g., 'm' rather than 'mm'");
        coordinates[f.name.text] = Coordinate{&f, unit ? unit->unit : Unit{}, -1};
        continue;
      }
      if (int joint = spec.model->find_joint(key); joint >= 0) {
        reparametrised.emplace_back(joint, &f);
        continue;
      }
      if (key == "gravity") {
        constant_vector(*f.value, scope, 3, accel, "the gravity of robot '" + r.name.text + "'", spec.gravity.data());
      } else if (key == "damping") {
        scalar_field(f, scope, "the damping factor", [](double v) { return v >= 0.0 && std::isfinite(v); },
                     "the damping factor must be finite and at least 0",
                     "it scales the URDF's viscous joint damping: 1 keeps it, 0 removes the damper", spec.damping_scale);
      } else if (key == "torque_limit") {
        if (scalar_field(f, scope, "the torque limit factor", [](double v) { return v > 0.0 && std::isfinite(v); },
                         "the torque limit factor must be finite and positive",
                         "generated controllers clamp their command to this factor times the URDF's effort limits",
                         spec.torque_limit))
          for (const robot::Joint& j : spec.model->joints())
            if (!(j.effort_limit > 0.0))
              diags_.error("bad-urdf", f.range, "joint '" + j.name + "' has no effort limit to clamp to")
                  .note("give the joint a <limit effort=\"...\"> in the URDF");
      } else if (key == "torque_rate_limit") {
        // A number is SI: N*m/s per revolute, N/s per prismatic coordinate.
        scalar_field(f, scope, "the torque rate limit", [](double v) { return v > 0.0; },
                     "the torque rate limit must be positive",
                     "it bounds how fast a generated controller's command changes, N*m/s (N/s for a prismatic joint)",
                     spec.torque_rate_limit);
      } else if (key == "q0") {
        // Joint coordinates in rad or m: a number is SI. The robot starts at rest.
        constant_vector(*f.value, scope, n, ScaledUnit{}, "'q0' of robot '" + r.name.text + "'", spec.q0.data());
      } else {
        std::vector<std::string> names = fields;
        for (const robot::Joint& j : spec.model->joints()) names.push_back(j.name);
        auto diag = diags_.error("unknown-field", f.name.range,
                                 "robot '" + r.name.text + "' has no field or joint '" + key + "'");
        if (auto sp = closest_spelling(key, names)) diag.note("did you mean '" + *sp + "'?");
        diag.note("robot fields are 'gravity', 'damping', 'q0', 'torque_limit', 'torque_rate_limit', "
                  "'state NAME: UNIT;' and 'JOINT = ...' (a joint coordinate as a function of a declared one)");
      }
    }
    // Each reparametrised joint reads exactly one declared coordinate; a
    // joint that does not is reported once (not its coordinates, nor its
    // expression again).
    constexpr int kReported = -2;
    std::vector<std::pair<int, const ast::Field*>> accepted;
    for (auto& [joint, field] : reparametrised) {
      std::vector<std::string_view> used;
      names_in(*field->value, used);
      std::vector<std::string> mine;
      for (std::string_view u : used)
        if (coordinates.count(u) && std::find(mine.begin(), mine.end(), u) == mine.end()) mine.emplace_back(u);
      if (mine.size() != 1) {
        diags_.error("bad-coordinate", field->value->range,
                     "the coordinate of joint '" + field->name.text + "' must be a function of one coordinate "
                     "declared in robot '" + r.name.text + "', not " + std::to_string(mine.size()))
            .note("declare it with 'state NAME: UNIT;' and write '" + field->name.text + " = f(NAME);'");
        for (const std::string& m : mine) coordinates.find(m)->second.joint = kReported;
        continue;
      }
      Coordinate& c = coordinates.find(mine.front())->second;
      if (c.joint >= 0) {
        diags_.error("bad-coordinate", field->value->range,
                     "coordinate '" + mine.front() + "' already drives joint '" +
                         spec.model->joints()[std::size_t(c.joint)].name + "'");
        continue;
      }
      if (c.joint == kReported) continue;
      c.joint = joint;
      accepted.emplace_back(joint, field);
    }
    for (const auto& [name, c] : coordinates)
      if (c.joint == -1)
        diags_.error("bad-coordinate", c.field->name.range,
                     "coordinate '" + name + "' of robot '" + r.name.text + "' drives no joint")
            .note("write 'JOINT = f(" + name + ");' for the joint it replaces");
    spec.coordinate_units = ir::urdf_coordinate_units(*spec.model);
    std::map<std::string, int, std::less<>> component;
    for (const auto& [name, c] : coordinates)
      if (c.joint >= 0) {
        spec.coordinate_units[std::size_t(c.joint)] = c.unit;
        component[name] = c.joint;
      }
    if (!declare(scope, r.name, {Symbol::Kind::kRobot, static_cast<int>(graph_.robots.size()), r.name.range})) return;
    int index = ir::add_robot(graph_, std::move(spec));
    ir::Robot& robot = graph_.robots[std::size_t(index)];
    for (const auto& [joint, field] : accepted) {
      ExprContext cx{&scope, robot.q_storage, ir::LawKind::kNone, false, &component};
      if (auto e = resolve(*field->value, cx)) robot.joint_coordinate[std::size_t(joint)] = std::move(*e);
    }
  }

  static void names_in(const ast::Expr& e, std::vector<std::string_view>& out) {
    if (e.kind == ast::Expr::Kind::kName) out.push_back(e.name);
    for (const ast::Expr* a : e.args) names_in(*a, out);
  }

  // A constant vector field `[a, b, ...]` of `n` entries in `unit`.
  void constant_vector(const ast::Expr& e, const Scope& scope, std::size_t n, const ScaledUnit& unit,
                       const std::string& what, double* out) {
    if (e.kind != ast::Expr::Kind::kList || e.args.size() != n) {
      diags_.error("shape-mismatch", e.range, what + " must be a list of " + std::to_string(n) + " constants");
      return;
    }
    for (std::size_t k = 0; k < n; ++k)
      if (auto v = value_in_unit(*e.args[k], scope, unit, what)) out[k] = *v;
  }

  // `robot.frame("link"[, offset])`: an MTF from the joint junction to a new
  // twist/wrench port. The offset [x, y, z] (m) or [x, y, z, roll, pitch,
  // yaw] (m, rad; URDF's fixed-axis order) places the frame in the link.
  std::optional<End> robot_endpoint(const Scope& scope, const ast::Endpoint& ep, int robot_index) {
    ir::Robot& robot = graph_.robots[static_cast<std::size_t>(robot_index)];
    if (!ep.frame) {
      if (ep.port.text.empty()) return End{robot.junction, -1};
      diags_.error("unknown-port", ep.port.range,
                   "robot '" + ep.node.text + "' has no port '" + ep.port.text + "'")
          .note("bond to '" + ep.node.text + "' for its joints (q', tau) or to " + ep.node.text +
                ".frame(\"LINK\") for a body twist and wrench");
      return std::nullopt;
    }
    const ast::Frame& ef = *ep.frame;
    auto& model = const_cast<robot::RobotModel&>(*robot.model);  // frames are added during elaboration only
    if (!model.find_frame(ef.link)) {
      std::vector<std::string> names;
      for (const robot::Frame& f : model.frames())
        if (f.is_link) names.push_back(f.name);
      auto diag = diags_.error("unknown-frame", ep.range,
                               "robot '" + ep.node.text + "' has no link '" + ef.link + "' (URDF " +
                                   model.source() + ")");
      if (auto sp = closest_spelling(ef.link, names)) diag.note("did you mean '" + *sp + "'?");
      diag.note("frames are named after URDF links: " + join(names));
      return std::nullopt;
    }
    std::string frame = ef.link;
    if (ef.offset) {
      double v[6] = {0, 0, 0, 0, 0, 0};
      const ast::Expr& o = *ef.offset;
      std::size_t m = o.kind == ast::Expr::Kind::kList && o.args.size() == 6 ? 6 : 3;
      std::size_t before = diags_.error_count();
      constant_vector(o, scope, m, ScaledUnit{}, "the offset of frame '" + ef.link + "'", v);
      if (diags_.error_count() != before) return std::nullopt;
      frame = ef.link + "_offset" + std::to_string(++frame_offsets_);
      std::string error = model.add_frame(frame, ef.link,
                                          spatial::SE3::from_xyz_rpy({v[0], v[1], v[2]}, {v[3], v[4], v[5]}));
      if (!error.empty()) {
        diags_.error("unknown-frame", ep.range, error);
        return std::nullopt;
      }
    }
    int junction = -1;
    if (!ef.via.text.empty()) {
      auto it = scope.names.find(ef.via.text);
      if (it == scope.names.end() || it->second.kind != Symbol::Kind::kElement ||
          graph_.elements[std::size_t(it->second.index)].kind != ElementKind::kOne) {
        diags_.error("controller-binding", ef.via.range,
                     "'via = " + ef.via.text + "' must name a 1-junction of this model")
            .note("a frame hangs on the joint velocities: the robot's joint port, or a 1-junction on port 2 of a "
                  "NullspaceProjection");
        return std::nullopt;
      }
      junction = it->second.index;
    }
    return End{ir::add_robot_frame(graph_, robot_index, frame, ep.range, junction), 1};
  }

  // --- bonds ---------------------------------------------------------------------
  void already_bonded(const ast::Endpoint& ep, int bond, const std::string& what) {
    auto d = diags_.error("port-count", ep.range, what + " is already connected");
    if (bond >= 0) d.note(graph_.bonds[static_cast<std::size_t>(bond)].range, "by this bond");
  }

  // Resolves one end of a bond; `outgoing` is true for the tail (power leaves).
  std::optional<End> resolve_end(const Scope& scope, const ast::Endpoint& ep, bool outgoing) {
    auto it = scope.names.find(ep.node.text);
    if (it == scope.names.end()) {
      undefined(scope, ep.node, "element or port", {},
                {Symbol::Kind::kElement, Symbol::Kind::kPort, Symbol::Kind::kInstance});
      return std::nullopt;
    }
    const Symbol& sym = it->second;
    if (sym.kind == Symbol::Kind::kRobot) return robot_endpoint(scope, ep, sym.index);
    if (ep.frame) {
      diags_.error("unknown-frame", ep.range, "'" + ep.node.text + "' is " + a_symbol_kind(sym.kind) +
                                                  ", not a robot: only robots have frames")
          .note(sym.range, "'" + ep.node.text + "' declared here");
      return std::nullopt;
    }
    switch (sym.kind) {
      case Symbol::Kind::kElement: {
        ir::Element& el = graph_.elements[static_cast<std::size_t>(sym.index)];
        if (ir::is_junction(el.kind)) {
          if (!ep.port.text.empty()) {
            diags_.error("unknown-port", ep.port.range,
                         "a junction has no named ports; bond to '" + ep.node.text + "' itself");
            return std::nullopt;
          }
          return End{sym.index, -1};
        }
        if (ir::is_two_port(el.kind)) {
          int slot;
          if (ep.port.text.empty()) {
            int preferred = outgoing ? 1 : 0;
            slot = el.bonds[static_cast<std::size_t>(preferred)] < 0 ? preferred : 1 - preferred;
          } else if (ep.port.text == "p1" || ep.port.text == "p2") {
            slot = ep.port.text == "p1" ? 0 : 1;
          } else {
            diags_.error("unknown-port", ep.port.range,
                         std::string(ir::kind_name(el.kind)) + " element '" + ep.node.text + "' has ports 'p1' and 'p2', not '" +
                             ep.port.text + "'");
            return std::nullopt;
          }
          if (el.bonds[static_cast<std::size_t>(slot)] >= 0) {
            if (ep.port.text.empty()) {
              diags_.error("port-count", ep.range,
                           std::string(ir::kind_name(el.kind)) + " element '" + ep.node.text +
                               "' has two ports, and both are already connected")
                  .note(graph_.bonds[static_cast<std::size_t>(el.bonds[0])].range, "p1 is connected here")
                  .note(graph_.bonds[static_cast<std::size_t>(el.bonds[1])].range, "p2 is connected here");
            } else {
              already_bonded(ep, el.bonds[static_cast<std::size_t>(slot)],
                             "port '" + ep.port.text + "' of '" + ep.node.text + "'");
            }
            return std::nullopt;
          }
          return End{sym.index, slot};
        }
        if (!ep.port.text.empty()) {
          diags_.error("unknown-port", ep.port.range,
                       std::string(ir::kind_name(el.kind)) + " element '" + ep.node.text +
                           "' has a single port; bond to '" + ep.node.text + "' itself");
          return std::nullopt;
        }
        if (el.bonds[0] >= 0) {
          diags_.error("port-count", ep.range,
                       std::string(ir::kind_name(el.kind)) + " element '" + ep.node.text +
                           "' has one port, but a second bond ends on it")
              .note(graph_.bonds[static_cast<std::size_t>(el.bonds[0])].range, "first bond is here")
              .note(el.name_range, "use a junction ('0' or '1') to connect it to several bonds");
          return std::nullopt;
        }
        return End{sym.index, 0};
      }
      case Symbol::Kind::kPort: {
        if (!ep.port.text.empty()) {
          diags_.error("unknown-port", ep.port.range, "'" + ep.node.text + "' is a port and has no ports itself");
          return std::nullopt;
        }
        int current = sym.index >= 0 ? graph_.elements[static_cast<std::size_t>(sym.index)].bonds[0]
                                     : proxies_[static_cast<std::size_t>(proxy_index(sym.index))].bonds[0];
        if (current >= 0) {
          already_bonded(ep, current, "port '" + ep.node.text + "'");
          return std::nullopt;
        }
        return End{sym.index, 0};
      }
      case Symbol::Kind::kInstance: {
        const Scope& sub = *instance_scope_.at(sym.index);
        if (ep.port.text.empty()) {
          std::vector<std::string> ports;
          for (const auto& [n, s] : sub.names)
            if (s.kind == Symbol::Kind::kPort) ports.push_back(n);
          diags_.error("unknown-port", ep.range,
                       "bond to a port of submodel '" + ep.node.text + "', e.g. '" + ep.node.text + "." +
                           (ports.empty() ? std::string("port") : ports.front()) + "'")
              .note(sym.range, "'" + ep.node.text + "' is an instance of '" + sub.model->name.text + "'");
          return std::nullopt;
        }
        auto pit = sub.names.find(ep.port.text);
        if (pit == sub.names.end() || pit->second.kind != Symbol::Kind::kPort) {
          std::vector<std::string> ports;
          for (const auto& [n, s] : sub.names)
            if (s.kind == Symbol::Kind::kPort) ports.push_back(n);
          auto d = diags_.error("unknown-port", ep.port.range,
                                "model '" + sub.model->name.text + "' has no port '" + ep.port.text + "'");
          if (auto s = closest_spelling(ep.port.text, ports)) d.note("did you mean '" + *s + "'?");
          d.note(sub.model->name.range, ports.empty() ? "the model declares no ports"
                                                      : "its ports are " + join(ports));
          return std::nullopt;
        }
        Proxy& p = proxies_[static_cast<std::size_t>(proxy_index(pit->second.index))];
        if (p.bonds[1] >= 0) {
          already_bonded(ep, p.bonds[1], "port '" + ep.port.text + "' of '" + ep.node.text + "'");
          return std::nullopt;
        }
        return End{pit->second.index, 1};
      }
      case Symbol::Kind::kParam:
      case Symbol::Kind::kBoundParam:
      case Symbol::Kind::kInput:
      case Symbol::Kind::kGuard:
        diags_.error("not-a-node", ep.node.range,
                     "'" + ep.node.text + "' is " + a_symbol_kind(sym.kind) + "; bonds connect elements and ports")
            .note(sym.range, "'" + ep.node.text + "' declared here");
        return std::nullopt;
      case Symbol::Kind::kRobot:  // handled above
      case Symbol::Kind::kReserved: return std::nullopt;
    }
    return std::nullopt;
  }

  void excuse(const Scope& scope, const ast::Endpoint& ep) {
    auto it = scope.names.find(ep.node.text);
    if (it == scope.names.end()) return;
    const Symbol& sym = it->second;
    if (sym.kind == Symbol::Kind::kElement || sym.kind == Symbol::Kind::kPort) excused_.insert(sym.index);
    if (sym.kind == Symbol::Kind::kInstance) {
      auto pit = instance_scope_.at(sym.index)->names.find(ep.port.text);
      if (pit != instance_scope_.at(sym.index)->names.end()) excused_.insert(pit->second.index);
    }
  }

  void attach(End end, int bond) {
    if (end.node >= 0) {
      auto& bonds = graph_.elements[static_cast<std::size_t>(end.node)].bonds;
      if (end.slot < 0)
        bonds.push_back(bond);
      else
        bonds[static_cast<std::size_t>(end.slot)] = bond;
    } else {
      proxies_[static_cast<std::size_t>(proxy_index(end.node))].bonds[end.slot] = bond;
    }
  }

  void declare_bonds(const Scope& scope, const ast::Bond& b) {
    if (!b.name.text.empty()) {
      std::string qualified = scope.prefix + b.name.text;
      auto [it, inserted] = bond_names_.emplace(qualified, b.name.range);
      if (!inserted)
        diags_.error("duplicate-name", b.name.range, "redefinition of bond '" + b.name.text + "'")
            .note(it->second, "previous bond of that name is here");
    }
    for (std::size_t i = 0; i + 1 < b.chain.size(); ++i) {
      const ast::Endpoint& from = b.chain[i];
      const ast::Endpoint& to = b.chain[i + 1];
      auto tail = resolve_end(scope, from, true);
      auto head = resolve_end(scope, to, false);
      if (!tail || !head) {
        // The ends of a bond that could not be made are not reported again
        // as unconnected: that would only repeat this error.
        excuse(scope, from);
        excuse(scope, to);
        continue;
      }
      if (tail->node == head->node) {
        diags_.error("self-bond", SourceRange::join(from.range, to.range),
                     "bond connects '" + from.node.text + "' to itself");
        excuse(scope, from);
        continue;
      }
      ir::Bond bond;
      bond.name = b.name.text.empty() ? "" : scope.prefix + b.name.text;
      bond.tail = tail->node;
      bond.head = head->node;
      bond.range = b.chain.size() == 2 ? b.range : SourceRange::join(from.range, to.range);
      int index = static_cast<int>(graph_.bonds.size());
      graph_.bonds.push_back(bond);
      attach(*tail, index);
      attach(*head, index);
    }
  }

  // --- whole-graph checks ---------------------------------------------------------
  void check_connected() {
    for (std::size_t index = 0; index < graph_.elements.size(); ++index) {
      const ir::Element& el = graph_.elements[index];
      if (excused_.count(static_cast<int>(index))) continue;
      if (ir::is_junction(el.kind)) {
        if (el.bonds.empty())
          diags_.error("unconnected-port", el.name_range, "junction '" + el.name + "' has no bonds")
              .note("connect it, or remove it");
        continue;
      }
      for (std::size_t slot = 0; slot < el.bonds.size(); ++slot) {
        if (el.bonds[slot] >= 0) continue;
        if (el.kind == ElementKind::kPort) {
          diags_.error("unconnected-port", el.name_range, "port '" + el.name + "' is not connected inside the model");
        } else if (ir::is_two_port(el.kind)) {
          diags_.error("unconnected-port", el.name_range,
                       "port " + std::string(slot == 0 ? "p1" : "p2") + " of " + ir::kind_name(el.kind) +
                           " element '" + el.name + "' is not connected");
        } else {
          diags_.error("unconnected-port", el.name_range,
                       std::string(ir::kind_name(el.kind)) + " element '" + el.name + "' is not connected")
              .note("add a bond, e.g. 'bond " + el.name.substr(el.name.rfind('.') + 1) + " -> junction;'");
        }
      }
    }
    for (std::size_t k = 0; k < proxies_.size(); ++k) {
      const Proxy& p = proxies_[k];
      if (excused_.count(proxy_ref(static_cast<int>(k)))) continue;
      if (p.bonds[0] < 0)
        diags_.error("unconnected-port", p.decl, "port '" + p.port + "' is not connected inside its model");
      if (p.bonds[1] < 0)
        diags_.error("unconnected-port", p.instance, "port '" + p.port + "' of '" +
                                                         p.name.substr(0, p.name.size() - p.port.size() - 1) +
                                                         "' is not connected")
            .note(p.decl, "port declared here");
    }
  }

  // Joins inner and outer bond of every submodel port into one bond.
  void join_ports() {
    dead_.assign(graph_.bonds.size(), false);
    for (std::size_t k = 0; k < proxies_.size(); ++k) {
      const Proxy& p = proxies_[k];
      int inner = p.bonds[0], outer = p.bonds[1];
      if (inner < 0 || outer < 0) continue;
      int ref = proxy_ref(static_cast<int>(k));
      ir::Bond& bi = graph_.bonds[static_cast<std::size_t>(inner)];
      ir::Bond& bo = graph_.bonds[static_cast<std::size_t>(outer)];
      bool outer_in = bo.head == ref;
      bool inner_out = bi.tail == ref;
      if (outer_in != inner_out) {
        diags_.error("port-direction", bo.range,
                     "power direction through port '" + p.name + "' is inconsistent: both bonds point " +
                         (outer_in ? "into" : "out of") + " the port")
            .note(bi.range, "the bond inside the submodel")
            .note("reverse one of the two bonds so that power passes through the port");
        continue;
      }
      int far = graph_.other_end(inner, ref);
      (outer_in ? bo.head : bo.tail) = far;
      replace_bond(far, inner, outer);
      dead_[static_cast<std::size_t>(inner)] = true;
    }
  }

  void replace_bond(int node, int from, int to) {
    if (node >= 0) {
      for (int& b : graph_.elements[static_cast<std::size_t>(node)].bonds)
        if (b == from) b = to;
    } else {
      for (int& b : proxies_[static_cast<std::size_t>(proxy_index(node))].bonds)
        if (b == from) b = to;
    }
  }

  // Drops dead bonds in place (a copy of the bond table would double the
  // memory of the largest IR table).
  void compact_bonds() {
    std::vector<int> renumber(graph_.bonds.size(), -1);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < graph_.bonds.size(); ++i) {
      const ir::Bond& b = graph_.bonds[i];
      if (dead_[i] || b.tail < 0 || b.head < 0) continue;  // an unjoined port end: already reported
      renumber[i] = static_cast<int>(kept);
      if (kept != i) graph_.bonds[kept] = std::move(graph_.bonds[i]);
      ++kept;
    }
    for (ir::Element& el : graph_.elements)
      for (int& b : el.bonds)
        if (b >= 0) b = renumber[static_cast<std::size_t>(b)];
    graph_.bonds.erase(graph_.bonds.begin() + static_cast<std::ptrdiff_t>(kept), graph_.bonds.end());
    for (std::size_t i = 0; i < graph_.bonds.size(); ++i)
      if (graph_.bonds[i].name.empty()) graph_.bonds[i].name = "b" + std::to_string(i);
  }

  // --- dimensions --------------------------------------------------------------------
  int find(std::vector<int>& parent, int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  }

  // A matrix modulus [[...], ...] fixes the two dimensions of a two-port.
  static std::optional<std::pair<int, int>> matrix_shape(const ir::Expr& r) {
    if (r.kind != ir::Expr::Kind::kList || r.args.empty() || r.args[0].kind != ir::Expr::Kind::kList)
      return std::nullopt;
    return std::pair<int, int>{static_cast<int>(r.args.size()), static_cast<int>(r.args[0].args.size())};
  }

  void infer_dimensions() {
    const std::size_t n = graph_.bonds.size();
    std::vector<int> parent(n);
    std::vector<int> dim(n, 0);           // known dimension of a class root
    std::vector<int> origin(n, -1);       // element that fixed it
    for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<int>(i);

    auto fix = [&](int bond, int d, int element) {
      if (bond < 0) return;
      int r = find(parent, bond);
      if (dim[static_cast<std::size_t>(r)] == 0) {
        dim[static_cast<std::size_t>(r)] = d;
        origin[static_cast<std::size_t>(r)] = element;
      } else if (dim[static_cast<std::size_t>(r)] != d) {
        mismatch(bond, d, element, dim[static_cast<std::size_t>(r)], origin[static_cast<std::size_t>(r)]);
      }
    };
    auto unite = [&](int a, int b) {
      if (a < 0 || b < 0) return;
      int ra = find(parent, a), rb = find(parent, b);
      if (ra == rb) return;
      int da = dim[static_cast<std::size_t>(ra)], db = dim[static_cast<std::size_t>(rb)];
      if (da && db && da != db) {
        mismatch(b, db, origin[static_cast<std::size_t>(rb)], da, origin[static_cast<std::size_t>(ra)]);
        return;
      }
      parent[static_cast<std::size_t>(rb)] = ra;
      if (!da) {
        dim[static_cast<std::size_t>(ra)] = db;
        origin[static_cast<std::size_t>(ra)] = origin[static_cast<std::size_t>(rb)];
      }
    };

    for (std::size_t e = 0; e < graph_.elements.size(); ++e) {
      const ir::Element& el = graph_.elements[e];
      int ei = static_cast<int>(e);
      if (ir::is_junction(el.kind)) {
        for (std::size_t k = 1; k < el.bonds.size(); ++k) unite(el.bonds[0], el.bonds[k]);
        if (el.dim && !el.bonds.empty()) fix(el.bonds[0], el.dim, ei);
      } else if (!el.robot_frame.empty()) {
        // Joint velocities in, body twist out (f2 = J_b(q) f1).
        fix(el.bonds[0], graph_.robots[static_cast<std::size_t>(el.robot)].model->dof(), ei);
        fix(el.bonds[1], 6, ei);
      } else if (ir::is_two_port(el.kind)) {
        auto shape = el.law ? matrix_shape(*el.law) : std::nullopt;
        if (shape) {
          // TF/MTF: f2 = r f1, so r is (dim p2 x dim p1); GY/MGY: e1 = r f2.
          bool gy = ir::is_gyrator(el.kind);
          fix(el.bonds[0], gy ? shape->first : shape->second, ei);
          fix(el.bonds[1], gy ? shape->second : shape->first, ei);
        } else {
          unite(el.bonds[0], el.bonds[1]);
          if (el.dim) fix(el.bonds[0], el.dim, ei);
        }
      } else if (el.kind == ElementKind::kPort) {
        if (el.dim) fix(el.bonds[0], el.dim, ei);
      } else if (el.dim) {
        fix(el.bonds[0], el.dim, ei);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      int d = dim[static_cast<std::size_t>(find(parent, static_cast<int>(i)))];
      graph_.bonds[i].dim = d ? d : 1;
    }
    for (ir::Element& el : graph_.elements) {
      if (el.dim == 0) el.dim = el.bonds.empty() || el.bonds[0] < 0 ? 1 : graph_.bonds[std::size_t(el.bonds[0])].dim;
      if (el.state) el.state->initial.resize(static_cast<std::size_t>(el.dim), el.state->initial.front());
    }
  }

  // --- controller elements ----------------------------------------------------
  // Each Cartesian element finds the frame whose twist its bond carries
  // (directly or through 1-junctions, which share the flow); gravity
  // compensation finds the robot whose joint port it is bonded to. Both then
  // fix their port units, and a spring without an equilibrium holds the
  // frame's pose at the robot's q0.
  void bind_controller_elements() {
    bind_projected_frames();
    for (std::size_t i = 0; i < graph_.elements.size(); ++i) {
      ir::Element& el = graph_.elements[i];
      if (el.controller == ir::ControllerKind::kNone || el.bonds.empty() || el.bonds[0] < 0) continue;
      const std::string what = std::string(ir::display_kind(el)) + " '" + el.name + "'";
      if (el.controller == ir::ControllerKind::kNullspaceProjection) {
        bind_projection(el, what);
        continue;
      }
      if (el.controller == ir::ControllerKind::kDynamicDecoupling) {
        bind_decoupling(el, what);
        continue;
      }
      if (el.controller == ir::ControllerKind::kGravityCompensation || el.controller == ir::ControllerKind::kJointSpring ||
          el.controller == ir::ControllerKind::kNullspaceDamper || el.controller == ir::ControllerKind::kEnergyBudget) {
        const int robot = joint_robot(graph_.other_end(el.bonds[0], int(i)));
        if (robot < 0) {
          diags_.error("controller-binding", graph_.bonds[std::size_t(el.bonds[0])].range,
                       what + " must be bonded to a robot's joint port")
              .note(el.name_range, "write 'bond " + el.name + " -> ROBOT;' with the robot's name");
          continue;
        }
        el.robot = robot;
        const ir::Element& q = graph_.elements[std::size_t(graph_.robots[std::size_t(robot)].q_storage)];
        el.port_effort_units = q.port_effort_units;
        if (el.controller == ir::ControllerKind::kJointSpring) rest_at_initial(el, q);
        continue;
      }
      int frame = frame_of(int(i));
      if (frame < 0) {
        diags_.error("controller-binding", graph_.bonds[std::size_t(el.bonds[0])].range,
                     what + " must take the twist of exactly one robot frame")
            .note(el.name_range, "bond it to 'ROBOT.frame(\"LINK\")', directly or through a 1-junction");
        continue;
      }
      el.controller_frame = frame;
      el.robot = graph_.elements[std::size_t(frame)].robot;
      el.port_effort_units = {graph_.elements[std::size_t(frame)].port_effort_units[1]};
      if (el.controller == ir::ControllerKind::kCartesianDamper && el.damped_spring >= 0) {
        const ir::Element& spring = graph_.elements[std::size_t(el.damped_spring)];
        if (frame_of(el.damped_spring) != frame)
          diags_.error("controller-binding", el.name_range,
                       what + " damps '" + spring.name + "', which is on another frame")
              .note(spring.name_range, "'" + spring.name + "' declared here");
      }
      if (el.controller == ir::ControllerKind::kCartesianSpring) hold_initial_pose(el);
    }
    bind_shaping();
    for (std::size_t i = 0; i < graph_.elements.size(); ++i) {
      const ir::Element& el = graph_.elements[i];
      if (el.controller != ir::ControllerKind::kEnergyBudget || el.robot < 0) continue;
      for (std::size_t j = 0; j < i; ++j)
        if (graph_.elements[j].controller == ir::ControllerKind::kEnergyBudget && graph_.elements[j].robot == el.robot)
          diags_.error("controller-binding", el.name_range,
                       "robot '" + graph_.robots[std::size_t(el.robot)].name + "' already has an EnergyBudget")
              .note(graph_.elements[j].name_range, "'" + graph_.elements[j].name + "' declared here")
              .note("one budget bounds the energy of all the robot's controller elements (eq. 4.8)");
    }
  }

  // Impedance shaping orders a robot's tasks in one chain of `shaped_under`
  // links (sec. 3.4.4, fig. 3.7): the main task is the spring nothing is
  // shaped under, and each shaped spring names the next higher priority.
  void bind_shaping() {
    std::map<int, int> below;  // spring -> the spring shaped under it
    for (std::size_t i = 0; i < graph_.elements.size(); ++i) {
      ir::Element& el = graph_.elements[i];
      if (el.shaped_under < 0 || el.robot < 0) continue;
      const ir::Element& above = graph_.elements[std::size_t(el.shaped_under)];
      const std::string what = "CartesianSpring '" + el.name + "'";
      if (above.robot != el.robot) {
        diags_.error("controller-binding", el.shaped_under_range,
                     what + " is shaped under '" + above.name + "', which acts on another robot")
            .note(above.name_range, "'" + above.name + "' declared here");
        el.shaped_under = -1;
        continue;
      }
      auto [it, fresh] = below.emplace(el.shaped_under, int(i));
      if (!fresh) {
        const ir::Element& other = graph_.elements[std::size_t(it->second)];
        diags_.error("controller-binding", el.shaped_under_range,
                     what + " and '" + other.name + "' are both shaped under '" + above.name + "'")
            .note(other.shaped_under_range, "'" + other.name + "' is shaped under it here")
            .note("the tasks form one priority chain (eq. 3.44): shape one of them under the other");
        el.shaped_under = -1;
      }
    }
    // A cycle has no main task.
    for (std::size_t i = 0; i < graph_.elements.size(); ++i) {
      std::set<int> seen;
      int j = int(i);
      while (j >= 0 && seen.insert(j).second) j = graph_.elements[std::size_t(j)].shaped_under;
      if (j != int(i)) continue;
      ir::Element& el = graph_.elements[i];
      diags_.error("controller-binding", el.shaped_under_range,
                   "the shaping of CartesianSpring '" + el.name + "' is a cycle: no task is the main task")
          .note("the main task is the spring that names no 'shaped_under'");
      for (int k : seen) graph_.elements[std::size_t(k)].shaped_under = -1;
    }
  }

  // The robot whose joint velocities junction `j` carries: the robot's
  // joint junction, or a 1-junction on port 2 of a NullspaceProjection whose
  // port 1 carries them (f2 = f1); -1 for none.
  int joint_robot(int j) const {
    std::set<int> seen;
    while (j >= 0 && seen.insert(j).second) {
      for (std::size_t r = 0; r < graph_.robots.size(); ++r)
        if (graph_.robots[r].junction == j) return int(r);
      if (graph_.elements[std::size_t(j)].kind != ElementKind::kOne) return -1;
      int above = -1;
      for (int b : graph_.elements[std::size_t(j)].bonds) {
        const int other = graph_.other_end(b, j);
        const ir::Element& o = graph_.elements[std::size_t(other)];
        if (o.controller == ir::ControllerKind::kNullspaceProjection && o.bonds[1] == b && o.bonds[0] >= 0)
          above = graph_.other_end(o.bonds[0], other);
      }
      j = above;
    }
    return -1;
  }

  // A frame declared with `via = JUNCTION` hangs on projected joint torques:
  // the junction must carry the same robot's joint velocities.
  void bind_projected_frames() {
    for (const ir::Element& el : graph_.elements) {
      if (el.robot_frame.empty() || el.bonds[0] < 0) continue;
      const int j = graph_.other_end(el.bonds[0], int(&el - graph_.elements.data()));
      const ir::Robot& robot = graph_.robots[std::size_t(el.robot)];
      if (joint_robot(j) == el.robot) continue;
      const ir::Element& junction = graph_.elements[std::size_t(j)];
      diags_.error("controller-binding", el.range,
                   "frame '" + el.robot_frame + "' of '" + robot.name + "' hangs on '" + junction.name +
                       "', which does not carry the robot's joint velocities")
          .note(junction.name_range, "'via' takes a 1-junction on port 2 of a NullspaceProjection of '" +
                                         robot.name + "' (bond ROBOT -> PROJECTION -> JUNCTION)");
    }
  }

  // A projection between a robot's joint port (or projected torques of a
  // higher-priority task) on port 1 and a 1-junction on port 2, for the task
  // of a spring on the same robot.
  void bind_projection(ir::Element& el, const std::string& what) {
    const int index = int(&el - graph_.elements.data());
    const int robot = joint_robot(graph_.other_end(el.bonds[0], index));
    if (robot < 0) {
      diags_.error("controller-binding", graph_.bonds[std::size_t(el.bonds[0])].range,
                   what + " must take a robot's joint velocities on its first port")
          .note(el.name_range, "write 'bond ROBOT -> " + el.name + " -> JUNCTION;' (or bond it from the junction of "
                               "a higher-priority projection)");
      return;
    }
    el.robot = robot;
    const ir::Element& q = graph_.elements[std::size_t(graph_.robots[std::size_t(robot)].q_storage)];
    el.port_effort_units = {q.port_effort_units[0], q.port_effort_units[0]};
    if (el.bonds[1] < 0) return;
    const ir::Element& below = graph_.elements[std::size_t(graph_.other_end(el.bonds[1], index))];
    if (below.kind != ElementKind::kOne)
      diags_.error("controller-binding", graph_.bonds[std::size_t(el.bonds[1])].range,
                   what + " must pass the joint velocities to a 1-junction on its second port")
          .note(below.name_range, "the lower-priority elements hang on that junction (frames with 'via = ...')");
    if (el.damped_spring < 0) return;
    const ir::Element& spring = graph_.elements[std::size_t(el.damped_spring)];
    const int frame = frame_of(el.damped_spring);
    if (frame < 0 || graph_.elements[std::size_t(frame)].robot != robot)
      diags_.error("controller-binding", el.name_range, what + " projects the task of '" + spring.name +
                                                            "', which is not on a frame of the same robot")
          .note(spring.name_range, "'" + spring.name + "' declared here");
  }

  // A decoupling between the twist of a frame on port 1 and a 1-junction of
  // its task's spring and damper on port 2, for a spring on that frame.
  void bind_decoupling(ir::Element& el, const std::string& what) {
    const int index = int(&el - graph_.elements.data());
    const int frame = frame_of(index);
    if (frame < 0 || graph_.elements[std::size_t(frame)].bonds[1] != el.bonds[0]) {
      diags_.error("controller-binding", graph_.bonds[std::size_t(el.bonds[0])].range,
                   what + " must take the twist of a robot frame on its first port")
          .note(el.name_range, "write 'bond ROBOT.frame(\"LINK\") -> " + el.name + " -> JUNCTION;'");
      return;
    }
    const ir::Element& f = graph_.elements[std::size_t(frame)];
    el.controller_frame = frame;
    el.robot = f.robot;
    el.port_effort_units = {f.port_effort_units[1], f.port_effort_units[1]};
    if (el.bonds[1] < 0) return;
    const ir::Element& below = graph_.elements[std::size_t(graph_.other_end(el.bonds[1], index))];
    if (below.kind != ElementKind::kOne)
      diags_.error("controller-binding", graph_.bonds[std::size_t(el.bonds[1])].range,
                   what + " must pass the twist to a 1-junction on its second port")
          .note(below.name_range, "the task's spring and damper hang on that junction");
    if (el.damped_spring < 0) return;
    const ir::Element& spring = graph_.elements[std::size_t(el.damped_spring)];
    if (frame_of(el.damped_spring) != frame)
      diags_.error("controller-binding", el.name_range,
                   what + " decouples the task of '" + spring.name + "', which is on another frame")
          .note(spring.name_range, "'" + spring.name + "' declared here");
  }

  // The robot frame MTF whose twist reaches element `e`'s bond through
  // 1-junctions, and through DynamicDecouplings from their second port to
  // their first (f2 = f1); -1 when none or more than one does.
  int frame_of(int e) const {
    std::vector<int> stack = {e};
    std::set<int> seen = {e};
    int found = -1, count = 0;
    while (!stack.empty()) {
      const int node = stack.back();
      stack.pop_back();
      const ir::Element& n = graph_.elements[std::size_t(node)];
      const bool decoupling = node != e && n.controller == ir::ControllerKind::kDynamicDecoupling;
      for (int b : n.bonds) {
        if (b < 0 || (decoupling && b != n.bonds[0])) continue;
        int other = graph_.other_end(b, node);
        if (!seen.insert(other).second) continue;
        const ir::Element& o = graph_.elements[std::size_t(other)];
        if (!o.robot_frame.empty() && o.bonds.size() == 2 && o.bonds[1] == b) {
          found = other;
          ++count;
        } else if (o.kind == ElementKind::kOne ||
                   (o.controller == ir::ControllerKind::kDynamicDecoupling && o.bonds[1] == b)) {
          stack.push_back(other);
        }
      }
    }
    return count == 1 ? found : -1;
  }

  // A joint spring without `q_rest` holds the robot's q0; its lists have one
  // value per joint.
  void rest_at_initial(ir::Element& spring, const ir::Element& q) {
    const auto n = static_cast<std::size_t>(q.dim);
    for (const auto& [name, expr] : spring.controller_fields)
      if (expr.kind == ir::Expr::Kind::kList && expr.args.size() != n)
        diags_.error("dimension-mismatch", expr.range,
                     "'" + name + "' of JointSpring '" + spring.name + "' takes " + std::to_string(n) +
                         " values (one per joint) or one for all, not " + std::to_string(expr.args.size()));
    if (spring.controller_field("q_rest") || !q.state) return;
    ir::Expr e;
    e.kind = ir::Expr::Kind::kList;
    e.range = spring.name_range;
    for (double v : q.state->initial) e.args.push_back(ir::Expr::constant(v, spring.name_range));
    spring.controller_fields.emplace_back("q_rest", std::move(e));
  }

  // A spring without `position` or `orientation` holds its frame's pose at
  // the robot's q0 (the robot's initial configuration).
  // A position written relative to `start` reads the frame's position at q0.
  static void fill_start(ir::Expr& e, const Eigen::Vector3d& p) {
    if (e.is_start_position()) e.number = p[e.function.back() - 'x'];
    for (ir::Expr& a : e.args) fill_start(a, p);
  }

  void hold_initial_pose(ir::Element& spring) {
    const bool has_p = spring.controller_field("position"), has_o = spring.controller_field("orientation");
    const ir::Robot& robot = graph_.robots[std::size_t(spring.robot)];
    const ir::Element& frame = graph_.elements[std::size_t(spring.controller_frame)];
    const robot::Frame* f = robot.model->find_frame(frame.robot_frame);
    if (!f) return;
    const ir::Element& q = graph_.elements[std::size_t(robot.q_storage)];
    const spatial::SE3 pose = robot.model->frame_pose(*f, q.state ? q.state->initial : std::vector<double>{});
    for (auto& [name, expr] : spring.controller_fields)
      if (name == "position") fill_start(expr, pose.p);
    if (has_p && has_o) return;
    auto list = [&](const Eigen::Vector3d& v) {
      ir::Expr e;
      e.kind = ir::Expr::Kind::kList;
      e.range = spring.name_range;
      for (int k = 0; k < 3; ++k) e.args.push_back(ir::Expr::constant(v[k], spring.name_range));
      return e;
    };
    if (!has_p) spring.controller_fields.emplace_back("position", list(pose.p));
    if (!has_o) {
      // roll-pitch-yaw of R = Rz(y) Ry(p) Rx(r) (SE3::from_xyz_rpy's convention).
      const Eigen::Matrix3d& R = pose.R;
      const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
      const double roll = std::atan2(R(2, 1), R(2, 2));
      const double yaw = std::atan2(R(1, 0), R(0, 0));
      spring.controller_fields.emplace_back("orientation", list(Eigen::Vector3d(roll, pitch, yaw)));
    }
  }

  void mismatch(int bond, int d, int element, int other_d, int other_element) {
    auto diag = diags_.error("dimension-mismatch", graph_.bonds[static_cast<std::size_t>(bond)].range,
                             "dimension mismatch: this bond connects ports of dimension " + std::to_string(other_d) +
                                 " and " + std::to_string(d));
    if (other_element >= 0)
      diag.note(graph_.elements[static_cast<std::size_t>(other_element)].name_range,
                "'" + graph_.elements[static_cast<std::size_t>(other_element)].name + "' has dimension " +
                    std::to_string(other_d));
    if (element >= 0)
      diag.note(graph_.elements[static_cast<std::size_t>(element)].name_range,
                "'" + graph_.elements[static_cast<std::size_t>(element)].name + "' has dimension " + std::to_string(d));
  }

  const LoadedProgram& program_;
  DiagnosticEngine& diags_;
  ElaborateOptions options_;
  std::map<std::string, const ast::Model*> models_;
  std::set<const ast::Model*> active_;
  /// Parameters bound to an expression of other parameters (Symbol::Kind::kBoundParam).
  struct BoundParam {
    ir::Expr definition;  // over independent parameters only, SI
    Quantity value;
  };
  std::vector<BoundParam> bound_params_;
  std::vector<std::unique_ptr<Scope>> scopes_;
  std::map<int, const Scope*> instance_scope_;
  std::vector<Proxy> proxies_;
  std::map<std::string, SourceRange> bond_names_;
  std::vector<bool> dead_;
  int frame_offsets_ = 0;  // frames added with an offset, for unique names
  std::set<int> excused_;  // elements (and proxy refs) named in a bond that failed
  ir::Graph graph_;
};

}  // namespace

std::optional<ir::Graph> elaborate(const LoadedProgram& program, DiagnosticEngine& diags,
                                   const ElaborateOptions& options) {
  return Elaborator(program, diags, options).run();
}

}  // namespace bondc
