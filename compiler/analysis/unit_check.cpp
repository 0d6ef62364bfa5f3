#include "analysis/unit_check.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace bondc {
namespace {

using ir::ElementKind;
using ir::Expr;

// The shape of an expression's value.
struct Shape {
  int rows = 1;  // vector: rows = n, cols = 1; matrix: rows x cols
  int cols = 1;
  bool matrix = false;
  bool scalar() const { return !matrix && rows == 1; }
  bool operator==(const Shape&) const = default;
  std::string str() const {
    if (scalar()) return "a scalar";
    if (!matrix) return "a " + std::to_string(rows) + "-vector";
    return "a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix";
  }
  static Shape vector(int n) { return {n, 1, false}; }
};

// The unit of an expression as c * X^k, where X is the (possibly unknown)
// unit of the one port variable a resistor law reads.
struct Monomial {
  Unit c;
  Rational k;
  bool operator==(const Monomial&) const = default;
};

// The unit and shape of an expression's value. A scalar, a matrix (one
// unit for all entries) and a vector whose components share a unit, the
// common case, have `unit` alone. A vector whose components differ (a
// wrench [fx, fy, fz, mx, my, mz]) has one unit per component in `parts`;
// `unit` is then that of component 0.
struct Typed {
  Typed(Monomial u = {}, Shape s = {}) : unit(std::move(u)), shape(s) {}
  // A vector from the units of its components: uniform when they are equal.
  static Typed vector(std::vector<Monomial> units) {
    Typed t(units.at(0), Shape::vector(static_cast<int>(units.size())));
    if (std::any_of(units.begin(), units.end(), [&](const Monomial& m) { return !(m == units[0]); }))
      t.parts = std::move(units);
    return t;
  }
  bool mixed() const { return !parts.empty(); }
  const Monomial& at(int k) const { return parts.empty() ? unit : parts[static_cast<std::size_t>(k)]; }

  Monomial unit;
  Shape shape;
  std::vector<Monomial> parts;  // per component of a mixed vector; empty otherwise
};

// True when an exponent of `t` overflowed (Rational::valid()).
bool out_of_range(const Typed& t) {
  auto bad = [](const Monomial& m) { return !m.c.valid() || !m.k.valid(); };
  return bad(t.unit) || std::any_of(t.parts.begin(), t.parts.end(), bad);
}

// Weighted union-find: E_x = off[x] * E_parent^sign[x].
class UnitSolver {
 public:
  explicit UnitSolver(std::size_t n) : parent_(n), sign_(n, 1), off_(n), size_(n, 1), known_(n), origin_(n, -1) {
    for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<int>(i);
  }

  struct Rel {
    int root;
    int sign;
    Unit off;
  };

  Rel find(int x) {
    auto ux = static_cast<std::size_t>(x);
    if (parent_[ux] == x) return {x, 1, Unit{}};
    Rel p = find(parent_[ux]);  // depth is O(log n) by union by size
    off_[ux] = off_[ux] * p.off.pow({sign_[ux], 1});
    sign_[ux] = sign_[ux] * p.sign;
    parent_[ux] = p.root;
    return {p.root, sign_[ux], off_[ux]};
  }

  std::optional<Unit> value(int x) {
    Rel r = find(x);
    const auto& k = known_[static_cast<std::size_t>(r.root)];
    if (!k) return std::nullopt;
    return r.off * k->pow({r.sign, 1});
  }
  int origin(int x) { return origin_[static_cast<std::size_t>(find(x).root)]; }

  /// E_x = u. Returns false (and leaves the old value) on a conflict.
  bool set(int x, const Unit& u, int element) {
    Rel r = find(x);
    // u = off * E_r^s  =>  E_r = (u / off)^s
    Unit root_value = (u / r.off).pow({r.sign, 1});
    auto& k = known_[static_cast<std::size_t>(r.root)];
    if (k) return *k == root_value;
    k = root_value;
    origin_[static_cast<std::size_t>(r.root)] = element;
    return true;
  }

  /// E_x = c * E_y^s. Returns false on a conflict.
  bool relate(int x, int y, const Unit& c, int s, int element) {
    Rel rx = find(x), ry = find(y);
    // E_rx = (c * oy^s / ox)^sx * E_ry^(sx * s * sy)
    Unit o = (c * ry.off.pow({s, 1}) / rx.off).pow({rx.sign, 1});
    int sg = rx.sign * s * ry.sign;
    if (rx.root == ry.root) {
      if (sg == 1) return o.is_dimensionless();
      // E_r = o / E_r  =>  E_r = o^(1/2)
      return set(rx.root, o.pow({1, 2}), element);
    }
    auto ux = static_cast<std::size_t>(rx.root), uy = static_cast<std::size_t>(ry.root);
    std::optional<Unit> kx = known_[ux], ky = known_[uy];
    if (kx && ky) return *kx == o * ky->pow({sg, 1});
    int child = rx.root, par = ry.root;
    Unit off = o;
    if (size_[ux] > size_[uy]) {  // hang the smaller tree: E_ry = (E_rx / o)^sg
      std::swap(child, par);
      off = o.pow({-sg, 1});
    }
    auto uc = static_cast<std::size_t>(child), up = static_cast<std::size_t>(par);
    std::optional<Unit> child_known = known_[uc];
    int child_origin = origin_[uc];
    parent_[uc] = par;
    sign_[uc] = sg;
    off_[uc] = off;
    size_[up] += size_[uc];
    if (child_known && !known_[up]) {
      known_[up] = (*child_known / off).pow({sg, 1});
      origin_[up] = child_origin;
    }
    return true;
  }

 private:
  std::vector<int> parent_;
  std::vector<int> sign_;
  std::vector<Unit> off_;
  std::vector<int> size_;
  std::vector<std::optional<Unit>> known_;
  std::vector<int> origin_;
};

class UnitChecker {
 public:
  UnitChecker(ir::Graph& g, DiagnosticEngine& diags)
      : g_(g), diags_(&diags), offset_(offsets(g)), solver_(static_cast<std::size_t>(offset_.back())) {}

