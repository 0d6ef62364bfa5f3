#include "bondc/dexterity/joint_coordinates_file.h"

#include <cstddef>
#include <numbers>
#include <string>
#include <vector>

#include "line_lexer.h"
#include "support/spelling.h"

namespace bondc::dexterity {

namespace {

using detail::Token;
using Op = ChartExpression::Op;

// Deeper nesting than this is certainly a mistake (and bounds the recursion).
constexpr int kMaxDepth = 64;

// Recursive descent over the tokens of one line, building the chart's nodes.
class ExpressionParser {
 public:
  ExpressionParser(const std::vector<Token>& line, std::size_t pos, const std::string& variable,
                   const std::string& joint, DiagnosticEngine& diags)
      : line_(line), pos_(pos), variable_(variable), joint_(joint), diags_(diags) {}

  // Parses expr; returns false after reporting an error.
  bool parse(ChartExpression& out) {
    out_ = &out;
    return expr(0) >= 0;
  }
  [[nodiscard]] std::size_t position() const { return pos_; }

 private:
  [[nodiscard]] const Token* peek() const { return pos_ < line_.size() ? &line_[pos_] : nullptr; }
  [[nodiscard]] bool at(const char* punct) const { return peek() != nullptr && peek()->is(punct); }

  int fail(const std::string& message) {
    const SourceRange where = peek() != nullptr ? peek()->range : detail::end_of(line_);
    diags_.error("syntax-error", where, message);
    return -1;
  }
  int node(Op op, int lhs, int rhs = -1) { return out_->add({op, 0.0, lhs, rhs}); }

  int expr(int depth) {
    int lhs = term(depth);
    while (lhs >= 0 && (at("+") || at("-"))) {
      const Op op = at("+") ? Op::kAdd : Op::kSubtract;
      ++pos_;
      const int rhs = term(depth);
      lhs = rhs < 0 ? -1 : node(op, lhs, rhs);
    }
    return lhs;
  }
  int term(int depth) {
    int lhs = unary(depth);
    while (lhs >= 0 && (at("*") || at("/"))) {
      const Op op = at("*") ? Op::kMultiply : Op::kDivide;
      ++pos_;
      const int rhs = unary(depth);
      lhs = rhs < 0 ? -1 : node(op, lhs, rhs);
    }
    return lhs;
  }
  int unary(int depth) {
    if (depth > kMaxDepth) {
      diags_.error("nesting-limit", peek() != nullptr ? peek()->range : detail::end_of(line_),
                   "expression nested deeper than " + std::to_string(kMaxDepth) + " levels");
      return -1;
    }
    const Token* t = peek();
    if (t == nullptr) return fail("expected an expression");
    if (t->is("-")) {
      ++pos_;
      const int operand = unary(depth + 1);
      return operand < 0 ? -1 : node(Op::kNegate, operand);
    }
    if (t->is("(")) {
      ++pos_;
      const int inner = expr(depth + 1);
      if (inner < 0) return -1;
      if (!at(")")) return fail("expected ')'");
      ++pos_;
      return inner;
    }
    if (t->kind == Token::Kind::kNumber) {
      ++pos_;
      return out_->add({Op::kNumber, t->number, -1, -1});
    }
    if (t->kind != Token::Kind::kIdentifier) return fail("expected an expression, found '" + t->text + "'");
    ++pos_;
    if (t->text == variable_) return out_->add({Op::kVariable, 0.0, -1, -1});
    if (t->text == "pi") return out_->add({Op::kNumber, std::numbers::pi, -1, -1});
    if (t->text == "sin" || t->text == "cos") {
      if (!at("(")) return fail("expected '(' after '" + t->text + "'");
      ++pos_;
      const int argument = expr(depth + 1);
      if (argument < 0) return -1;
      if (!at(")")) return fail("expected ')'");
      ++pos_;
      return node(t->text == "sin" ? Op::kSin : Op::kCos, argument);
    }
    if (at("(")) {
      diags_.error("undefined-function", t->range, "unknown function '" + t->text + "'")
          .note("the functions are sin and cos");
      return -1;
    }
    const char* other = variable_ == "theta" ? "d" : "theta";
    auto d = diags_.error("unknown-variable", t->range, "unknown name '" + t->text + "'");
    if (t->text == other) {
      d.note("joint '" + joint_ + "' is " + (variable_ == "theta" ? "revolute" : "prismatic") +
             ": its URDF coordinate is '" + variable_ + "'");
    } else {
      d.note("the coordinate of joint '" + joint_ + "' is written in '" + variable_ + "' and 'pi'");
    }
    return -1;
  }

