#include "property/random_graph.h"

#include <random>
#include <vector>

namespace bondc::testing {
namespace {

// Everything is mechanical (effort N, flow m/s): TF moduli are dimensionless
// and GY moduli in N*s/m, so that every junction carries the same units.

enum class Kind { kZero, kOne };

// The kinds of piece; a planted kind maps to one of them.
enum class Law {
  kResistor,            // e = K f
  kConductance,         // f = e / K
  kTanhResistor,        // e = K f + Fc tanh(f / v0)
  kCubicResistor,       // e = K f^3
  kCoulombResistor,     // e = K f + Fc sign(f)
  kPendulumSpring,      // H = K x^2 / 2 + G (1 - cos(x / l)), not convex but >= 0
  kRootSpring,          // H = K l sqrt(x^2 + l^2) >= K l^2
  kSpring,              // H = K x^2 / 2
  kHardSpring,          // H = K x^2 / 2 + k3 x^4 / 4
  kMass,                // H = p^2 / (2 K)
  kSofteningResistor,   // e = K f - c3 f^3                    (active)
  kInputResistor,       // e = K u f                           (active)
  kSofteningSpring,     // H = K x^2 / 2 - k3 x^4 / 4           (active)
  kLinearPotential,     // H = K x                             (active)
  kModulatedSpring,     // H = K (2 + sin(w t)) x^2 / 2         (active)
};

const char* unit_of(Law law) {
  switch (law) {
    case Law::kResistor:
    case Law::kConductance:
    case Law::kTanhResistor:
    case Law::kCoulombResistor:
    case Law::kSofteningResistor:
    case Law::kInputResistor: return "N*s/m";
    case Law::kCubicResistor: return "N*s^3/m^3";
    case Law::kSpring:
    case Law::kHardSpring:
    case Law::kPendulumSpring:
    case Law::kRootSpring:
    case Law::kSofteningSpring:
    case Law::kModulatedSpring: return "N/m";
    case Law::kLinearPotential: return "N";
    case Law::kMass: return "kg";
  }
  return "1";
}

bool is_spring(Law law) {
  return law == Law::kSpring || law == Law::kHardSpring || law == Law::kPendulumSpring || law == Law::kRootSpring ||
         law == Law::kSofteningSpring ||
         law == Law::kLinearPotential || law == Law::kModulatedSpring;
}

struct Rng {
  std::mt19937_64 g;
  int below(int n) { return static_cast<int>(g() % static_cast<std::uint64_t>(n)); }
  bool chance(int percent) { return below(100) < percent; }
  template <class T>
  T pick(std::initializer_list<T> v) {
    return *(v.begin() + below(static_cast<int>(v.size())));
  }
};

// The lines of one model.
struct Scope {
  std::vector<std::string> params, inputs, members, bonds;
  std::string text(const std::string& name) const {
    std::string s = "model " + name + " {\n";
    for (const auto* group : {&params, &inputs, &members, &bonds})
      for (const std::string& line : *group) s += "  " + line + "\n";
    return s + "}\n";
  }
};

class Generator {
 public:
  explicit Generator(std::uint64_t seed) { rng_.g.seed(seed); }

  RandomGraph run() {
    RandomGraph out;
    out.planted = rng_.chance(50) ? static_cast<Planted>(1 + rng_.below(8)) : Planted::kNone;
    int junctions = 2 + rng_.below(3);
    kinds_.push_back(rng_.chance(50) ? Kind::kZero : Kind::kOne);
    for (int j = 0; j < junctions; ++j) {
      std::string name = "j" + std::to_string(j);
      if (j > 0) connect(j);
      top_.members.push_back(std::string(kinds_[std::size_t(j)] == Kind::kZero ? "0 " : "1 ") + name + ";");
      // Its own storage fixes its causality: a spring on a 0-junction, a mass on a 1-junction.
      Law natural = kinds_[std::size_t(j)] == Kind::kZero ? Law::kSpring : Law::kMass;
      if (j == 0) {
        Piece own = inline_piece(natural, false);
        first_inline_ = own.endpoint;
        place(name, own);
      } else {
        place(name, piece(natural, false, passive_disguise()));
      }
      for (int extra = rng_.below(3); extra > 0; --extra) {
        std::vector<Law> fits = {Law::kResistor, Law::kConductance, Law::kTanhResistor, Law::kCubicResistor,
                                 Law::kCoulombResistor};
        if (kinds_[std::size_t(j)] == Kind::kOne)
          fits.insert(fits.end(), {Law::kSpring, Law::kHardSpring, Law::kPendulumSpring, Law::kRootSpring});
        if (kinds_[std::size_t(j)] == Kind::kZero) fits.push_back(Law::kMass);
        place(name, piece(fits[std::size_t(rng_.below(int(fits.size())))], false, passive_disguise()));
      }
      if (rng_.chance(40)) source(j);
    }
    if (out.planted != Planted::kNone) out.disguise = plant(out.planted);
    for (std::size_t k = 0; k < library_.size(); ++k) out.text += library_[k];
    out.text += top_.text("Top");
    return out;
  }