  // Junctions first (they carry no unit of their own), then the units
  // elements fix themselves (robot ports, kernels: given, not derived from
  // a law), then storage, whose energies are checked to be in joules and so
  // are the most trustworthy, then the two-ports' moduli and the one unit
  // per port of a matrix modulus, then sources: a conflict is then reported
  // at the law that is most likely wrong (a transformer's ratio rather than
  // the storage behind it).
  void run() {
    auto pass = [&](auto wanted) {
      for (std::size_t e = 0; e < g_.elements.size(); ++e)
        if (wanted(g_.elements[e].kind)) constrain(static_cast<int>(e));
    };
    pass([](ElementKind k) { return ir::is_junction(k); });
    for (std::size_t e = 0; e < g_.elements.size(); ++e) pin(static_cast<int>(e));
    for (std::size_t e = 0; e < g_.elements.size(); ++e) check_controller_fields(static_cast<int>(e));
    pass([](ElementKind k) { return ir::is_storage(k); });
    pass([](ElementKind k) { return ir::is_two_port(k); });
    tie_matrix_ports();
    pass([](ElementKind k) { return k == ElementKind::kSe || k == ElementKind::kSf || k == ElementKind::kR; });
    solve_resistors();
    for (std::size_t b = 0; b < g_.bonds.size(); ++b) {
      ir::Bond& bond = g_.bonds[b];
      bond.effort_units.clear();
      bond.effort_unit.reset();
      bond.flow_unit.reset();
      std::vector<Unit> units;
      for (int k = 0; k < dim(static_cast<int>(b)); ++k) {
        auto u = solver_.value(var(static_cast<int>(b), k));
        if (!u) break;
        units.push_back(*u);
      }
      if (static_cast<int>(units.size()) != dim(static_cast<int>(b))) continue;
      if (std::all_of(units.begin(), units.end(), [&](const Unit& x) { return x == units[0]; })) {
        bond.effort_unit = units[0];
        bond.flow_unit = Unit::watt() / units[0];
      }
      bond.effort_units = std::move(units);
    }
  }

 private:
  ir::Element& el(int e) { return g_.elements[static_cast<std::size_t>(e)]; }
  const ir::Bond& bond_at(int b) const { return g_.bonds[static_cast<std::size_t>(b)]; }

  // --- variables: one effort unit per component of every bond ---------------------
  // Bond b's components are the variables offset_[b] .. offset_[b+1]-1; the
  // last entry is the number of variables.
  static std::vector<int> offsets(const ir::Graph& g) {
    std::vector<int> off(g.bonds.size() + 1, 0);
    for (std::size_t b = 0; b < g.bonds.size(); ++b) off[b + 1] = off[b] + std::max(g.bonds[b].dim, 1);
    return off;
  }
  int dim(int bond) const {
    const auto b = static_cast<std::size_t>(bond);
    return offset_[b + 1] - offset_[b];
  }
  int var(int bond, int k) const { return offset_[static_cast<std::size_t>(bond)] + k; }
  std::string unit_str(int bond, int k) {
    auto u = solver_.value(var(bond, k));
    return u ? u->str() : std::string("?");
  }
  // A bond is mixed while its components neither are all unknown nor all
  // share one known unit. Only then do diagnostics name a component: a
  // uniform multibond keeps the messages of a scalar bond.
  bool mixed(int bond) {
    std::optional<Unit> first = solver_.value(var(bond, 0));
    for (int k = 1; k < dim(bond); ++k) {
      std::optional<Unit> u = solver_.value(var(bond, k));
      if (u.has_value() != first.has_value() || (u && !(*u == *first))) return true;
    }
    return false;
  }
  std::string bond_ref(int bond, int k, bool component) const {
    return (component ? "component " + std::to_string(k) + " of " : std::string()) + "bond '" + bond_at(bond).name +
           "'";
  }
  // True when the element fixes the units of its port `port` itself.
  bool pinned(const ir::Element& e, std::size_t port) const {
    return port < e.port_effort_units.size() && !e.port_effort_units[port].empty();
  }
  bool any_pinned(const ir::Element& e) const {
    for (std::size_t p = 0; p < e.port_effort_units.size(); ++p)
      if (pinned(e, p)) return true;
    return false;
  }

  // --- expressions -----------------------------------------------------------
  Shape shape_of_symbol(int element) { return dim_shape(el(element).dim); }
  static Shape dim_shape(int dim) { return dim <= 1 ? Shape{} : Shape::vector(dim); }

  std::optional<Typed> type(const Expr& e, int self) {
    using K = Expr::Kind;
    switch (e.kind) {
      case K::kNumber: return e.is_start_position() ? Typed{{Unit::base(Unit::kMetre), {}}, {}} : Typed{{}, {}};
      case K::kParam: return Typed{{g_.params[static_cast<std::size_t>(e.index)].unit, {}}, {}};
      case K::kInput: return Typed{{g_.inputs[static_cast<std::size_t>(e.index)].unit, {}}, {}};
      case K::kTime: return Typed{{Unit::second(), {}}, {}};
      case K::kState: {
        const ir::Element& s = el(e.index);
        return Typed{{s.state ? s.state->unit : Unit{}, {}}, shape_of_symbol(e.index)};
      }
      case K::kEffort:
      case K::kFlow: {
        // The port variable of a resistor law: its units where the bond's
        // are known (one for all components, or one per component),
        // otherwise the unknown X of the monomial c X^k.
        Shape s = shape_of_symbol(self);
        if (port_units_.empty()) return Typed{{Unit{}, {1, 1}}, s};
        if (port_units_.size() == 1 || static_cast<int>(port_units_.size()) != s.rows)
          return Typed{{port_units_[0], {}}, s};
        std::vector<Monomial> parts;
        for (const Unit& u : port_units_) parts.push_back({u, {}});
        return Typed::vector(std::move(parts));
      }
      case K::kUnary: return type(e.args[0], self);
      case K::kBinary: return binary(e, self);
      case K::kIndex: return index(e, self);
      case K::kList: return list(e, self);
      case K::kCall: return call(e, self);
    }
    return std::nullopt;
  }

