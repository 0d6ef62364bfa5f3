#pragma once
/// @file
/// Resolved expressions of the bond-graph IR: every name is bound to a
/// parameter, input, state, the time or a port variable of its element.
/// Constitutive laws (energies H(x), resistor laws e = phi(f), moduli r(q))
/// are stored in this form; the equation pass differentiates them.

#include <string>
#include <string_view>
#include <vector>

#include "support/source_manager.h"

namespace bondc::ir {

struct Expr {
  enum class Kind {
    kNumber,   // number
    kParam,    // parameter `index`
    kInput,    // input signal `index`
    kState,    // state of element `index`
    kTime,     // t
    kEffort,   // effort on the port of element `index` (resistor laws)
    kFlow,     // flow on the port of element `index` (resistor laws)
    kUnary,    // op args[0]
    kBinary,   // args[0] op args[1]
    kCall,     // function(args)
    kIndex,    // args[0][args[1]]
    kList,     // [args...]
  };
  Kind kind = Kind::kNumber;
  int index = -1;
  double number = 0.0;
  /// kCall: the built-in's name (Builtin::name); a start marker (below).
  /// Always static storage, so that the many nodes of a large model carry
  /// no string of their own.
  std::string_view function;
  std::vector<Expr> args;
  SourceRange range;
  char op = 0;

  static Expr constant(double value, SourceRange range = {}) {
    Expr e;
    e.number = value;
    e.range = range;
    return e;
  }
  /// `start.x` (y, z) in a CartesianSpring's position: a number, its
  /// frame's position at the robot's q0 in metres, marked by `function` =
  /// "start.x" so that the unit check gives it its unit.
  static constexpr std::string_view kStartPrefix = "start.";
  static constexpr std::string_view kStartMarkers[3] = {"start.x", "start.y", "start.z"};
  bool is_start_position() const { return kind == Kind::kNumber && function.rfind(kStartPrefix, 0) == 0; }
  /// True when the expression depends on something that varies in time
  /// (a state, an input, t or a port variable): a modulation.
  bool is_signal() const;
};

/// The built-in functions and their arity (-1: any number >= 1).
struct Builtin {
  const char* name;
  int arity;
};
const Builtin* find_builtin(std::string_view name);
/// All built-in names, for "did you mean" suggestions.
std::vector<std::string> builtin_names();

}  // namespace bondc::ir