 private:
  struct Piece {
    std::string endpoint;  // where the junction's bond ends
  };

  std::string fresh(const std::string& base) { return base + std::to_string(next_++); }

  void param(Scope& s, const std::string& name, const std::string& unit, const std::string& spec) {
    s.params.push_back("param " + name + ": " + unit + " = " + spec + ";");
  }

  // A coefficient that keeps its law dissipative / bounded below, or one
  // that does not somewhere in its declared range (or at its value).
  std::string spec(Law law, bool active) {
    if (active) return rng_.pick({"-2", "1 in [-1, 2]", "3 in [-0.5, 5]"});
    if (law == Law::kConductance || law == Law::kMass) return rng_.pick({"2", "1 in [0.5, 5]"});
    return rng_.pick({"2", "1 in [0.5, 5]", "1 in [0, inf]"});
  }

  // A submodel's own declaration of a coefficient that the instance
  // overrides. The override is checked against its range, and the verifier
  // keeps that range (an override does not narrow it): a passive piece's
  // range holds only dissipative values.
  std::string inner_spec(Law law, bool active) {
    if (active) return rng_.pick({"1", "1 in [-5, 5]"});
    if (law == Law::kConductance || law == Law::kMass) return rng_.pick({"1", "1 in [0.1, 10]"});
    return rng_.pick({"1", "1 in [0, 10]"});
  }

  // The element of `law` named `el` with key coefficient `key`, its other
  // parameters declared in `s`.
  std::string element(Scope& s, Law law, const std::string& el, const std::string& key) {
    switch (law) {
      case Law::kResistor: return "R " + el + " { e = " + key + " * f; }";
      case Law::kConductance: return "R " + el + " { f = e / " + key + "; }";
      case Law::kTanhResistor:
        param(s, el + "_Fc", "N", "1 in [0, 10]");
        param(s, el + "_v0", "m/s", "0.1 in [0.01, 1]");
        return "R " + el + " { e = " + key + " * f + " + el + "_Fc * tanh(f / " + el + "_v0); }";
      case Law::kCubicResistor: return "R " + el + " { e = " + key + " * f^3; }";
      case Law::kCoulombResistor:
        param(s, el + "_Fc", "N", "1 in [0, 10]");
        return "R " + el + " { e = " + key + " * f + " + el + "_Fc * sign(f); }";
      case Law::kPendulumSpring:
        param(s, el + "_G", "J", "1 in [0, 10]");
        param(s, el + "_l", "m", "0.5 in [0.1, 1]");
        return "C " + el + " { state x: m; H = " + key + " * x^2 / 2 + " + el + "_G * (1 - cos(x / " + el +
               "_l)); }";
      case Law::kRootSpring:
        param(s, el + "_l", "m", "0.5 in [0.1, 1]");
        return "C " + el + " { state x: m; H = " + key + " * " + el + "_l * sqrt(x^2 + " + el + "_l^2); }";
      case Law::kSofteningResistor:
        param(s, el + "_c3", "N*s^3/m^3", "1 in [0.1, 10]");
        return "R " + el + " { e = " + key + " * f - " + el + "_c3 * f^3; }";
      case Law::kInputResistor:
        s.inputs.push_back("input " + el + "_u: 1;");
        return "R " + el + " { e = " + key + " * " + el + "_u * f; }";
      case Law::kSpring: return "C " + el + " { state x: m; H = " + key + " * x^2 / 2; }";
      case Law::kHardSpring:
        param(s, el + "_k3", "N/m^3", "10 in [0, 100]");
        return "C " + el + " { state x: m; H = " + key + " * x^2 / 2 + " + el + "_k3 * x^4 / 4; }";
      case Law::kSofteningSpring:
        param(s, el + "_k3", "N/m^3", "10 in [0.1, 100]");
        return "C " + el + " { state x: m; H = " + key + " * x^2 / 2 - " + el + "_k3 * x^4 / 4; }";
      case Law::kLinearPotential: return "C " + el + " { state x: m; H = " + key + " * x; }";
      case Law::kModulatedSpring:
        param(s, el + "_w", "1/s", "1");
        return "C " + el + " { state x: m; H = " + key + " * (2 + sin(" + el + "_w * t)) * x^2 / 2; }";
      case Law::kMass: return "I " + el + " { state p: N*s; H = p^2 / (2 * " + key + "); }";
    }
    return "";
  }