  const std::vector<Token>& line_;
  std::size_t pos_;
  const std::string& variable_;
  const std::string& joint_;
  DiagnosticEngine& diags_;
  ChartExpression* out_ = nullptr;
};

struct UnitInfo {
  const char* name;
  CoordinateKind kind;
};
constexpr UnitInfo kUnits[] = {{"rad", CoordinateKind::kAngle},
                               {"deg", CoordinateKind::kAngle},
                               {"m", CoordinateKind::kLength},
                               {"cm", CoordinateKind::kLength},
                               {"mm", CoordinateKind::kLength}};

std::string text_between(const SourceManager& sources, const Token& first, const Token& last) {
  return std::string(sources.text(first.range.begin.file)
                         .substr(first.range.begin.offset, last.range.end - first.range.begin.offset));
}

}  // namespace

std::optional<JointCoordinates> parse_joint_coordinates(const robot::RobotModel& model,
                                                        const SourceManager& sources, FileId file,
                                                        DiagnosticEngine& diags) {
  const std::size_t errors_before = diags.error_count();
  JointCoordinates coords(model);
  std::vector<SourceRange> defined(static_cast<std::size_t>(model.dof()));
  const std::vector<std::string> joint_names =
      detail::names_of(model.joints(), [](const robot::Joint& j) { return j.name; });
  for (const std::vector<Token>& line : detail::lex_lines(sources, file, diags)) {
    const Token& name = line.front();
    if (name.kind != Token::Kind::kIdentifier) {
      diags.error("syntax-error", name.range, "expected a joint name");
      continue;
    }
    const int joint = model.find_joint(name.text);
    if (joint < 0) {
      auto d = diags.error("unknown-joint", name.range,
                           "robot '" + model.name() + "' has no joint '" + name.text + "'");
      if (auto s = closest_spelling(name.text, joint_names)) d.note("did you mean '" + *s + "'?");
      continue;
    }
    const auto u = static_cast<std::size_t>(joint);
    if (defined[u].valid()) {
      diags.error("duplicate-joint", name.range, "joint '" + name.text + "' is given twice")
          .note(defined[u], "first given here");
      continue;
    }
    if (line.size() < 2 || !line[1].is(":")) {
      diags.error("syntax-error", line.size() < 2 ? detail::end_of(line) : line[1].range,
                  "expected ':' after the joint name");
      continue;
    }
    const std::string variable = JointCoordinates::variable_name(model.joints()[u].type);
    JointChart chart;
    ExpressionParser parser(line, 2, variable, name.text, diags);
    if (!parser.parse(chart.f)) continue;
    std::size_t pos = parser.position();
    chart.text = text_between(sources, line[2], line[pos - 1]);
    chart.where = SourceRange::join(line[2].range, line[pos - 1].range);
    if (pos >= line.size() || !line[pos].is("[")) {
      diags.error("syntax-error", pos < line.size() ? line[pos].range : detail::end_of(line),
                  "expected '[' and the unit of the coordinate")
          .note("units: rad, deg, m, cm, mm");
      continue;
    }
    ++pos;
    if (pos >= line.size() || line[pos].kind != Token::Kind::kIdentifier) {
      diags.error("syntax-error", pos < line.size() ? line[pos].range : detail::end_of(line),
                  "expected a unit");
      continue;
    }
    const UnitInfo* unit = nullptr;
    for (const UnitInfo& candidate : kUnits) {
      if (line[pos].text == candidate.name) unit = &candidate;
    }
    if (unit == nullptr) {
      diags.error("unknown-unit", line[pos].range, "unknown unit '" + line[pos].text + "'")
          .note("units: rad, deg, m, cm, mm");
      continue;
    }
    chart.unit = unit->name;
    chart.kind = unit->kind;
    ++pos;
    if (pos >= line.size() || !line[pos].is("]")) {
      diags.error("syntax-error", pos < line.size() ? line[pos].range : detail::end_of(line),
                  "expected ']'");
      continue;
    }
    if (++pos < line.size()) {
      diags.error("syntax-error", line[pos].range, "unexpected '" + line[pos].text + "' after the unit");
      continue;
    }
    defined[u] = name.range;
    coords.set_chart(joint, std::move(chart));
  }
  if (diags.error_count() > errors_before) return std::nullopt;
  return coords;
}

}  // namespace bondc::dexterity
