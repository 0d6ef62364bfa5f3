// The passivity prover in parts: outward-rounded interval arithmetic,
// expression bounds (with randomized soundness checks against exact
// evaluation), positive semi-definiteness, counterexamples, modulation,
// and the structural checks fed equations no model can produce.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "passivity/bounds.h"
#include "passivity/checks.h"
#include "passivity/interval.h"
#include "passivity/modulation.h"
#include "passivity/psd.h"
#include "passivity/witness.h"
#include "symbolic/lower.h"
#include "test_support.h"

namespace bondc::passivity {
namespace {

using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::realsymbol;

constexpr double kInf = std::numeric_limits<double>::infinity();

// lo <= v <= hi, compared exactly.
bool contains(const Interval& i, const numeric& v) {
  return (i.lo == -kInf || exact_rational(i.lo) <= v) && (i.hi == kInf || v <= exact_rational(i.hi));
}

// --- interval arithmetic ------------------------------------------------------

TEST(PassivityInterval, ExactResultsStayPoints) {
  Interval s = Interval::point(0.5) + Interval::point(0.25);
  EXPECT_EQ(s.lo, 0.75);
  EXPECT_EQ(s.hi, 0.75);
  Interval z = Interval::point(0) * Interval::entire();
  EXPECT_EQ(z.lo, 0);
  EXPECT_EQ(z.hi, 0);
  Interval sq = power(Interval{-2, 1}, 2);
  EXPECT_EQ(sq.lo, 0);
  EXPECT_EQ(sq.hi, 4);
  Interval r = sqrt(Interval{0, 4});
  EXPECT_EQ(r.lo, 0);
  EXPECT_EQ(r.hi, 2);
}

TEST(PassivityInterval, InfiniteEndsAndSigns) {
  Interval p = Interval{0, 1} * Interval{1, kInf};
  EXPECT_EQ(p.lo, 0);
  EXPECT_EQ(p.hi, kInf);
  Interval q = reciprocal(Interval{2, kInf});
  EXPECT_EQ(q.lo, 0);
  EXPECT_EQ(q.hi, 0.5);
  Interval cube = power(Interval{-2, -1}, 3);
  EXPECT_EQ(cube.lo, -8);
  EXPECT_EQ(cube.hi, -1);
  EXPECT_EQ(tanh(Interval{0, kInf}).lo, 0);  // the sign survives widening
  EXPECT_EQ(tanh(Interval{-kInf, kInf}).hi, 1);
  EXPECT_EQ(sign(Interval{0, 3}).lo, 0);
  EXPECT_EQ(sign(Interval{0.5, 3}).lo, 1);
  EXPECT_EQ(abs(Interval{-3, 2}).hi, 3);
}

TEST(PassivityInterval, InexactResultsEncloseTheExactValue) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-40, 40);
  auto draw = [&] { return std::ldexp(mantissa(rng), exponent(rng)); };
  for (int trial = 0; trial < 2000; ++trial) {
    double a = draw(), b = draw();
    numeric ea = exact_rational(a), eb = exact_rational(b);
    Interval A = Interval::point(a), B = Interval::point(b);
    ASSERT_TRUE(contains(A + B, ea + eb)) << a << " + " << b;
    ASSERT_TRUE(contains(A - B, ea - eb)) << a << " - " << b;
    ASSERT_TRUE(contains(A * B, ea * eb)) << a << " * " << b;
    ASSERT_TRUE(contains(reciprocal(A), 1 / ea)) << "1/" << a;
    ASSERT_TRUE(contains(power(A, 3), ea * ea * ea)) << a << "^3";
    Interval root = sqrt(abs(A));
    numeric m = GiNaC::abs(ea);
    // sqrt(|a|) in [lo, hi]  <=>  lo^2 <= |a| <= hi^2 (both ends >= 0).
    ASSERT_LE(exact_rational(root.lo) * exact_rational(root.lo), m) << "sqrt " << a;
    ASSERT_GE(exact_rational(root.hi) * exact_rational(root.hi), m) << "sqrt " << a;
  }
  // 0.1 + 0.2 is inexact in binary: the interval must widen around it.
  Interval s = Interval::point(0.1) + Interval::point(0.2);
  EXPECT_LT(s.lo, s.hi);
  EXPECT_TRUE(contains(s, exact_rational(0.1) + exact_rational(0.2)));
}