  Disguise passive_disguise() {
    return rng_.pick({Disguise::kInline, Disguise::kParamExpression, Disguise::kSubmodel, Disguise::kOverride,
                      Disguise::kOverrideRange, Disguise::kNested, Disguise::kBehindTransformer});
  }

  Piece inline_piece(Law law, bool active) {
    std::string el = fresh(is_spring(law) ? "c" : law == Law::kMass ? "m" : "r");
    std::string key = el + "_k";
    param(top_, key, unit_of(law), spec(law, active));
    top_.members.push_back(element(top_, law, el, key));
    return {el};
  }

  // A one-port submodel holding `law`, its key coefficient declared there as
  // `key_decl` (spec after '='); returns the model's name.
  std::string submodel(Law law, const std::string& key_spec) {
    std::string model = fresh("W");
    Scope s;
    param(s, "K", unit_of(law), key_spec);
    s.members.push_back("port a;");
    s.members.push_back(element(s, law, "el", "K"));
    s.bonds.push_back("bond a -> el;");
    library_.push_back(s.text(model));
    return model;
  }

  // An instance of `model` in the top model, with its overrides.
  Piece instance(const std::string& model, const std::string& overrides) {
    std::string inst = fresh("w");
    top_.members.push_back(model + " " + inst + (overrides.empty() ? ";" : " { " + overrides + " }"));
    return {inst + ".a"};
  }

  // An outer parameter for an override: fixed or with a range.
  std::string outer(Law law, bool active, bool ranged) {
    std::string name = fresh("o");
    std::string value = active ? (ranged ? rng_.pick({"1 in [-1, 2]", "3 in [-0.5, 5]"}) : std::string("-2"))
                               : (ranged ? (law == Law::kConductance || law == Law::kMass ? "1 in [0.5, 2]"
                                                                                           : "1 in [0, 2]")
                                         : std::string("2"));
    param(top_, name, unit_of(law), value);
    return name;
  }

