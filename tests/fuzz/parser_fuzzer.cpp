// libFuzzer target: any byte string goes through the whole front end
// (lexer, parser, imports, elaboration, units, causality; the equation pass,
// passivity verification and code generation on graphs of up to 64
// elements, which keeps each run short) and every output (diagnostics,
// causality JSON, DOT, equations, the passivity report). Crashes, sanitizer reports, hangs and
// stack exhaustion are bugs. Seed corpus: models/bondgraphs and
// tests/diagnostics.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "codegen/model_codegen.h"
#include "driver/pipeline.h"
#include "emit/equations_report.h"
#include "emit/causality_report.h"
#include "emit/dot_writer.h"
#include "emit/passivity_report.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bondc::Compilation c(20);
  c.sources.set_max_file_size(std::uintmax_t{1} << 20);
  bondc::run_pipeline(c, "fuzz.bg", {}, std::string(reinterpret_cast<const char*>(data), size));
  std::ostringstream sink;
  c.diags.print(sink);
  if (c.graph) bondc::write_dot(sink, *c.graph, c.causality ? &*c.causality : nullptr);
  if (c.graph && c.causality) bondc::write_causality_json(sink, *c.graph, *c.causality);
  if (c.ok() && c.graph && c.causality && c.graph->elements.size() <= 64) {
    bondc::symbolic::Symbols symbols(*c.graph);
    auto eq = bondc::equations::derive_equations(*c.graph, *c.causality, symbols, c.diags);
    if (eq) {
      bondc::write_equations_json(sink, *c.graph, *eq);
      bondc::write_passivity_text(sink, c.sources, *c.graph, *eq,
                                  bondc::passivity::verify_passivity(*c.graph, symbols, *eq));
      bondc::codegen::ModelCodegenOptions o;
      o.stem = "fuzz";
      sink << bondc::codegen::generate_model(*c.graph, *eq, o).source;
    }
    c.diags.print(sink);
  }
  return 0;
}
