#include "parse/parser.h"

#include <gtest/gtest.h>

#include <string>

namespace bondc {
namespace {

struct Parsed {
  SourceManager sm;
  DiagnosticEngine diags{sm, 0};
  ast::Module module;
};

std::unique_ptr<Parsed> parse(const std::string& text) {
  auto p = std::make_unique<Parsed>();
  FileId f = p->sm.add("p.bg", text);
  p->module = parse_module(p->sm, f, p->diags);
  return p;
}

TEST(Parser, FullModel) {
  auto p = parse(R"(
    import "lib.bg";
    model M {
      param k: N/m = 100 in [0, inf];
      input F: N;
      port a: effort_in;
      C spring[2] { state x: m = [0, 1]; H = 0.5 * k * dot(x, x); }
      0 j;
      Cell c { k = 2; }
      bond named: a -> j;
      bond j -> spring;
      bond j -> tf.p1 -> c.left;
      robot iiwa = urdf("models/robots/iiwa14.urdf");
      guard tank T { level = 1; }
    })");
  ASSERT_EQ(p->diags.error_count(), 0u);
  ASSERT_EQ(p->module.imports.size(), 1u);
  EXPECT_EQ(p->module.imports[0].path, "lib.bg");
  ASSERT_EQ(p->module.models.size(), 1u);
  const ast::Model& m = p->module.models[0];
  ASSERT_EQ(m.params.size(), 1u);
  EXPECT_TRUE(m.params[0].upper != nullptr);
  ASSERT_EQ(m.ports.size(), 1u);
  EXPECT_EQ(m.ports[0].causality, ast::PortCausality::kEffortIn);
  ASSERT_EQ(m.declarations.size(), 3u);
  EXPECT_EQ(m.declarations[0].type.text, "C");
  EXPECT_EQ(*m.declarations[0].dim, 2);
  EXPECT_TRUE(m.declarations[0].fields[0].is_state);
  EXPECT_EQ(m.declarations[1].type.text, "0");
  EXPECT_EQ(m.declarations[2].type.text, "Cell");
  ASSERT_EQ(m.bonds.size(), 3u);
  EXPECT_EQ(m.bonds[0].name.text, "named");
  ASSERT_EQ(m.bonds[2].chain.size(), 3u);
  EXPECT_EQ(m.bonds[2].chain[1].port.text, "p1");
  EXPECT_EQ(m.robots.size(), 1u);
  EXPECT_EQ(m.guards.size(), 1u);
}

TEST(Parser, PrecedenceAndAssociativity) {
  auto p = parse("model M { R r { e = -a * b ^ 2 ^ c + d / e2; } }");
  ASSERT_EQ(p->diags.error_count(), 0u);
  const ast::Expr& e = *p->module.models[0].declarations[0].fields[0].value;
  ASSERT_EQ(e.kind, ast::Expr::Kind::kBinary);
  EXPECT_EQ(e.op, '+');
  const ast::Expr& mul = *e.args[0];
  EXPECT_EQ(mul.op, '*');
  EXPECT_EQ(mul.args[0]->kind, ast::Expr::Kind::kUnary);
  const ast::Expr& pow = *mul.args[1];
  EXPECT_EQ(pow.op, '^');
  EXPECT_EQ(pow.args[1]->op, '^');  // right-associative
}

TEST(Parser, RangesCoverTheSource) {
  auto p = parse("model M { C spring { state x: m; H = x^2; } }");
  const ast::Declaration& d = p->module.models[0].declarations[0];
  EXPECT_EQ(d.name.range.begin.offset, 12u);
  EXPECT_EQ(d.name.range.end, 18u);
  EXPECT_EQ(d.range.begin.offset, 10u);
  EXPECT_EQ(d.range.end, 43u);
}

TEST(Parser, RecoversAndReportsSeveralErrors) {
  auto p = parse(R"(model M {
      param k N/m = 1;
      C c { state x: m; H = ; }
      bond a -> ;
      0 j;
    })");
  EXPECT_EQ(p->diags.error_count(), 3u);
  ASSERT_EQ(p->module.models.size(), 1u);
  EXPECT_EQ(p->module.models[0].declarations.size(), 1u);  // 0 j survives
}

TEST(Parser, DeepNestingIsAnErrorNotACrash) {
  std::string deep = "model M { R r { e = " + std::string(100000, '(') + "f" + std::string(100000, ')') + "; } }";
  auto p = parse(deep);
  ASSERT_GE(p->diags.error_count(), 1u);
  EXPECT_EQ(p->diags.diagnostics()[0].code, "nesting-limit");
}

// The value of a tree of numbers and + - * / (the chains below).
double value(const ast::Expr& e) {
  if (e.kind == ast::Expr::Kind::kNumber) return e.number;
  double a = value(*e.args[0]), b = value(*e.args[1]);
  switch (e.op) {
    case '+': return a + b;
    case '-': return a - b;
    case '*': return a * b;
    default: return a / b;
  }
}

// A flat chain is one level of the language, however long: the parser
// builds it as a balanced tree whose height grows with log n, with the
// value of the chain as written.
TEST(Parser, LongFlatChainsAreBalancedNotRejected) {
  std::string sum = "model M { R r { e = 1", product = "model M { R r { e = 1";
  double expected_sum = 1.0, expected_product = 1.0;
  for (int i = 1; i < 200000; ++i) {
    // Signs and operators in an irregular pattern; integers and powers of
    // two keep every intermediate result exact.
    bool minus = (i * 7919) % 3 == 0;
    sum.append(minus ? " - " : " + ").push_back(char('0' + i % 10));
    expected_sum += (minus ? -1 : 1) * (i % 10);
  }
  for (int i = 1; i < 300; ++i) {
    bool divide = (i * 104729) % 5 < 2;
    product.append(divide ? " / 2" : " * 2");
    expected_product *= divide ? 0.5 : 2.0;
  }
  for (auto [text, expected] : {std::pair{sum, expected_sum}, std::pair{product, expected_product}}) {
    auto p = parse(text + "; } }");
    ASSERT_EQ(p->diags.error_count(), 0u);
    const ast::Expr& e = *p->module.models[0].declarations[0].fields[0].value;
    EXPECT_LE(e.height, 20);
    EXPECT_EQ(value(e), expected);
  }
}

TEST(Parser, ShortChainsFoldToTheLeft) {
  auto p = parse("model M { R r { e = 1 - 2 - 3 - 4; } }");
  ASSERT_EQ(p->diags.error_count(), 0u);
  const ast::Expr& e = *p->module.models[0].declarations[0].fields[0].value;
  EXPECT_EQ(e.args[1]->number, 4.0);  // ((1 - 2) - 3) - 4
  EXPECT_EQ(value(e), -8.0);
}

TEST(Parser, BinaryGarbageTerminates) {
  std::string garbage;
  for (int i = 0; i < 100000; ++i) garbage.push_back(static_cast<char>((i * 7919) % 256));
  auto p = parse(garbage);
  EXPECT_GE(p->diags.error_count(), 1u);
}

TEST(Parser, UnclosedModelNamesItsStart) {
  auto p = parse("model M {\n  0 j;\n");
  ASSERT_EQ(p->diags.error_count(), 1u);
  ASSERT_EQ(p->diags.diagnostics()[0].notes.size(), 1u);
  EXPECT_EQ(p->diags.diagnostics()[0].notes[0].message, "to match this model 'M'");
}

}  // namespace
}  // namespace bondc