  // `law` (active through its coefficient when `active`), disguised.
  Piece piece(Law law, bool active, Disguise d) {
    switch (d) {
      case Disguise::kInline: return inline_piece(law, active);
      case Disguise::kParamExpression: {
        std::string el = fresh("x"), a = el + "_a", b = el + "_b", key = el + "_k";
        const char* unit = unit_of(law);
        param(top_, a, unit, "3 in [1, 5]");
        param(top_, b, unit, "4");
        if (active)
          param(top_, key, unit, rng_.chance(50) ? a + " - " + b : "1 in [" + a + " - " + b + ", 2]");
        else
          param(top_, key, unit,
                rng_.chance(50) ? a + " + " + b : "5 in [" + b + " - " + a + ", " + a + " + " + b + "]");
        top_.members.push_back(element(top_, law, el, key));
        return {el};
      }
      case Disguise::kSubmodel: return instance(submodel(law, spec(law, active)), "");
      case Disguise::kOverride: {
        std::string model = submodel(law, inner_spec(law, active));
        std::string value = rng_.chance(50) ? std::string(active ? "-2" : "2") : outer(law, active, false);
        return instance(model, "K = " + value + ";");
      }
      case Disguise::kOverrideRange: {
        std::string model = submodel(law, inner_spec(law, active));
        return instance(model, "K = " + outer(law, active, true) + ";");
      }
      case Disguise::kNested: {
        std::string inner = submodel(law, "1");
        std::string model = fresh("N");
        Scope s;
        param(s, "Ko", unit_of(law), active ? "-2" : "2");
        s.members.push_back("port a;");
        s.members.push_back(inner + " v { K = Ko; }");
        s.bonds.push_back("bond a -> v.a;");
        library_.push_back(s.text(model));
        return instance(model, rng_.chance(50) ? "" : "Ko = " + outer(law, active, false) + ";");
      }
      case Disguise::kBehindTransformer: {
        // A TF keeps the causality the element needs; a GY swaps effort and
        // flow, which only a resistor does not mind.
        bool gyrator = !is_spring(law) && law != Law::kMass && rng_.chance(50);
        std::string two = fresh(gyrator ? "g" : "t"), node = fresh("n");
        if (gyrator) {
          param(top_, two + "_r", "N*s/m", "1 in [0.5, 2]");
          top_.members.push_back("GY " + two + " { r = " + two + "_r; }");
        } else {
          param(top_, two + "_r", "1", "2 in [0.5, 3]");
          top_.members.push_back("TF " + two + " { r = " + two + "_r; }");
        }
        top_.members.push_back("1 " + node + ";");
        Piece p = inline_piece(law, active);
        top_.bonds.push_back("bond " + two + " -> " + node + ";");
        top_.bonds.push_back("bond " + node + " -> " + p.endpoint + ";");
        return {two};
      }
    }
    return {};
  }

  void place(const std::string& junction, const Piece& p) {
    top_.bonds.push_back("bond " + junction + " -> " + p.endpoint + ";");
  }

  // Junction j joins an earlier one: directly or through a TF or an MTF
  // (the other junction kind) or a GY (the same kind).
  void connect(int j) {
    int parent = rng_.below(j);
    Kind pk = kinds_[std::size_t(parent)];
    int how = rng_.below(j == 1 ? 3 : 4);  // the first one differs from j0, so both kinds exist
    kinds_.push_back(how == 3 ? pk : (pk == Kind::kZero ? Kind::kOne : Kind::kZero));
    std::string a = "j" + std::to_string(parent), b = "j" + std::to_string(j);
    if (rng_.chance(50)) std::swap(a, b);
    if (how == 0) {
      top_.bonds.push_back("bond " + a + " -> " + b + ";");
      return;
    }
    std::string two = fresh("t");
    if (how == 1) {
      param(top_, two + "_r", "1", "2 in [0.5, 3]");
      top_.members.push_back("TF " + two + " { r = " + two + "_r; }");
    } else if (how == 2) {
      if (rng_.chance(50)) {
        param(top_, two + "_r", "1", "2 in [0.5, 3]");
        param(top_, two + "_w", "1/s", "1");
        top_.members.push_back("MTF " + two + " { r = " + two + "_r * (2 + sin(" + two + "_w * t)); }");
      } else {
        top_.inputs.push_back("input " + two + "_a: 1;");
        top_.members.push_back("MTF " + two + " { r = " + two + "_a; }");
      }
    } else {
      param(top_, two + "_r", "N*s/m", "1 in [0.5, 2]");
      top_.members.push_back("GY " + two + " { r = " + two + "_r; }");
    }
    top_.bonds.push_back("bond " + a + " -> " + two + " -> " + b + ";");
  }

  // An environment's source on junction j: an effort on a 1-junction, a
  // flow on a 0-junction (never a second effort on a 0-junction).
  void source(int j) {
    std::string s = fresh("s"), u = s + "_u";
    bool effort = kinds_[std::size_t(j)] == Kind::kOne;
    top_.inputs.push_back("input " + u + (effort ? ": N;" : ": m/s;"));
    top_.members.push_back((effort ? "Se " : "Sf ") + s + (effort ? " { e = " : " { f = ") + u + "; }");
    top_.bonds.push_back("bond " + s + " -> j" + std::to_string(j) + ";");
  }