  std::optional<Typed> binary(const Expr& e, int self) {
    auto a = type(e.args[0], self);
    auto b = type(e.args[1], self);
    if (!a || !b) return std::nullopt;
    switch (e.op) {
      case '+':
      case '-': {
        const std::string verb = e.op == '+' ? "add" : "subtract";
        if (!a->mixed() && !b->mixed()) {
          if (!(a->unit == b->unit)) {
            diags_->error("unit-mismatch", e.range,
                          "cannot " + verb + " '" + show(a->unit) + "' and '" + show(b->unit) + "'");
            return std::nullopt;
          }
          auto s = broadcast(a->shape, b->shape, e);
          if (!s) return std::nullopt;
          return Typed{a->unit, *s};
        }
        // A vector whose components differ: component by component (a
        // scalar operand must then match every component).
        auto s = broadcast(a->shape, b->shape, e);
        if (!s) return std::nullopt;
        for (int k = 0; k < s->rows; ++k) {
          if (a->at(k) == b->at(k)) continue;
          diags_->error("unit-mismatch", e.range,
                        "cannot " + verb + " '" + show(a->at(k)) + "' and '" + show(b->at(k)) + "' in component " +
                            std::to_string(k));
          return std::nullopt;
        }
        return a->mixed() ? *a : *b;
      }
      case '*':
      case '/': {
        Monomial m = e.op == '*' ? Monomial{a->unit.c * b->unit.c, a->unit.k + b->unit.k}
                                 : Monomial{a->unit.c / b->unit.c, a->unit.k - b->unit.k};
        std::optional<Shape> s;
        if (e.op == '/' && !b->shape.scalar()) {
          diags_->error("shape-mismatch", e.args[1].range, "cannot divide by " + b->shape.str());
          return std::nullopt;
        }
        if (a->shape.scalar()) s = b->shape;
        else if (b->shape.scalar()) s = a->shape;
        else if (a->shape.matrix && a->shape.cols == b->shape.rows)
          s = b->shape.matrix ? Shape{a->shape.rows, b->shape.cols, true} : Shape::vector(a->shape.rows);
        if (!s) {
          diags_->error("shape-mismatch", e.range,
                       "cannot multiply " + a->shape.str() + " by " + b->shape.str())
              .note("for the inner product of two vectors write dot(a, b)");
          return std::nullopt;
        }
        if (!a->mixed() && !b->mixed()) return Typed{m, *s};
        if (a->shape.matrix) {
          diags_->error("unit-mismatch", e.range,
                        "cannot multiply a matrix by a vector whose components have different units (" +
                            show(*b) + "): each entry of the product would add them")
              .note("a matrix has one unit for all entries; scale the components one by one in a list, "
                    "[c0 * v[0], c1 * v[1], ...]");
          return std::nullopt;
        }
        // A scalar scales each component of a vector.
        const Typed& v = a->mixed() ? *a : *b;
        const Monomial& c = a->mixed() ? b->unit : a->unit;
        std::vector<Monomial> parts;
        for (const Monomial& x : v.parts)
          parts.push_back(e.op == '/' ? Monomial{x.c / c.c, x.k - c.k}
                          : a->mixed() ? Monomial{x.c * c.c, x.k + c.k}
                                       : Monomial{c.c * x.c, c.k + x.k});
        return Typed::vector(std::move(parts));
      }
      case '^': {
        if (!(b->unit == Monomial{}) || !b->shape.scalar()) {
          diags_->error("unit-mismatch", e.args[1].range, "an exponent must be a dimensionless scalar");
          return std::nullopt;
        }
        if (a->unit == Monomial{} && !a->mixed()) return a;
        auto p = constant(e.args[1]);
        if (!p) {
          diags_->error("unit-mismatch", e.args[1].range,
                        "the exponent of a quantity with unit '" + show(*a) + "' must be a constant number");
          return std::nullopt;
        }
        Rational r = Rational::twelfths(*p);
        Typed out = a->mixed() ? each(*a, [&](const Monomial& x) { return Monomial{x.c.pow(r), x.k * r}; })
                               : Typed{{a->unit.c.pow(r), a->unit.k * r}, a->shape};
        if (!out_of_range(out)) return out;
        diags_->error("unit-exponent-range", e.args[1].range,
                      "this exponent takes the unit '" + show(*a) + "' past the range of unit exponents")
            .note("a unit's exponents are fractions with numerator and denominator up to " +
                  std::to_string(Rational::kMax));
        return std::nullopt;
      }
      default: return std::nullopt;
    }
  }

  std::optional<Shape> broadcast(const Shape& a, const Shape& b, const Expr& e) {
    if (a == b) return a;
    if (a.scalar()) return b;
    if (b.scalar()) return a;
    diags_->error("shape-mismatch", e.range, "cannot combine " + a.str() + " with " + b.str());
    return std::nullopt;
  }

  std::optional<double> constant(const Expr& e) {
    switch (e.kind) {
      case Expr::Kind::kNumber: return e.number;
      case Expr::Kind::kUnary: {
        auto v = constant(e.args[0]);
        return v ? std::optional<double>(e.op == '-' ? -*v : *v) : std::nullopt;
      }
      case Expr::Kind::kBinary: {
        auto a = constant(e.args[0]), b = constant(e.args[1]);
        if (!a || !b) return std::nullopt;
        switch (e.op) {
          case '+': return *a + *b;
          case '-': return *a - *b;
          case '*': return *a * *b;
          case '/': return *a / *b;
          default: return std::nullopt;
        }
      }
      default: return std::nullopt;
    }
  }

  std::optional<Typed> index(const Expr& e, int self) {
    auto a = type(e.args[0], self);
    auto i = type(e.args[1], self);
    if (!a || !i) return std::nullopt;
    auto v = constant(e.args[1]);
    if (a->shape.scalar()) {
      diags_->error("shape-mismatch", e.range, "cannot index a scalar");
      return std::nullopt;
    }
    if (!v || *v != std::floor(*v) || *v < 0 || *v >= a->shape.rows) {
      diags_->error("index-out-of-range", e.args[1].range,
                   "index must be a constant integer from 0 to " + std::to_string(a->shape.rows - 1));
      return std::nullopt;
    }
    if (a->mixed()) return Typed{a->at(static_cast<int>(*v)), Shape{}};
    Shape s = a->shape.matrix ? Shape::vector(a->shape.cols) : Shape{};
    if (s.rows == 1 && a->shape.matrix) s = Shape{};
    return Typed{a->unit, s};
  }

