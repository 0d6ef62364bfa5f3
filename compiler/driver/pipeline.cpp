#include "driver/pipeline.h"

#include "analysis/unit_check.h"

namespace bondc {

bool run_pipeline(Compilation& c, const std::string& path, const PipelineOptions& options,
                  const std::optional<std::string>& text) {
  c.program = text ? load_program_from_text(path, *text, c.sources, c.diags)
                   : load_program(path, c.sources, c.diags);
  if (c.diags.has_errors() || c.program.root < 0 || options.last == Stage::kParse) return c.ok();

  ElaborateOptions elaborate_options;
  elaborate_options.top = options.top;
  c.graph = elaborate(c.program, c.diags, elaborate_options);
  // The IR holds all that later stages need (with source ranges into
  // c.sources): release the syntax trees before the analyses allocate theirs.
  std::vector<ast::Module>().swap(c.program.modules);
  if (!c.graph || c.diags.has_errors() || options.last == Stage::kElaborate) return c.ok() && c.graph;

  check_units(*c.graph, c.diags);
  if (c.diags.has_errors() || options.last == Stage::kUnits) return c.ok();

  c.causality = assign_causality(*c.graph, c.diags);
  if (c.diags.has_errors() || options.last == Stage::kCausality) return c.ok();

  c.symbols.emplace(*c.graph);
  c.equations = equations::derive_equations(*c.graph, *c.causality, *c.symbols, c.diags);
  if (!c.ok() || !c.equations || options.last == Stage::kEquations) return c.ok() && c.equations;

  c.passivity = passivity::verify_passivity(*c.graph, *c.symbols, *c.equations);
  return true;
}

}  // namespace bondc
