#pragma once
/// @file
/// Prints GiNaC expressions as C++ with common subexpressions shared: a
/// subexpression that occurs more than once among the outputs of one
/// function becomes a `const double tN` computed once, in dependency order
/// (as CasADi's generated code reads). Powers become products or std::sqrt
/// where exact, quotients stay quotients.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <ginac/ginac.h>

namespace bondc::codegen {

class CppExprWriter {
 public:
  /// `symbol_text` gives the C++ spelling of a symbol ("x[0]", "p_.k");
  /// an empty string means the symbol has none (a bug in the caller, which
  /// `unbound()` reports).
  /// Temporaries are named `temp_prefix` 0, 1, ...
  explicit CppExprWriter(std::function<std::string(const GiNaC::symbol&)> symbol_text,
                         std::string temp_prefix = "t");

  /// Adds `target = value;` to the function body.
  void assign(const std::string& target, const GiNaC::ex& value);
  /// Adds `return value;` (at most once, last).
  void ret(const GiNaC::ex& value);

  /// The body: temporaries first, then the assignments, each line indented.
  std::string body(const std::string& indent);
  /// Symbols met without a C++ spelling.
  const std::vector<std::string>& unbound() const { return unbound_; }

 private:
  void count(const GiNaC::ex& e);
  std::string text(const GiNaC::ex& e, std::vector<std::string>& lines);
  std::string print(const GiNaC::ex& e, std::vector<std::string>& lines);

  std::function<std::string(const GiNaC::symbol&)> symbol_text_;
  std::string temp_prefix_;
  std::vector<std::pair<std::string, GiNaC::ex>> outputs_;  // target ("" = return), value
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> uses_;
  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> temps_;
  std::vector<std::string> unbound_;
};

/// A double literal that reads back exactly ("0.5", "1e-05", "2.0").
std::string double_literal(double v);

}  // namespace bondc::codegen