  // A list of scalars is a vector, whose components may have different
  // units (a wrench [fx, fy, fz, mx, my, mz]); a list of rows is a matrix,
  // which has one unit for all entries.
  std::optional<Typed> list(const Expr& e, int self) {
    if (e.args.empty()) {
      diags_->error("shape-mismatch", e.range, "empty list");
      return std::nullopt;
    }
    std::optional<Typed> first;
    std::vector<Monomial> parts;
    for (const Expr& a : e.args) {
      auto t = type(a, self);
      if (!t) return std::nullopt;
      if (!first) {
        first = t;
        if (t->shape.matrix) {
          diags_->error("shape-mismatch", a.range, "lists nest at most two levels (a matrix of rows)");
          return std::nullopt;
        }
      } else if (!(t->shape == first->shape)) {
        diags_->error("shape-mismatch", a.range, "rows of a matrix must have equal length");
        return std::nullopt;
      }
      if (t->shape.scalar()) {
        parts.push_back(t->unit);
        continue;
      }
      if (t->mixed() || !(t->unit == first->unit)) {
        diags_->error("unit-mismatch", a.range,
                      t->mixed() ? "the entries of a matrix must share a unit, but this row has " + show(*t)
                                 : "the entries of a matrix must share a unit: '" + show(t->unit) + "' after '" +
                                       show(first->unit) + "'")
            .note("a matrix has one unit for all entries (write 0*c for a zero entry, or c * [[1, 0], [0, 1]]); "
                  "a vector may have one unit per component: write it as a list of scalars, [fx, fy, mz]");
        return std::nullopt;
      }
    }
    auto n = static_cast<int>(e.args.size());
    if (first->shape.scalar()) return Typed::vector(std::move(parts));
    return Typed{first->unit, Shape{n, first->shape.rows, true}};
  }

  std::optional<Typed> call(const Expr& e, int self) {
    std::vector<Typed> args;
    for (const Expr& a : e.args) {
      auto t = type(a, self);
      if (!t) return std::nullopt;
      args.push_back(*t);
    }
    const std::string f(e.function);
    auto need_same = [&]() -> bool {
      if (same_units(args[0], args[1])) return true;
      diags_->error("unit-mismatch", e.range,
                    "the arguments of '" + f + "' must share a unit: '" + show(args[0]) + "' and '" +
                        show(args[1]) + "'");
      return false;
    };
    if (f == "abs") return args[0];
    if (f == "sign") return Typed{{}, args[0].shape};
    if (f == "sqrt") {
      auto half = [](const Monomial& x) { return Monomial{x.c.pow({1, 2}), x.k * Rational{1, 2}}; };
      if (args[0].mixed()) return each(args[0], half);
      return Typed{half(args[0].unit), args[0].shape};
    }
    if (f == "min" || f == "max") {
      if (!need_same()) return std::nullopt;
      return args[0];
    }
    if (f == "atan2") {
      if (!need_same()) return std::nullopt;
      return Typed{{}, {}};
    }
    if (f == "dot") {
      if (!(args[0].shape == args[1].shape) || args[0].shape.matrix) {
        diags_->error("shape-mismatch", e.range, "dot() takes two vectors of equal length");
        return std::nullopt;
      }
      // Each product a[k]*b[k] is a term of one sum: they must share a unit.
      auto product = [&](int k) {
        return Monomial{args[0].at(k).c * args[1].at(k).c, args[0].at(k).k + args[1].at(k).k};
      };
      for (int k = 1; k < args[0].shape.rows; ++k) {
        if (product(k) == product(0)) continue;
        diags_->error("unit-mismatch", e.range,
                      "the terms of dot() must share a unit, but a[" + std::to_string(k) + "]*b[" +
                          std::to_string(k) + "] is '" + show(product(k)) + "' and a[0]*b[0] is '" +
                          show(product(0)) + "'")
            .note("dot(a, b) adds the products a[k]*b[k] of all components");
        return std::nullopt;
      }
      return Typed{product(0), {}};
    }
    if (f == "norm" || f == "sum") {
      if (args[0].mixed()) {
        diags_->error("unit-mismatch", e.range,
                      "'" + f + "' of a vector whose components have different units (" + show(args[0]) +
                          ") has no unit")
            .note(f == "norm" ? "norm() adds the squares of all components; take it over components of one unit, "
                                "e.g. norm([v[0], v[1], v[2]])"
                              : "sum() adds all components; add components of one unit, e.g. v[0] + v[1] + v[2]");
        return std::nullopt;
      }
      return Typed{args[0].unit, {}};
    }
    // Transcendental functions take dimensionless arguments (radians are).
    if (!(args[0].unit == Monomial{}) || args[0].mixed()) {
      diags_->error("unit-mismatch", e.args[0].range,
                    "the argument of '" + f + "' must be dimensionless, not '" + show(args[0]) + "'");
      return std::nullopt;
    }
    return Typed{{}, args[0].shape};
  }

  static std::string show(const Monomial& m) {
    if (m.k.is_zero()) return m.c.str();
    std::string x = "unit of the port variable";
    return m.c.str() + "*(" + x + ")" + (m.k == Rational{1, 1} ? "" : "^" + std::to_string(m.k.num));
  }
  // A mixed vector shows its units per component: [N, N, J].
  static std::string show(const Typed& t) {
    if (!t.mixed()) return show(t.unit);
    std::string out = "[";
    for (const Monomial& m : t.parts) out += (out.size() > 1 ? ", " : "") + show(m);
    return out + "]";
  }
  // Equal units, component by component where a vector mixes them (a
  // scalar then matches only if every component has its unit).
  static bool same_units(const Typed& a, const Typed& b) {
    if (!a.mixed() && !b.mixed()) return a.unit == b.unit;
    if (!a.shape.scalar() && !b.shape.scalar() && !(a.shape == b.shape)) return false;
    for (int k = 0; k < std::max(a.shape.rows, b.shape.rows); ++k)
      if (!(a.at(k) == b.at(k))) return false;
    return true;
  }
  // A mixed vector with `f` applied to the unit of each component.
  template <class F>
  static Typed each(const Typed& t, F f) {
    std::vector<Monomial> parts;
    for (const Monomial& m : t.parts) parts.push_back(f(m));
    return Typed::vector(std::move(parts));
  }
  // Types `e` with diagnostics going to a scratch engine (a trial typing,
  // whose errors a later typing reports if they matter).
  std::optional<Typed> type_quietly(const Expr& e, int self) {
    DiagnosticEngine scratch(diags_->sources());
    DiagnosticEngine* saved = std::exchange(diags_, &scratch);
    auto t = type(e, self);
    diags_ = saved;
    return t;
  }

