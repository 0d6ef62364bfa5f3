#pragma once
/// @file
/// The abstract syntax tree of one .bg file, as written by the user. Names are
/// not resolved here (that is elaboration's job); every node keeps the source
/// range it was parsed from. Expression and unit nodes live in the module's
/// arena and refer to the source text by views into the SourceManager's
/// buffers (which outlive every module).

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "support/arena.h"
#include "support/huge_pages.h"
#include "support/source_manager.h"
#include "support/units.h"

namespace bondc::ast {

struct Expr {
  enum class Kind {
    kNumber,  // number
    kName,    // name
    kMember,  // name.member (a state of another element)
    kCall,    // name(args)
    kUnary,   // op args[0]    (op is '-' or '+')
    kBinary,  // args[0] op args[1]  (op in + - * / ^)
    kIndex,   // args[0][args[1]]
    kList,    // [args...]  (vector, or matrix when the elements are lists)
    kError,   // placeholder after a syntax error
  };
  Kind kind = Kind::kError;
  char op = 0;  // next to kind: a model has hundreds of thousands of nodes
  double number = 0.0;
  std::string_view name;    // kName, kMember (the element), kCall (the function)
  std::string_view member;  // kMember
  std::span<Expr* const> args;  // in the arena too
  SourceRange range;
  int height = 1;  // longest path to a leaf; bounded by the parser
};
using ExprPtr = Expr*;  ///< owned by the module's arena

/// A unit expression such as N*s/m or kg*m^2.
struct UnitExpr {
  enum class Kind { kSymbol, kOne, kMul, kDiv, kPow };
  Kind kind = Kind::kOne;
  std::string_view symbol;
  Rational power;  // kPow
  UnitExpr* lhs = nullptr;
  UnitExpr* rhs = nullptr;
  SourceRange range;
};
using UnitExprPtr = UnitExpr*;  ///< owned by the module's arena

struct Name {
  std::string text;
  SourceRange range;
};

/// `state NAME: UNIT [= initial];` or `NAME = expr;` inside an element body.
struct Field {
  bool is_state = false;
  Name name;
  UnitExprPtr unit = nullptr;  // states only
  ExprPtr value = nullptr;     // may be null for a state without initial value
  SourceRange range;
};

struct Param {
  Name name;
  UnitExprPtr unit = nullptr;
  ExprPtr value = nullptr;
  ExprPtr lower = nullptr, upper = nullptr;  // both or neither
  SourceRange range;
};

struct Input {
  Name name;
  UnitExprPtr unit = nullptr;
  SourceRange range;
};

enum class PortCausality { kFree, kEffortIn, kFlowIn };

struct Port {
  Name name;
  std::optional<int> dim;
  PortCausality causality = PortCausality::kFree;
  SourceRange range;
};

/// An element (type is an element kind) or a submodel instance (type names
/// a model). Which one is decided during elaboration.
struct Declaration {
  Name type;
  Name name;
  std::optional<int> dim;
  SourceRange dim_range;
  std::vector<Field> fields;
  SourceRange range;
};

/// `ROBOT.frame("link"[, offset][, via = JUNCTION])`, a bond end on a robot.
struct Frame {
  std::string link;
  ExprPtr offset = nullptr;
  Name via;  // the joint junction the frame hangs on; empty when not given
};

struct Endpoint {
  Name node;   // element, instance or port name
  Name port;   // empty, or the port of an instance / two-port element
  /// Set for node.frame(...) only, which few bonds are: kept out of line,
  /// since a model has as many ends as twice its bonds.
  std::unique_ptr<Frame> frame;
  SourceRange range;
};

struct Bond {
  Name name;  // empty when unnamed
  std::vector<Endpoint> chain;  // at least two; one bond per hop
  SourceRange range;
};

/// Reserved: `robot NAME = urdf("file") [{ fields }]`.
struct Robot {
  Name name;
  std::string urdf_path;
  SourceRange path_range;
  std::vector<Field> fields;
  SourceRange range;
};

/// Reserved: `guard KIND NAME { fields }` (energy tanks).
struct Guard {
  Name kind;
  Name name;
  std::vector<Field> fields;
  SourceRange range;
};

struct Model {
  Name name;
  std::vector<Param> params;
  std::vector<Input> inputs;
  std::vector<Port> ports;
  // The two lists that grow with the model: on huge pages when large.
  std::vector<Declaration, HugePageAllocator<Declaration>> declarations;
  std::vector<Bond, HugePageAllocator<Bond>> bonds;
  std::vector<Robot> robots;
  std::vector<Guard> guards;
  SourceRange range;
};

struct Import {
  std::string path;  // as written
  SourceRange range;
};

/// One parsed file.
struct Module {
  FileId file = kNoFile;
  std::vector<Import> imports;
  std::vector<Model> models;
  Arena arena;  ///< owns the expression and unit nodes
};

}  // namespace bondc::ast