// --- expression bounds ----------------------------------------------------------

class PassivityBounds : public ::testing::Test {
 protected:
  PassivityBounds() {
    domain.set_parameter(m, {0.1, 100});
    domain.set_parameter(c, {0.01, kInf});
    domain.set_parameter(k, {0, kInf});
    domain.set_parameter(d, {-1, 1});
    domain.set_parameter(a, {0, 1});
    domain.set(t, {0, kInf});
  }
  bool nonneg(const ex& expr) const { return proves_nonnegative(expr, domain); }
  bool bounded_below(const ex& expr) const {
    Bound b = best_bound(expr, domain);
    return b.defined && b.range.lo > -kInf;
  }

  realsymbol x{"x"}, y{"y"}, p{"p"}, f{"f"}, e{"e"}, u{"u"};            // signals: any real
  realsymbol m{"m"}, c{"c"}, k{"k"}, d{"d"}, a{"a"}, t{"t"};           // parameters, t >= 0
  Domain domain;
};

TEST_F(PassivityBounds, ProvesWhatHolds) {
  EXPECT_TRUE(nonneg(pow(p, 2) / (2 * m)));
  EXPECT_TRUE(nonneg(k * pow(x, 2) / 2 + pow(p, 2) / (2 * m)));
  EXPECT_TRUE(nonneg(f * GiNaC::tanh(f / c)));                    // tanh friction
  EXPECT_TRUE(nonneg(k * f * GiNaC::tanh(f / c) + c * pow(f, 2)));
  EXPECT_TRUE(nonneg(f * (c * f + k * symbolic::sign(f))));        // viscous plus Coulomb, expanded
  EXPECT_TRUE(nonneg(e * a * symbolic::sign(e) * GiNaC::sqrt(2 * GiNaC::abs(e) / m)));  // orifice
  EXPECT_TRUE(nonneg(pow(x, 3) * GiNaC::atan(2 * x)));             // odd power, odd function
  EXPECT_TRUE(nonneg(-x * GiNaC::tanh(-x)));                       // polarity of a negative factor
  EXPECT_TRUE(nonneg(k * (1 - GiNaC::cos(x))));                    // pendulum
  EXPECT_TRUE(nonneg(k * (1 + a * GiNaC::sin(t)) * pow(x, 2)));
  EXPECT_TRUE(proves_positive(GiNaC::exp(GiNaC::cos(x)) + 1 / c, domain));
  EXPECT_FALSE(proves_positive(GiNaC::exp(x), domain));  // positive, but not bounded away from 0
  EXPECT_TRUE(bounded_below(-m * 9.81 * GiNaC::cos(x)));          // bounded, not non-negative
  EXPECT_FALSE(nonneg(-m * 9.81 * GiNaC::cos(x)));
}

TEST_F(PassivityBounds, NeverClaimsWhatFails) {
  EXPECT_FALSE(nonneg(x * GiNaC::sin(x)));             // negative at x = 4
  EXPECT_FALSE(nonneg(x * GiNaC::tanh(y)));            // different arguments
  EXPECT_FALSE(nonneg(x * GiNaC::tanh(x / d)));        // d may be negative (or 0)
  EXPECT_FALSE(nonneg(x * GiNaC::tanh(x) * y));
  EXPECT_FALSE(nonneg(d * pow(f, 2)));                 // a negative coefficient
  EXPECT_FALSE(nonneg(-pow(x, 2)));
  EXPECT_FALSE(nonneg(x * symbolic::sign(x) - 1));
  EXPECT_FALSE(bounded_below(pow(x, 3)));
  EXPECT_FALSE(bounded_below(m * 9.81 * x));           // gravity as a linear potential
  EXPECT_FALSE(bounded_below(GiNaC::log(pow(x, 2))));  // log near 0, undefined at 0
  EXPECT_FALSE(nonneg(GiNaC::sqrt(x)));                // undefined for x < 0
  EXPECT_FALSE(nonneg(pow(p, 2) / a));                 // a may be 0
  EXPECT_FALSE(nonneg(pow(GiNaC::tan(x), 2)));         // undefined at the poles
  EXPECT_FALSE(bounded_below(u * pow(x, 2)));          // a stiffness signal of either sign
}