  // --- element constraints -------------------------------------------------------
  bool check_shape(const ir::Element& e, const Typed& t, const char* what) {
    Shape want = dim_shape(e.dim);
    if (t.shape == want) return true;
    diags_->error("shape-mismatch", e.law->range,
                 std::string(what) + " of '" + e.name + "' is " + t.shape.str() + ", but its port has dimension " +
                     std::to_string(e.dim))
        .note(e.name_range, "'" + e.name + "' declared here");
    return false;
  }

  // Fixes the effort unit of every component of `bond`; one conflict (the
  // first component) is reported, the other components are still fixed.
  void fix(int element, int bond, const std::vector<Unit>& effort, const std::string& why) {
    if (bond < 0) return;
    bool uniform = std::all_of(effort.begin(), effort.end(), [&](const Unit& u) { return u == effort[0]; });
    bool reported = false;
    for (int k = 0; k < dim(bond) && k < static_cast<int>(effort.size()); ++k) {
      const Unit& u = effort[static_cast<std::size_t>(k)];
      if (solver_.set(var(bond, k), u, element) || reported) continue;
      reported = true;
      conflict(element, bond, k, !uniform || mixed(bond), u, why);
    }
  }
  void fix(int element, int bond, const Unit& effort, const std::string& why) {
    if (bond >= 0) fix(element, bond, std::vector<Unit>(static_cast<std::size_t>(dim(bond)), effort), why);
  }

  void conflict(int element, int bond, int k, bool component, const Unit& effort, const std::string& why) {
    int origin = solver_.origin(var(bond, k));
    const ir::Element& e = el(element);
    // An element that fixes its units itself is wrong, if at all, as a whole:
    // its law (if any) was not typed.
    const bool at_law = e.law_range.valid() && !any_pinned(e);
    auto d = diags_->error("unit-mismatch", at_law ? e.law_range : e.name_range,
                          "'" + e.name + "' needs effort unit '" + effort.str() + "' on " +
                              bond_ref(bond, k, component) + " (" + why + "), but it is '" + unit_str(bond, k) + "'");
    if (origin >= 0 && origin != element)
      d.note(el(origin).name_range, "'" + el(origin).name + "' fixes it");
    d.note("effort times flow must be power (W) on every bond; check the units of both elements");
  }

  // Relates every component of `bond` to its component 0: one unit for all
  // (a resistor law, a matrix modulus). False after reporting a conflict.
  bool tie(int element, int bond, const std::string& who, const std::string& why) {
    for (int k = 1; k < dim(bond); ++k) {
      if (solver_.relate(var(bond, k), var(bond, 0), Unit{}, 1, element)) continue;
      const ir::Element& e = el(element);
      auto d = diags_->error("unit-mismatch", e.law_range.valid() ? e.law_range : e.name_range,
                            who + " needs one effort unit on all components of bond '" + bond_at(bond).name +
                                "', but component " + std::to_string(k) + " is '" + unit_str(bond, k) +
                                "' and component 0 is '" + unit_str(bond, 0) + "'");
      const int ok = solver_.origin(var(bond, k)), o0 = solver_.origin(var(bond, 0));
      if (ok >= 0 && ok == o0 && ok != element)
        d.note(el(ok).name_range, "'" + el(ok).name + "' fixes the units of components " + std::to_string(k) +
                                      " and 0 of bond '" + bond_at(bond).name + "'");
      else
        for (int c : {k, 0}) {
          int origin = solver_.origin(var(bond, c));
          if (origin >= 0 && origin != element)
            d.note(el(origin).name_range, "'" + el(origin).name + "' fixes the unit of " + bond_ref(bond, c, true));
        }
      d.note(why);
      return false;
    }
    return true;
  }

  // Units an element fixes itself (Element::port_effort_units): its bonds
  // are pinned to them, and its law is not typed for those ports.
  void pin(int index) {
    const ir::Element& e = el(index);
    for (std::size_t p = 0; p < e.bonds.size(); ++p) {
      if (!pinned(e, p) || e.bonds[p] < 0) continue;
      const std::vector<Unit>& units = e.port_effort_units[p];
      int bond = e.bonds[p];
      std::string port = ir::is_two_port(e.kind) ? "port p" + std::to_string(p + 1) : "its port";
      if (static_cast<int>(units.size()) != dim(bond)) {
        diags_->error("dimension-mismatch", bond_at(bond).range,
                     "'" + e.name + "' fixes " + std::to_string(units.size()) + " effort units on " + port +
                         ", but this bond has dimension " + std::to_string(dim(bond)))
            .note(e.name_range, "'" + e.name + "' declared here");
        continue;
      }
      fix(index, bond, units, "the unit it fixes on " + port);
    }
  }

