#pragma once
// A straight-line code recorder for the robot code generator (internal).
//
// The generator runs the kinematics and dynamics algorithms once on symbolic
// scalars. Each scalar is either a folded constant or a named temporary; every
// operation is a linear combination of products, with constants folded, zero
// terms dropped, unit coefficients elided and repeated expressions shared
// (CasADi-style common subexpression elimination). The result is the unrolled,
// specialised code that RobCoGen writes by hand-derived templates.

#include <array>
#include <string>
#include <unordered_map>
#include <vector>

namespace bondc::robot::detail {

/// A symbolic scalar: the constant `value` when id < 0, otherwise
/// `value` * temporary number id (so negation and scaling need no code).
struct Sym {
  int id = -1;
  double value = 0.0;
  [[nodiscard]] bool is_const() const noexcept { return id < 0; }
};

/// A constant scalar.
[[nodiscard]] inline Sym constant(double v) noexcept { return Sym{-1, v}; }

/// One term coef * a * b of a linear combination.
struct Term {
  double coef = 1.0;
  Sym a = constant(1.0);
  Sym b = constant(1.0);
};

/// Formats a double as the shortest C++ literal that reads back exactly.
[[nodiscard]] std::string format_double(double v);

/// Records straight-line code for one generated function.
class Tape {
 public:
  /// Declares `const double NAME = EXPR;` for an input-derived value.
  Sym input(const std::string& name, const std::string& expr);
  /// Returns constant + sum of terms, emitting a temporary if not trivial.
  Sym lin(double constant_part, const std::vector<Term>& terms);
  /// The C++ text of a scalar (a literal or a temporary's name). Marks the
  /// temporary as an output, so code() keeps it and what it depends on.
  [[nodiscard]] std::string ref(Sym s);
  /// Adds a comment line (at the current point of the code).
  void comment(const std::string& text);
  /// The recorded lines that outputs (ref() calls so far) depend on, each
  /// indented by `indent` spaces; dead temporaries and comments introducing
  /// nothing are dropped.
  [[nodiscard]] std::string code(int indent) const;

 private:
  struct Line {
    int id;  // temporary defined by the line, -1 for a comment
    std::string text;
    std::vector<int> deps;
  };
  std::vector<std::string> names_;
  std::vector<Line> lines_;
  std::vector<bool> output_;
  std::unordered_map<std::string, int> cse_;
};

// Convenience arithmetic on Sym, all through Tape::lin.
[[nodiscard]] inline Sym add(Tape& t, Sym a, Sym b) { return t.lin(0.0, {{1.0, a}, {1.0, b}}); }
[[nodiscard]] inline Sym sub(Tape& t, Sym a, Sym b) { return t.lin(0.0, {{1.0, a}, {-1.0, b}}); }
[[nodiscard]] inline Sym mul(Tape& t, Sym a, Sym b) { return t.lin(0.0, {{1.0, a, b}}); }

using V3 = std::array<Sym, 3>;
using M3 = std::array<V3, 3>;  // row-major: m[row][col]

/// A symbolic rigid transform a_H_b = (R, p).
struct SE3S {
  M3 R;
  V3 p;
};

[[nodiscard]] V3 cv3(double x, double y, double z);
[[nodiscard]] V3 v_add(Tape& t, const V3& a, const V3& b);
[[nodiscard]] V3 v_sub(Tape& t, const V3& a, const V3& b);
[[nodiscard]] V3 v_scale(Tape& t, Sym s, const V3& a);
[[nodiscard]] V3 v_cross(Tape& t, const V3& a, const V3& b);
[[nodiscard]] Sym v_dot(Tape& t, const V3& a, const V3& b);
[[nodiscard]] V3 m_mul_v(Tape& t, const M3& m, const V3& v);
[[nodiscard]] V3 m_tmul_v(Tape& t, const M3& m, const V3& v);  // m^T v
[[nodiscard]] M3 m_mul_m(Tape& t, const M3& a, const M3& b);
[[nodiscard]] SE3S se3_mul(Tape& t, const SE3S& a, const SE3S& b);

}  // namespace bondc::robot::detail
