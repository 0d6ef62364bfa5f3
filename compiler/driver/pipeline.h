#pragma once
/// @file
/// The compiler pipeline as a sequence of named stages over one
/// compilation: load (lex, parse, imports) -> elaborate -> units ->
/// causality -> equations -> passivity (on request). It stops after the first stage that reported errors, since
/// later stages would only report consequences.

#include <optional>
#include <string>

#include "analysis/causality.h"
#include "equations/equations.h"
#include "ir/elaborate.h"
#include "ir/graph.h"
#include "parse/module_loader.h"
#include "passivity/verify.h"
#include "support/diagnostics.h"
#include "symbolic/symbols.h"

namespace bondc {

enum class Stage { kParse, kElaborate, kUnits, kCausality, kEquations, kPassivity };

struct PipelineOptions {
  std::string top;             ///< --top: the model to analyse
  std::size_t error_limit = 20;  ///< 0 = unlimited
  Stage last = Stage::kCausality;
};

/// Everything one run of the compiler produced. Not copyable: the
/// diagnostics engine refers to the source manager.
struct Compilation {
  explicit Compilation(std::size_t error_limit = 20) : diags(sources, error_limit) {}
  Compilation(const Compilation&) = delete;
  Compilation& operator=(const Compilation&) = delete;

  SourceManager sources;
  DiagnosticEngine diags;
  LoadedProgram program;  ///< the syntax trees; released once elaborated
  std::optional<ir::Graph> graph;
  std::optional<Causality> causality;
  std::optional<symbolic::Symbols> symbols;
  std::optional<equations::Equations> equations;
  std::optional<passivity::Report> passivity;
  bool ok() const { return !diags.has_errors(); }
};

/// Runs the stages on the file at `path` (or on `text`, when given, shown
/// under the name `path`). Returns true when no stage reported an error.
bool run_pipeline(Compilation& c, const std::string& path, const PipelineOptions& options,
                  const std::optional<std::string>& text = std::nullopt);

}  // namespace bondc