  // The fields of a controller element have fixed units: a stiffness, an
  // equilibrium, a damping ratio, a bound on the task inertia.
  void check_controller_fields(int index) {
    const ir::Element& e = el(index);
    const Unit m = Unit::base(Unit::kMetre), kg = Unit::base(Unit::kKilogram);
    static const std::map<std::string, std::string> names = {
        {"K_p", "N/m"}, {"K_eps", "N*m"}, {"position", "m"}, {"orientation", "rad"},
        {"zeta_p", "1"}, {"zeta_eps", "1"}, {"max_mass", "kg"}, {"max_inertia", "kg*m^2"},
        {"mass_ratio", "1"}, {"robot_mass", "kg"}, {"eccentricity", "1"}, {"beta_ns", "N*m*s"},
        {"L_max", "J"}, {"Omega", "1"}, {"K_star", "N*m"}, {"rho_max", "1"}, {"task_mass", "kg"},
        {"task_inertia", "kg*m^2"}};
    const std::map<std::string, Unit> want = {
        {"K_p", Unit::joule() / (m * m)}, {"K_eps", Unit::joule()}, {"position", m}, {"orientation", Unit{}},
        {"zeta_p", Unit{}}, {"zeta_eps", Unit{}}, {"max_mass", kg}, {"max_inertia", kg * m * m},
        {"mass_ratio", Unit{}}, {"robot_mass", kg}, {"eccentricity", Unit{}},
        {"beta_ns", Unit::joule() * Unit::base(Unit::kSecond)}, {"L_max", Unit::joule()}, {"Omega", Unit{}},
        {"K_star", Unit::joule()}, {"rho_max", Unit{}}, {"task_mass", kg}, {"task_inertia", kg * m * m}};
    if (e.controller == ir::ControllerKind::kJointSpring) return check_joint_spring_fields(index);
    for (const auto& [name, expr] : e.controller_fields) {
      auto w = want.find(name);
      if (w == want.end()) continue;
      auto t = type(expr, index);
      if (!t) continue;
      for (int k = 0; k < std::max(t->shape.rows, 1); ++k) {
        // A plain number is read in the field's unit (SI), as q0's are.
        const Expr& part = expr.kind == Expr::Kind::kList ? expr.args[static_cast<std::size_t>(k)] : expr;
        if (numbers_only(part) || (t->at(k).c == w->second && t->at(k).k.is_zero())) continue;
        diags_->error("unit-mismatch", expr.range,
                      "'" + name + "' of '" + e.name + "' has unit '" + show(t->at(k)) + "', not '" +
                          names.at(name) + "'")
            .note(e.name_range, "'" + e.name + "' declared here");
        break;
      }
    }
  }

  // A JointSpring's K and q_rest per joint: with the joint's torque unit E
  // (N*m or N), K is in E^2/J (N*m/rad, N/m) and q_rest in J/E (rad, m).
  void check_joint_spring_fields(int index) {
    const ir::Element& e = el(index);
    if (e.port_effort_units.empty()) return;  // unbound, reported by elaboration
    const std::vector<Unit>& torque = e.port_effort_units[0];
    for (const auto& [name, expr] : e.controller_fields) {
      auto t = type(expr, index);
      if (!t) continue;
      for (std::size_t k = 0; k < torque.size(); ++k) {
        const bool list = expr.kind == Expr::Kind::kList;
        if (list && k >= expr.args.size()) break;
        const Expr& part = list ? expr.args[k] : expr;
        const Unit want = name == "K" ? torque[k] * torque[k] / Unit::joule() : Unit::joule() / torque[k];
        const Monomial& got = t->at(list ? static_cast<int>(k) : 0);
        if (numbers_only(part) || (got.c == want && got.k.is_zero())) continue;
        diags_->error("unit-mismatch", part.range,
                      "'" + name + "' of '" + e.name + "' has unit '" + show(got) + "' for joint " + std::to_string(k) +
                          ", not '" + want.str() + "'")
            .note(e.name_range, "'" + e.name + "' declared here");
        break;
      }
    }
  }

  static bool numbers_only(const Expr& e) {
    if (e.kind == Expr::Kind::kNumber) return true;
    if (e.kind == Expr::Kind::kParam || e.kind == Expr::Kind::kInput || e.kind == Expr::Kind::kTime ||
        e.kind == Expr::Kind::kState || e.args.empty())
      return false;
    return std::all_of(e.args.begin(), e.args.end(), [](const Expr& a) { return numbers_only(a); });
  }