TEST_F(PassivityBounds, EvenPolynomials) {
  EXPECT_FALSE(bounded_below(pow(x, 4) / 4 - pow(x, 2) / 2));  // interval terms cancel nothing
  EXPECT_TRUE(proves_even_polynomial_bounded_below(pow(x, 4) / 4 - pow(x, 2) / 2, x, domain));
  EXPECT_TRUE(proves_even_polynomial_bounded_below(m * pow(x, 6) - k * pow(x, 3), x, domain));
  EXPECT_FALSE(proves_even_polynomial_bounded_below(pow(x, 2) - pow(x, 4), x, domain));
  EXPECT_FALSE(proves_even_polynomial_bounded_below(pow(x, 3) + pow(x, 2), x, domain));
  EXPECT_FALSE(proves_even_polynomial_bounded_below(a * pow(x, 4) - pow(x, 2), x, domain));  // a = 0
  EXPECT_FALSE(proves_even_polynomial_bounded_below(pow(x, 4) - u * pow(x, 2), x, domain));  // a signal
}

// Random expressions over signals x, y and parameters a in [0, 1], d in
// [-1, 1], m in [0.1, 100]: at random points of the domain (exact rationals,
// evaluated with 40 digits) every value must lie in the claimed bounds. The
// domain's 0.1 is the double just above 1/10, so m is drawn from [0.2, 100].
class RandomExpressions {
 public:
  RandomExpressions(const std::vector<ex>& leaves, std::uint64_t seed) : leaves_(leaves), rng_(seed) {}
  // Operands are drawn in sequence: the order in which `a + b` evaluates
  // its operands is unspecified, and g++ and clang++ differ.
  ex draw(int depth) {
    int choice = std::uniform_int_distribution<int>(0, depth <= 0 ? 1 : 13)(rng_);
    switch (choice) {
      case 0: return leaves_[std::uniform_int_distribution<std::size_t>(0, leaves_.size() - 1)(rng_)];
      case 1: return numeric(std::uniform_int_distribution<int>(-6, 6)(rng_), 2);
      case 2: {
        ex a = draw(depth - 1);
        return a + draw(depth - 1);
      }
      case 3:
      case 4: {
        ex a = draw(depth - 1);
        return a * draw(depth - 1);
      }
      case 5: return pow(draw(depth - 1), std::uniform_int_distribution<int>(2, 3)(rng_));
      case 6: return GiNaC::tanh(draw(depth - 1));
      case 7: return GiNaC::atan(draw(depth - 1));
      case 8: return symbolic::sign(draw(depth - 1));
      case 9: return GiNaC::abs(draw(depth - 1));
      case 10: return GiNaC::cos(draw(depth - 1));
      case 11: return GiNaC::sqrt(GiNaC::abs(draw(depth - 1)));
      case 12: return -draw(depth - 1);
      default: return GiNaC::exp(GiNaC::sin(draw(depth - 1)));
    }
  }
  std::mt19937_64& rng() { return rng_; }

 private:
  std::vector<ex> leaves_;
  std::mt19937_64 rng_;
};

TEST_F(PassivityBounds, RandomExpressionsStayWithinTheirBounds) {
  struct Precision {
    Precision() { GiNaC::Digits = 40; }
    ~Precision() { GiNaC::Digits = 17; }
  } precision;
  RandomExpressions gen({x, y, a, d, m, x * GiNaC::tanh(x / m), x * symbolic::sign(x)}, 11);
  auto rational = [&](int lo, int hi, int den) {
    return numeric(std::uniform_int_distribution<int>(lo, hi)(gen.rng()), den);
  };
  int claims = 0;
  for (int n = 0; n < 600; ++n) {
    ex expr = gen.draw(4);
    Bound b = best_bound(expr, domain);
    if (!b.defined || (b.range.lo == -kInf && b.range.hi == kInf)) continue;
    ++claims;
    for (int point = 0; point < 12; ++point) {
      GiNaC::exmap at{{x, rational(-40, 40, 4)}, {y, rational(-40, 40, 4)}, {a, rational(0, 8, 8)},
                      {d, rational(-8, 8, 8)}, {m, rational(2, 1000, 10)}};
      ex v = expr.subs(at).evalf();
      ASSERT_TRUE(GiNaC::is_a<numeric>(v) && GiNaC::ex_to<numeric>(v).is_real()) << expr << " at " << v;
      numeric value = GiNaC::ex_to<numeric>(v);
      EXPECT_TRUE(contains(b.range, value)) << expr << " = " << value << " outside [" << b.range.lo << ", "
                                            << b.range.hi << "]";
    }
  }
  EXPECT_GT(claims, 100);  // the generator exercised the prover
}

