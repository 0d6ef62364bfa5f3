// libFuzzer target: any byte string goes through the whole front end
// (lexer, parser, imports, elaboration, units, causality) and every output
// (diagnostics, causality JSON, DOT). Crashes, sanitizer reports, hangs and
// stack exhaustion are bugs. Seed corpus: models/bondgraphs and
// tests/diagnostics.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "driver/pipeline.h"
#include "emit/causality_report.h"
#include "emit/dot_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bondc::Compilation c(20);
  c.sources.set_max_file_size(std::uintmax_t{1} << 20);
  bondc::run_pipeline(c, "fuzz.bg", {}, std::string(reinterpret_cast<const char*>(data), size));
  std::ostringstream sink;
  c.diags.print(sink);
  if (c.graph) bondc::write_dot(sink, *c.graph, c.causality ? &*c.causality : nullptr);
  if (c.graph && c.causality) bondc::write_causality_json(sink, *c.graph, *c.causality);
  return 0;
}
