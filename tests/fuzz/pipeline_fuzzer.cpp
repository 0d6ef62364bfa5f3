// libFuzzer target for the passes behind the parser: the input bytes choose
// a well-formed model (a library submodel and a top model with parameters
// and ranges, inputs, every element kind with laws drawn from a small
// expression grammar, bonds among them, overrides), so that nearly every run
// reaches elaboration, units, causality, equations and passivity, which raw
// bytes (bondc_parser_fuzzer) seldom get past the parser to. Crashes,
// sanitizer reports, hangs and stack exhaustion are bugs; the verdict's
// soundness is the property test's (tests/property).

#include <fuzzer/FuzzedDataProvider.h>

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "driver/pipeline.h"
#include "emit/passivity_report.h"

namespace {

class ModelWriter {
 public:
  explicit ModelWriter(FuzzedDataProvider& in) : in_(in) {}

  std::string program() {
    std::string lib = model("Lib", true);
    std::string top = model("Top", false);
    return lib + top;
  }

 private:
  template <typename T>
  const T& pick(const std::vector<T>& v) {
    return v[in_.ConsumeIntegralInRange<std::size_t>(0, v.size() - 1)];
  }

  std::string number() {
    static const std::vector<std::string> kNumbers = {"0", "1", "2", "0.5", "-1", "1e-3", "1e3", "3.25", "-0.1"};
    return pick(kNumbers);
  }

  // An expression over `names` (parameters, inputs, the own state or port
  // variables, t) of depth at most `depth`.
  std::string expr(const std::vector<std::string>& names, int depth) {
    int choice = in_.ConsumeIntegralInRange(0, depth > 0 ? 7 : 1);
    switch (choice) {
      case 0: return number();
      case 1: return names.empty() ? number() : pick(names);
      case 2: return "-" + expr(names, depth - 1);
      case 3: return "(" + expr(names, depth - 1) + " + " + expr(names, depth - 1) + ")";
      case 4: return expr(names, depth - 1) + " * " + expr(names, depth - 1);
      case 5: return "(" + expr(names, depth - 1) + ") / (" + expr(names, depth - 1) + ")";
      case 6: return "(" + expr(names, depth - 1) + ")^" + pick(std::vector<std::string>{"2", "3", "0.5", "-1"});
      default: {
        static const std::vector<std::string> kFns = {"sin", "cos", "exp", "sqrt", "abs", "tanh", "log"};
        return pick(kFns) + "(" + expr(names, depth - 1) + ")";
      }
    }
  }

  std::string unit() {
    static const std::vector<std::string> kUnits = {"", ": N", ": m", ": kg", ": N/m", ": N*s/m", ": 1", ": s", ": V"};
    return pick(kUnits);
  }

  std::string model(const std::string& name, bool library) {
    std::ostringstream m;
    m << "model " << name << " {\n";
    std::vector<std::string> params, values;
    int n_params = in_.ConsumeIntegralInRange(0, 4);
    for (int i = 0; i < n_params; ++i) {
      std::string p = "p" + std::to_string(i);
      m << "  param " << p << unit() << " = " << (params.empty() || in_.ConsumeBool() ? number() : expr(params, 1));
      if (in_.ConsumeBool()) m << " in [" << number() << ", " << pick(std::vector<std::string>{"1", "10", "inf"}) << "]";
      m << ";\n";
      params.push_back(p);
    }
    values = params;
    if (in_.ConsumeBool()) {
      m << "  input u" << unit() << ";\n";
      values.push_back("u");
    }
    std::vector<std::string> nodes;
    if (library) {
      m << "  port a;\n  port b;\n";
      nodes = {"a", "b"};
    }
    int n_elements = in_.ConsumeIntegralInRange(1, 8);
    for (int i = 0; i < n_elements; ++i) {
      std::string el = "x" + std::to_string(i);
      std::vector<std::string> own = values;
      own.push_back("t");
      switch (in_.ConsumeIntegralInRange(0, 10)) {
        case 0: m << "  Se " << el << " { e = " << expr(own, 2) << "; }\n"; break;
        case 1: m << "  Sf " << el << " { f = " << expr(own, 2) << "; }\n"; break;
        case 2:
        case 3: {
          own.push_back("q");
          m << "  " << (in_.ConsumeBool() ? "C" : "I") << " " << el << " { state q" << unit() << " = " << number()
            << "; H = " << expr(own, 3) << "; }\n";
          break;
        }
        case 4: {
          bool effort = in_.ConsumeBool();
          own.push_back(effort ? "f" : "e");
          m << "  R " << el << " { " << (effort ? "e" : "f") << " = " << expr(own, 3) << "; }\n";
          break;
        }
        case 5: m << "  " << (in_.ConsumeBool() ? "TF" : "GY") << " " << el << " { r = " << expr(params, 1) << "; }\n"; break;
        case 6: m << "  " << (in_.ConsumeBool() ? "MTF" : "MGY") << " " << el << " { r = " << expr(own, 2) << "; }\n"; break;
        case 7: m << "  0 " << el << ";\n"; break;
        case 8: m << "  1 " << el << ";\n"; break;
        case 9:
          if (!library) {
            m << "  Lib " << el;
            if (in_.ConsumeBool()) m << " { p0 = " << (values.empty() ? number() : expr(params, 1)) << "; }";
            m << ";\n";
            nodes.push_back(el + ".a");
            nodes.push_back(el + ".b");
            continue;
          }
          [[fallthrough]];
        default: m << "  1 " << el << ";\n"; break;
      }
      nodes.push_back(el);
    }
    int n_bonds = in_.ConsumeIntegralInRange(0, 12);
    for (int i = 0; i < n_bonds && nodes.size() > 1; ++i) {
      m << "  bond " << pick(nodes);
      int hops = in_.ConsumeIntegralInRange(1, 3);
      for (int h = 0; h < hops; ++h) m << " -> " << pick(nodes);
      m << ";\n";
    }
    m << "}\n";
    return m.str();
  }

  FuzzedDataProvider& in_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  std::string text = ModelWriter(in).program();
  bondc::Compilation c(20);
  bondc::PipelineOptions options;
  options.last = bondc::Stage::kPassivity;
  bondc::run_pipeline(c, "fuzz.bg", options, text);
  std::ostringstream sink;
  c.diags.print(sink);
  if (c.graph && c.equations && c.passivity)
    bondc::write_passivity_text(sink, c.sources, *c.graph, *c.equations, *c.passivity);
  return 0;
}