// --- positive semi-definiteness ----------------------------------------------------

TEST_F(PassivityBounds, PrincipalMinorsOfCoupledSprings) {
  realsymbol k2("k2");
  domain.set_parameter(k2, {0, kInf});
  GiNaC::matrix coupled{{k + k2, -k2}, {-k2, k2}};
  EXPECT_TRUE(prove_psd(coupled, domain).proved);  // det = k k2, in normal form
  EXPECT_FALSE(proves_positive_definite(coupled, domain));  // k may be 0
  GiNaC::matrix pd{{2 * c, c}, {c, 2 * c}};
  EXPECT_TRUE(proves_positive_definite(pd, domain));
}

TEST_F(PassivityBounds, NotOnlyLeadingMinors) {
  GiNaC::matrix m2{{0, 0}, {0, -1}};  // leading minors 0 and 0, yet indefinite
  PsdProof proof = prove_psd(m2, domain);
  EXPECT_FALSE(proof.proved);
  ASSERT_EQ(proof.open_minors.size(), 1u);
  EXPECT_EQ(proof.open_minors[0], ex(-1));
  EXPECT_FALSE(prove_psd(GiNaC::matrix{{1, 2}, {2, 1}}, domain).proved);
  EXPECT_TRUE(prove_psd(GiNaC::matrix{{1, d}, {d, 1}}, domain).proved);        // 1 - d^2 >= 0 on [-1, 1]
  EXPECT_FALSE(prove_psd(GiNaC::matrix{{1, 2 * d}, {2 * d, 1}}, domain).proved);  // 1 - 4 d^2 < 0 at d = 1
  EXPECT_TRUE(prove_psd(GiNaC::matrix{{k, 1}, {-1, k}}, domain).proved);  // the skew part does not count
}

TEST_F(PassivityBounds, LargeCoupledBlocksAreNotExpanded) {
  GiNaC::matrix ones(kMaxPsdBlock + 1, kMaxPsdBlock + 1);
  for (unsigned r = 0; r < ones.rows(); ++r)
    for (unsigned col = 0; col < ones.cols(); ++col) ones(r, col) = 1;
  PsdProof proof = prove_psd(ones, domain);
  EXPECT_FALSE(proof.proved);
  EXPECT_NE(proof.limit.find("exceeds"), std::string::npos);
}

// --- counterexamples --------------------------------------------------------------

ir::Graph graph_with_params(const std::vector<ir::Param>& params) {
  ir::Graph g;
  g.model = "M";
  g.params = params;
  return g;
}

ir::Param param(const std::string& name, double value, double lo, double hi) {
  ir::Param p;
  p.name = name;
  p.value = value;
  p.lower = lo;
  p.upper = hi;
  p.has_range = true;
  return p;
}

TEST(PassivityWitness, FindsTheEndOfARange) {
  ir::Graph g = graph_with_params({param("c", 2, -1, 5), param("m", 1, 0.5, 2)});
  symbolic::Symbols s(g);
  auto w = find_negative({s.param(0) * s.param(1)}, g, s);
  ASSERT_TRUE(w);
  ASSERT_EQ(w->moved.size(), 1u);
  EXPECT_EQ(w->moved[0].first, 0);
  EXPECT_EQ(w->moved[0].second, -1);
  EXPECT_EQ(w->value, ex(-1));
  EXPECT_FALSE(find_negative({pow(s.param(0), 2)}, g, s));
  // An infinite end is not tried: 10 - c < 0 for c > 10 goes unseen.
  ir::Graph open = graph_with_params({param("c", 2, 0, kInf)});
  symbolic::Symbols so(open);
  EXPECT_FALSE(find_negative({10 - so.param(0)}, open, so));
  // Not only parameters: no search.
  realsymbol x("x");
  EXPECT_FALSE(find_negative({-1 - pow(x, 2)}, g, s));
}