  // The first junction of kind k.
  std::string junction_of(Kind k) const {
    for (std::size_t j = 0; j < kinds_.size(); ++j)
      if (kinds_[j] == k) return "j" + std::to_string(j);
    return "j0";
  }

  Disguise plant(Planted planted) {
    Disguise d = rng_.pick({Disguise::kInline, Disguise::kParamExpression, Disguise::kSubmodel, Disguise::kOverride,
                            Disguise::kOverrideRange, Disguise::kNested, Disguise::kBehindTransformer});
    // Where the active piece goes, and whether it is active by its
    // coefficient (which the disguise then hides) or by its law.
    Law law = Law::kResistor;
    bool by_coefficient = true;
    switch (planted) {
      case Planted::kNone: return d;
      case Planted::kNegativeResistor: law = Law::kResistor; break;
      case Planted::kNegativeConductance: law = Law::kConductance; break;
      case Planted::kNonlinearNegativeResistor: law = Law::kSofteningResistor; by_coefficient = false; break;
      case Planted::kInputModulatedResistor: law = Law::kInputResistor; by_coefficient = false; break;
      case Planted::kNegativeStiffness: law = Law::kSpring; break;
      case Planted::kUnboundedStorage:
        law = rng_.chance(50) ? Law::kSofteningSpring : Law::kLinearPotential;
        by_coefficient = false;
        break;
      case Planted::kModulatedStorage: law = Law::kModulatedSpring; by_coefficient = false; break;
      case Planted::kStateModulatedSource: {
        // Reads the state of j0's own storage (declared inline).
        bool effort = rng_.chance(50);
        std::string j = junction_of(effort ? Kind::kOne : Kind::kZero), s = fresh("s");
        bool spring = kinds_[0] == Kind::kZero;
        const char* unit = effort ? (spring ? "N/m" : "1/s") : (spring ? "1/s" : "1/kg");
        param(top_, s + "_k", unit, "1 in [0.5, 2]");
        std::string state = spring_or_mass_state();
        top_.members.push_back((effort ? "Se " : "Sf ") + s + (effort ? " { e = -" : " { f = -") + s + "_k * " +
                               state + "; }");
        top_.bonds.push_back("bond " + s + " -> " + j + ";");
        return Disguise::kInline;
      }
    }
    // An input must be declared where the law reads it: the top model.
    if (law == Law::kInputResistor && d != Disguise::kBehindTransformer) d = Disguise::kInline;
    std::string j = is_spring(law) ? junction_of(Kind::kOne) : "j" + std::to_string(rng_.below(int(kinds_.size())));
    place(j, piece(law, by_coefficient, d));
    return d;
  }

  // The state of j0's own storage, the first element declared inline.
  std::string spring_or_mass_state() const {
    return first_inline_ + (kinds_[0] == Kind::kZero ? ".x" : ".p");
  }

  Rng rng_;
  Scope top_;
  std::vector<std::string> library_;
  std::vector<Kind> kinds_;
  int next_ = 0;
  std::string first_inline_;
};

}  // namespace

const char* planted_name(Planted p) {
  switch (p) {
    case Planted::kNone: return "none";
    case Planted::kNegativeResistor: return "negative-resistor";
    case Planted::kNegativeConductance: return "negative-conductance";
    case Planted::kNonlinearNegativeResistor: return "nonlinear-negative-resistor";
    case Planted::kInputModulatedResistor: return "input-modulated-resistor";
    case Planted::kNegativeStiffness: return "negative-stiffness";
    case Planted::kUnboundedStorage: return "unbounded-storage";
    case Planted::kModulatedStorage: return "modulated-storage";
    case Planted::kStateModulatedSource: return "state-modulated-source";
  }
  return "?";
}

const char* disguise_name(Disguise d) {
  switch (d) {
    case Disguise::kInline: return "inline";
    case Disguise::kParamExpression: return "param-expression";
    case Disguise::kSubmodel: return "submodel";
    case Disguise::kOverride: return "override";
    case Disguise::kOverrideRange: return "override-range";
    case Disguise::kNested: return "nested";
    case Disguise::kBehindTransformer: return "behind-transformer";
  }
  return "?";
}

RandomGraph random_graph(std::uint64_t seed) { return Generator(seed).run(); }

}  // namespace bondc::testing
