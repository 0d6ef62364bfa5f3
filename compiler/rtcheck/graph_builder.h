#pragma once
/// @file
/// Builds the call graph (call_graph.h) of one translation unit from its
/// Clang AST: every function reachable from the entry points whose body is
/// visible (inline functions, template instantiations, the standard library
/// and Eigen), walked once each, with implicit calls made explicit.

#include <map>
#include <string>
#include <unordered_map>

#include <clang/AST/ASTContext.h>
#include <clang/AST/Decl.h>

#include "rtcheck/call_graph.h"

namespace bondc::rtcheck {

/// Turns Clang source locations into printed ones (relative to the working
/// directory when below it), caching per file.
class Locator {
 public:
  explicit Locator(const clang::SourceManager& sm) : sm_(sm) {}
  Location operator()(clang::SourceLocation loc);
  /// Outside system headers (where the user can fix things).
  bool user_code(clang::SourceLocation loc) const;

 private:
  const clang::SourceManager& sm_;
  std::unordered_map<std::string, std::string> printed_;
};

/// The name rules and entry patterns see: qualified, no template
/// arguments, no inline or anonymous namespaces.
std::string plain_name(const clang::NamedDecl& decl);

/// Walks function bodies from the entry points.
class GraphBuilder {
 public:
  GraphBuilder(clang::ASTContext& context, Locator& locate);

  /// Adds an entry point (a function with a body, not a template).
  void add_entry(const clang::FunctionDecl& function);

  /// Walks everything reachable and returns the graph.
  CallGraph build();

 private:
  int node(const clang::FunctionDecl& definition);
  void walk_function(const clang::FunctionDecl& definition);
  void walk(const clang::Stmt* s);
  void on_call(const clang::CallExpr& e);
  void on_construct(const clang::CXXConstructExpr& e);
  void on_var(const clang::VarDecl& var);
  void call(const clang::FunctionDecl& callee, clang::SourceLocation where);
  void destroy(clang::QualType type, clang::SourceLocation where);
  void hazard(Category c, std::string what, std::string label, clang::SourceLocation where);
  clang::PrintingPolicy policy() const;
  std::string display_name(const clang::FunctionDecl& f) const;
  std::string type_name(clang::QualType t) const;

  clang::ASTContext& context_;
  Locator& locate_;
  CallGraph graph_;
  std::map<const clang::FunctionDecl*, int> ids_;  // by canonical declaration
  std::vector<const clang::FunctionDecl*> pending_;
  int current_ = -1;  // the function being walked
};

}  // namespace bondc::rtcheck