TEST(PassivityWitness, NeedsACorner) {
  // c*m - 3/2 < 0 only with both at their lower ends.
  ir::Graph g = graph_with_params({param("c", 2, 1, 5), param("m", 2, 1, 4)});
  symbolic::Symbols s(g);
  auto w = find_negative({s.param(0) * s.param(1) - numeric(3, 2)}, g, s);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->moved.size(), 2u);
}

TEST(PassivityWitness, TrialPortValues) {
  ir::Graph g = graph_with_params({param("g", 0.5, 0.1, 1)});
  symbolic::Symbols s(g);
  realsymbol e("e"), x("x");
  auto w = find_negative_port_value(s.param(0) * (pow(e, 4) - pow(e, 2)), {e}, g, s);  // < 0 for |e| < 1
  ASSERT_TRUE(w);
  EXPECT_EQ(w->at, numeric(1, 1000));
  EXPECT_FALSE(find_negative_port_value(s.param(0) * e * GiNaC::tanh(e), {e}, g, s));
  EXPECT_FALSE(find_negative_port_value(-pow(e, 2) * pow(x, 2), {e}, g, s));  // x is no parameter
}

TEST(PassivityWitness, ExactRationals) {
  EXPECT_EQ(exact_rational(0.5), numeric(1, 2));
  EXPECT_EQ(exact_rational(-3), numeric(-3));
  EXPECT_EQ(exact_rational(0.1), numeric(3602879701896397L) / numeric(36028797018963968L));
}

// --- modulation ----------------------------------------------------------------------

TEST(PassivityModulation, DerivativesOfTheEnergyByEachSignal) {
  auto c = testing::compile(R"(model M {
    param k: N/m = 10 in [0, inf];
    param tau: s = 2;
    param l: m = 1;
    input u: 1;
    port pa; port pb;
    C a { state x: m; H = k * (1 + u^2) * x^2 / 2 + k * x^2 * t / tau + k * x^2 * b.y^2 / l^2; }
    C b { state y: m; H = k * y^2 / 2; }
    bond pa -> a; bond pb -> b;
  })", Stage::kEquations);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  int a = testing::element(*c->graph, "a");
  auto mods = storage_modulations(*c->graph, *c->symbols, a);
  ASSERT_EQ(mods.size(), 3u);
  EXPECT_EQ(mods[0].kind, Modulation::Signal::kInput);
  EXPECT_EQ(mods[1].kind, Modulation::Signal::kTime);
  EXPECT_EQ(mods[2].kind, Modulation::Signal::kState);
  const auto& S = *c->symbols;
  int b = testing::element(*c->graph, "b");
  ex x = S.state(a, 0), y = S.state(b, 0), k = S.param(0), tau = S.param(1), l = S.param(2), u = S.input(0);
  EXPECT_EQ(mods[2].index, S.state_offset(b));
  EXPECT_TRUE((mods[0].dH - k * u * pow(x, 2)).normal().is_zero()) << mods[0].dH;
  EXPECT_TRUE((mods[1].dH - k * pow(x, 2) / tau).normal().is_zero()) << mods[1].dH;
  EXPECT_TRUE((mods[2].dH - 2 * k * pow(x, 2) * y / pow(l, 2)).normal().is_zero()) << mods[2].dH;
  EXPECT_TRUE(storage_modulations(*c->graph, *c->symbols, testing::element(*c->graph, "b")).empty());
}

// --- structural checks on equations no model produces ------------------------------

struct Synthetic {
  Synthetic() : symbols(graph) { graph.model = "Broken"; }
  ir::Graph graph;
  symbolic::Symbols symbols;
  equations::Equations eq;
};