  void constrain(int index) {
    ir::Element& e = el(index);
    int bond = e.bonds.empty() ? -1 : e.bonds[0];
    // An element that fixes its port units itself was pinned (pin()); its
    // law, if any, is not typed: for a two-port the modulus concerns both
    // ports, so one pinned port is enough.
    if (!ir::is_junction(e.kind) && (ir::is_two_port(e.kind) ? any_pinned(e) : pinned(e, 0))) return;
    switch (e.kind) {
      case ElementKind::kC:
      case ElementKind::kI: {
        if (!e.state || !e.law) return;
        auto t = type(*e.law, index);
        if (!t) return;
        if (!t->shape.scalar()) {
          diags_->error("shape-mismatch", e.law->range, "the energy H of '" + e.name + "' must be a scalar, not " +
                                                            t->shape.str())
              .note("for a vector state x write, e.g., 0.5*k*dot(x, x)");
          return;
        }
        if (!(t->unit.c == Unit::joule())) {
          diags_->error("unit-mismatch", e.law->range,
                       "the energy H of '" + e.name + "' has unit '" + t->unit.c.str() + "', not 'J'")
              .note(e.state->range, "its state '" + e.state->name + "' has unit '" + e.state->unit.str() + "'");
          return;
        }
        // C: e = dH/dq; I: f = dH/dp, so e = dp/dt.
        Unit effort = e.kind == ElementKind::kC ? Unit::joule() / e.state->unit : e.state->unit / Unit::second();
        fix(index, bond, effort,
            e.kind == ElementKind::kC ? "dH/d" + e.state->name : "d" + e.state->name + "/dt");
        return;
      }
      case ElementKind::kSe:
      case ElementKind::kSf: {
        if (!e.law) return;
        // A source of exactly 0 (a wall, a short, ground) is zero in any unit,
        // on every component of its multibond.
        if (e.law->kind == Expr::Kind::kNumber && e.law->number == 0.0) return;
        auto t = type(*e.law, index);
        if (!t || !check_shape(e, *t, "the source")) return;
        // A list law (a wrench [fx, fy, fz, mx, my, mz]) fixes the bond per component.
        std::vector<Unit> effort;
        for (int k = 0; k < std::max(t->shape.rows, 1); ++k)
          effort.push_back(e.kind == ElementKind::kSe ? t->at(k).c : Unit::watt() / t->at(k).c);
        fix(index, bond, effort, e.kind == ElementKind::kSe ? "its effort law" : "W divided by its flow law");
        return;
      }
      case ElementKind::kR:
        if (!e.law || bond < 0) return;
        // A law whose components have different units (a Cartesian damper
        // [bt*f[0], bt*f[1], bt*f[2], br*f[3], br*f[4], br*f[5]]) relates the
        // bond component by component. Any other has one unit for all
        // entries, so the components of its multibond share it.
        if (mixed_law(index)) {
          resistors_.push_back({index, true});
          return;
        }
        if (tie(index, bond, "resistor '" + e.name + "'",
                "the entries of a vector or matrix share one unit, so the components of a resistor's multibond do"))
          resistors_.push_back({index, false});
        return;
      case ElementKind::kTF:
      case ElementKind::kGY:
      case ElementKind::kMTF:
      case ElementKind::kMGY: {
        if (!e.law || e.bonds.size() < 2 || e.bonds[0] < 0 || e.bonds[1] < 0) return;
        auto t = type(*e.law, index);
        if (!t) return;
        if (t->shape.scalar() == false && !t->shape.matrix) {
          diags_->error("shape-mismatch", e.law->range, "the modulus of '" + e.name + "' is " + t->shape.str() +
                                                           "; it must be a scalar or a matrix");
          return;
        }
        relate_ports(index, *t);
        return;
      }
      case ElementKind::kZero:
      case ElementKind::kOne:
        // A 0-junction shares the effort, a 1-junction the flow; with E*F = W
        // both share the effort unit, component by component.
        for (std::size_t k = 1; k < e.bonds.size(); ++k) {
          const int a = e.bonds[k], b = e.bonds[0];
          bool reported = false;
          for (int c = 0; c < std::min(dim(a), dim(b)); ++c) {
            if (solver_.relate(var(a, c), var(b, c), Unit{}, 1, index) || reported) continue;
            reported = true;
            const bool component = mixed(a) || mixed(b);
            auto d = diags_->error("unit-mismatch", bond_at(a).range,
                                  "bonds on junction '" + e.name + "' carry different units" +
                                      (component ? " in component " + std::to_string(c) : std::string()) + ": '" +
                                      solver_.value(var(a, c)).value_or(Unit{}).str() + "' and '" +
                                      solver_.value(var(b, c)).value_or(Unit{}).str() + "'");
            d.note(e.name_range, std::string("a ") + ir::kind_name(e.kind) + "-junction shares " +
                                     (e.kind == ElementKind::kZero ? "the effort" : "the flow") + " of all its bonds");
            for (int x : {a, b}) {
              int origin = solver_.origin(var(x, c));
              if (origin >= 0)
                d.note(el(origin).name_range,
                       "'" + el(origin).name + "' fixes the units of " + bond_ref(x, c, component));
            }
          }
        }
        return;
      case ElementKind::kPort: return;
    }
  }

  // TF: e1 = r e2 (E1 = [r] E2); GY: e1 = r f2 (E1 E2 = [r] W). A scalar
  // modulus relates the ports component by component. A matrix modulus
  // (one unit for all entries) makes every component of p1 depend on every
  // component of p2: both ports then carry one unit each, related once, so
  // the relations stay linear in the dimensions (which may differ).
  void relate_ports(int index, const Typed& t) {
    const ir::Element& e = el(index);
    const int p1 = e.bonds[0], p2 = e.bonds[1];
    const bool gy = ir::is_gyrator(e.kind);
    const Unit c = gy ? t.unit.c * Unit::watt() : t.unit.c;
    const int s = gy ? -1 : 1;
    int n = std::min(dim(p1), dim(p2));
    if (t.shape.matrix) {
      matrix_moduli_.push_back(index);  // tie_matrix_ports(), after the pins
      n = 1;
    }
    for (int k = 0; k < n; ++k) {
      if (solver_.relate(var(p1, k), var(p2, k), c, s, index)) continue;
      const bool component = mixed(p1) || mixed(p2);
      diags_->error("unit-mismatch", e.law->range,
                   "the modulus of '" + e.name + "' (unit '" + t.unit.c.str() + "') contradicts the units of " +
                       (component ? "component " + std::to_string(k) + " of " : std::string()) +
                       "the bonds on its two ports")
          .note(bond_at(p1).range, "port p1")
          .note(bond_at(p2).range, "port p2");
      return;
    }
  }

  // The components of each port of a matrix-modulus two-port share one unit
  // (relate_ports() related component 0 of p1 to component 0 of p2). Tied
  // after the pins, so that a pinned mixed bond on such a two-port is
  // reported at its modulus, the law more likely wrong.
  void tie_matrix_ports() {
    const std::string why = "a matrix modulus has one unit for all entries and relates every component of one "
                            "port to every component of the other";
    for (int index : matrix_moduli_)
      for (int bond : el(index).bonds) tie(index, bond, "the modulus of '" + el(index).name + "'", why);
  }

  // Resistor laws come last. Where other elements fixed the bond's units,
  // the law is typed with them and must map the input unit to the output
  // unit (so e = Fc*tanh(f/v0) works). Elsewhere the law itself fixes them:
  // typed with an unknown input unit X it has unit c X^k, and E F = W gives
  // E^(k+1) = c W^k for e = phi(f), or E^(k+1) = W/c for f = psi(e). One
  // pass suffices: a law that fixes a bond's units fixes them for every
  // resistor on the same junction class before that one is reached. The
  // components of a resistor's bond are tied (constrain()), so component 0
  // stands for all of them, unless the law is component-wise
  // (solve_componentwise()).
  void solve_resistors() {
    for (auto [index, componentwise] : resistors_) {
      if (componentwise) {
        solve_componentwise(index);
        continue;
      }
      const ir::Element& e = el(index);
      const int bond = e.bonds[0];
      const bool effort_law = e.law_kind == ir::LawKind::kEffort;
      std::optional<Unit> known = solver_.value(var(bond, 0));
      if (known) port_units_ = {effort_law ? Unit::watt() / *known : *known};
      auto t = type(*e.law, index);
      port_units_.clear();
      if (!t || !check_shape(e, *t, "the law")) continue;
      if (known) {
        Unit input = effort_law ? Unit::watt() / *known : *known;
        Unit output = effort_law ? *known : Unit::watt() / *known;
        if (t->unit.c == output) continue;
        auto d = diags_->error("unit-mismatch", e.law->range,
                              "the law of resistor '" + e.name + "' gives '" + t->unit.c.str() + "' for " +
                                  (effort_law ? "its effort" : "its flow") + ", but the bond carries '" +
                                  output.str() + "'");
        int origin = solver_.origin(var(bond, 0));
        if (origin >= 0) d.note(el(origin).name_range, "'" + el(origin).name + "' fixes the bond's units");
        d.note(std::string("a resistor law must map the bond's ") + (effort_law ? "flow" : "effort") + " unit '" +
               input.str() + "' to its " + (effort_law ? "effort" : "flow") + " unit");
        continue;
      }
      Rational k1 = t->unit.k + Rational{1, 1};
      if (k1.is_zero()) continue;  // e = c/f: the law fixes no unit
      solver_.set(var(bond, 0), law_solution(t->unit, effort_law), index);
    }
  }

