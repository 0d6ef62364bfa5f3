#pragma once
/// @file
/// Lowering of IR expressions to GiNaC. Every value is a matrix (a scalar is
/// 1x1, a vector n x 1), so multibond laws (dot(p, p) / (2*m), a damping
/// matrix times f, m * g * [0, -1]) lower with the same rules as scalars.

#include <functional>
#include <optional>
#include <string>

#include <ginac/ginac.h>

#include "ir/expr.h"
#include "symbolic/symbols.h"

namespace bondc::symbolic {

/// sign(x): -1, 0 or 1; its derivative is taken as 0 (it is piecewise constant).
DECLARE_FUNCTION_1P(sign)
/// min(a, b) and max(a, b), differentiated piecewise.
DECLARE_FUNCTION_2P(min)
DECLARE_FUNCTION_2P(max)

struct LowerContext {
  const Symbols* symbols = nullptr;
  /// The port effort (`e`) or flow (`f`) of `element` as an n x 1 matrix;
  /// needed for resistor laws only.
  std::function<GiNaC::matrix(int element, bool effort)> port;
};

struct Lowered {
  std::optional<GiNaC::matrix> value;
  std::string error;  ///< why lowering failed (a shape mismatch), when !value
  SourceRange where;  ///< the sub-expression at fault
};

Lowered lower(const ir::Expr& expr, const LowerContext& cx);

/// A 1x1 matrix as its scalar.
inline GiNaC::ex scalar(const GiNaC::matrix& m) { return m(0, 0); }
inline bool is_scalar(const GiNaC::matrix& m) { return m.rows() == 1 && m.cols() == 1; }
/// The sum of `terms`, built at once: adding n terms one by one rebuilds the
/// sum each time, O(n^2) for the dot product or the power of a 4096-multibond.
inline GiNaC::ex sum(const GiNaC::exvector& terms) { return GiNaC::dynallocate<GiNaC::add>(terms); }

}  // namespace bondc::symbolic