TEST(PassivityStructure, PowerContinuityFailsOnASymmetricPsi) {
  Synthetic s;
  s.eq.psi = symbolic::SparseMatrix(GiNaC::matrix{{0, 1}, {1, 0}});
  s.eq.psi_labels = {"a", "b"};
  Report r;
  check_power_continuity(make_context(s.graph, s.symbols, s.eq), r);
  ASSERT_EQ(r.findings.size(), 1u);
  EXPECT_EQ(r.findings[0].code, "passivity-power-continuity");
  EXPECT_EQ(r.checks[0].status, Status::kNotProved);
  ASSERT_FALSE(r.findings[0].notes.empty());
  EXPECT_EQ(r.findings[0].notes[0].message, "entry (a, b): 2");

  Synthetic skew;
  skew.eq.psi = symbolic::SparseMatrix(GiNaC::matrix{{0, 1}, {-1, 0}});
  skew.eq.psi_labels = {"a", "b"};
  Report ok;
  check_power_continuity(make_context(skew.graph, skew.symbols, skew.eq), ok);
  EXPECT_TRUE(ok.findings.empty());
  EXPECT_EQ(ok.checks[0].status, Status::kProved);
}

equations::PhForm ph(const GiNaC::matrix& J, const GiNaC::matrix& R) {
  using symbolic::SparseMatrix;
  return {SparseMatrix(J), SparseMatrix(R), SparseMatrix(J.rows(), 0), SparseMatrix(J.rows(), 0), SparseMatrix(0, 0),
          SparseMatrix(0, 0)};
}

TEST(PassivityStructure, PhFormChecksJAndR) {
  Synthetic s;
  s.eq.ph = ph(GiNaC::matrix{{0, 1}, {1, 0}}, GiNaC::matrix{{0, 0}, {0, 0}});
  Report not_skew;
  check_ph_form(make_context(s.graph, s.symbols, s.eq), true, not_skew);
  ASSERT_EQ(not_skew.findings.size(), 1u);
  EXPECT_EQ(not_skew.findings[0].code, "passivity-ph-form");

  s.eq.ph = ph(GiNaC::matrix{{0, 1}, {-1, 0}}, GiNaC::matrix{{1, 0}, {0, -1}});
  Report contradiction;  // everything else proved, yet R has a negative minor
  check_ph_form(make_context(s.graph, s.symbols, s.eq), true, contradiction);
  ASSERT_EQ(contradiction.findings.size(), 1u);
  EXPECT_EQ(contradiction.findings[0].code, "passivity-ph-form");
  Report explained;  // a resistor obstacle already explains it
  check_ph_form(make_context(s.graph, s.symbols, s.eq), false, explained);
  EXPECT_TRUE(explained.findings.empty());
  EXPECT_EQ(explained.checks[0].status, Status::kNotProved);

  s.eq.ph.reset();
  s.eq.ph_missing_reason = "storage in derivative causality";
  Report none;
  check_ph_form(make_context(s.graph, s.symbols, s.eq), true, none);
  EXPECT_EQ(none.checks[0].status, Status::kNotApplicable);
}

// --- whole models through the pipeline ------------------------------------------------

Report verdict_of(const std::string& text) {
  auto c = testing::compile(text, Stage::kPassivity);
  EXPECT_TRUE(c->ok() && c->passivity) << testing::rendered(*c);
  return c->passivity ? *c->passivity : Report{};
}

TEST(PassivityModels, NonlinearButPassive) {
  Report r = verdict_of(R"(model M {
    param m: kg = 1 in [0.1, 10];
    param k: N/m = 10 in [0, inf];
    param v0: m/s = 0.01 in [0.001, 1];
    param Fc: N = 2 in [0, 10];
    param c: N*s/m = 1 in [0, inf];
    param a: m = 0.1 in [0.01, 1];
    input F: N;
    Se push { e = F; }
    I mass { state p: N*s; H = p^2 / (2 * m); }
    C well { state x: m; H = k * (x^4 / (4 * a^2) - x^2 / 2); }
    R stick { e = Fc * tanh(f / v0) + c * f; }
    R coulomb { e = Fc * sign(f); }
    1 v;
    bond push -> v; bond v -> mass; bond v -> well; bond v -> stick; bond v -> coulomb;
  })");
  EXPECT_EQ(r.verdict, Verdict::kPassive);
  EXPECT_EQ(r.obstacle_count(), 0u);
}