  // The effort unit a law of unit c X^k fixes (k != -1), X its input unit:
  // E^(k+1) = c W^k for e = phi(f), E^(k+1) = W/c for f = psi(e).
  static Unit law_solution(const Monomial& m, bool effort_law) {
    Unit rhs = effort_law ? m.c * Unit::watt().pow(m.k) : Unit::watt() / m.c;
    return rhs.pow(Rational{1, 1} / (m.k + Rational{1, 1}));
  }

  // The effort units of all components of `bond`, or none while one is unknown.
  std::vector<Unit> known_units(int bond) {
    std::vector<Unit> units;
    for (int k = 0; k < dim(bond); ++k) {
      auto u = solver_.value(var(bond, k));
      if (!u) return {};
      units.push_back(*u);
    }
    return units;
  }
  // The units of a resistor's port variable (its input) from its bond's.
  static std::vector<Unit> inputs(std::vector<Unit> effort, bool effort_law) {
    if (effort_law)
      for (Unit& u : effort) u = Unit::watt() / u;
    return effort;
  }

  // Whether a resistor law gives its components different units: typed
  // with the unknown port unit X (so e = b * f is uniform even on a mixed
  // bond), or, where that fails (f inside tanh), with the bond's units if
  // they are known. A trial: errors are reported when the law is solved.
  bool mixed_law(int index) {
    const ir::Element& e = el(index);
    auto t = type_quietly(*e.law, index);
    if (!t) {
      std::vector<Unit> known = known_units(e.bonds[0]);
      if (known.empty()) return false;
      port_units_ = inputs(std::move(known), e.law_kind == ir::LawKind::kEffort);
      t = type_quietly(*e.law, index);
      port_units_.clear();
    }
    return t && t->mixed();
  }

  // A component-wise resistor law. Components that nothing else fixed are
  // fixed by the law typed with the unknown X, component k's unit being
  // that of component k's port variable (as for a uniform law). Then, with
  // every component known, the law is typed with the bond's units and must
  // map each component's input unit to its output unit (this also catches
  // a component k that reads another component of the port variable).
  void solve_componentwise(int index) {
    const ir::Element& e = el(index);
    const int bond = e.bonds[0];
    const bool effort_law = e.law_kind == ir::LawKind::kEffort;
    if (known_units(bond).empty()) {
      auto t = type_quietly(*e.law, index);
      if (t && t->shape == dim_shape(e.dim))
        for (int k = 0; k < dim(bond); ++k) {
          const Monomial& m = t->at(k);
          if (solver_.value(var(bond, k)) || (m.k + Rational{1, 1}).is_zero()) continue;
          solver_.set(var(bond, k), law_solution(m, effort_law), index);
        }
    }
    std::vector<Unit> known = known_units(bond);
    if (known.empty()) {  // a component the law fixes no unit for (e = c/f): report errors only
      if (auto t = type(*e.law, index)) check_shape(e, *t, "the law");
      return;
    }
    port_units_ = inputs(known, effort_law);
    auto t = type(*e.law, index);
    port_units_.clear();
    if (!t || !check_shape(e, *t, "the law")) return;
    for (int k = 0; k < dim(bond); ++k) {
      const Unit& output = effort_law ? known[static_cast<std::size_t>(k)] : Unit::watt() / known[static_cast<std::size_t>(k)];
      if (t->at(k).c == output && t->at(k).k.is_zero()) continue;
      const Unit input = Unit::watt() / output;
      const std::string what = effort_law ? "effort" : "flow";
      auto d = diags_->error("unit-mismatch", e.law->range,
                             "the law of resistor '" + e.name + "' gives '" + show(t->at(k)) + "' for component " +
                                 std::to_string(k) + " of its " + what + ", but " + bond_ref(bond, k, true) +
                                 " carries '" + output.str() + "'");
      int origin = solver_.origin(var(bond, k));
      if (origin >= 0 && origin != index)
        d.note(el(origin).name_range, "'" + el(origin).name + "' fixes the units of " + bond_ref(bond, k, true));
      d.note("a resistor law must map the bond's " + std::string(effort_law ? "flow" : "effort") + " unit to its " +
             what + " unit component by component: here '" + input.str() +
             "' to '" + output.str() + "'");
      return;
    }
  }

  ir::Graph& g_;
  DiagnosticEngine* diags_;             // swapped for a scratch engine while typing quietly
  std::vector<int> offset_;              // first variable of each bond, then the number of variables
  UnitSolver solver_;
  struct Resistor {
    int element;
    bool componentwise;  // its law gives its components different units
  };
  std::vector<Resistor> resistors_;      // R elements, in declaration order
  std::vector<int> matrix_moduli_;       // two-ports with a matrix modulus, in declaration order
  std::vector<Unit> port_units_;         // the port variable's units while typing a law on a known bond:
                                         // one for all components, or one per component
};

}  // namespace

void check_units(ir::Graph& graph, DiagnosticEngine& diags) { UnitChecker(graph, diags).run(); }

}  // namespace bondc