TEST(PassivityModels, CoupledQuadraticEnergy) {
  Report r = verdict_of(R"(model M {
    param k: N/m = 10 in [1, 100];
    port a[2];
    C spring[2] { state x: m; H = dot(x, [[2 * k, k], [k, 2 * k]] * x) / 2; }
    bond a -> spring;
  })");
  EXPECT_EQ(r.verdict, Verdict::kPassive);
  ASSERT_FALSE(r.checks.empty());
  EXPECT_EQ(r.checks.back().detail, "bounded below: quadratic with a positive semi-definite Hessian");
}

TEST(PassivityModels, NegativeResistanceNamesTheParameterAndItsRange) {
  Report r = verdict_of(R"(model M {
    param c: N*s/m = 2 in [-1, 5];
    port a;
    R damper { e = c * f; }
    bond a -> damper;
  })");
  EXPECT_EQ(r.verdict, Verdict::kNotProved);
  ASSERT_EQ(r.findings.size(), 1u);
  const Diagnostic& d = r.findings[0];
  EXPECT_EQ(d.code, "passivity-negative-resistance");
  ASSERT_EQ(d.notes.size(), 2u);
  EXPECT_EQ(d.notes[0].message, "with 'c' = -1, the lower end of its declared range [-1, 5]");
  EXPECT_TRUE(d.notes[0].range.valid());
}

TEST(PassivityModels, LawsWithPolesAreNeitherEvaluatedNorProved) {
  // e*f simplifies to c > 0, but e = c/f has no value at f = 0; H = k/x has
  // none at x = 0. (GiNaC throws at a pole: the checks must not meet one.)
  Report r = verdict_of(R"(model M {
    param c: N*m/s = 1 in [1, 2];
    param k: J*m = 1 in [1, 2];
    port a;
    C gas { state x: m; H = k / x; }
    R r { e = c / f; }
    0 j;
    bond a -> j; bond j -> gas; bond j -> r;
  })");
  EXPECT_EQ(r.verdict, Verdict::kNotProved);
  ASSERT_EQ(r.findings.size(), 2u);
  EXPECT_EQ(r.findings[0].code, "passivity-unbounded-storage");
  EXPECT_EQ(r.findings[1].code, "passivity-unproved-dissipation");
}

// A value that is not a number never reaches the verifier: elaboration
// rejects it (it once reached the verdict as the assumption 'k = -nan').
TEST(PassivityModels, AParameterThatIsNotANumberIsRejected) {
  auto c = testing::compile(R"(model M {
    param k: N/m = 0 / 0;
    port a;
    C spring { state x: m; H = k * x^2 / 2; }
    bond a -> spring;
  })", Stage::kPassivity);
  EXPECT_FALSE(c->passivity);
  EXPECT_EQ(testing::codes(*c), (std::vector<std::string>{"non-finite-value"}));
}

TEST(PassivityModels, ADissipativeLawMustPassThroughTheOrigin) {
  Report r = verdict_of(R"(model M {
    param c: N*s/m = 2 in [0, 5];
    param F0: N = 1 in [0, 2];
    param m: kg = 1 in [0.1, 10];
    I mass { state p: N*s; H = p^2 / (2 * m); }
    R damper { e = c * f + F0; }
    1 v;
    bond v -> mass; bond v -> damper;
  })");
  ASSERT_EQ(r.findings.size(), 1u);
  EXPECT_EQ(r.findings[0].code, "passivity-negative-resistance");  // e*f < 0 at f = -1/1000
  ASSERT_EQ(r.findings[0].notes.size(), 3u);
  EXPECT_EQ(r.findings[0].notes[1].message,
            "at f = -1/1000 (SI) with the parameters at their values, e*f = -0.000998 < 0");
  EXPECT_EQ(r.findings[0].notes[2].message, "at f = 0 its law gives e = F0: a dissipative law passes through the origin");
}

}  // namespace
}  // namespace bondc::passivity
