#pragma once
// Helpers shared by the test suites: compile a model from a string and look
// at what the compiler reported.

#include <algorithm>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bg_files.h"
#include "driver/pipeline.h"

namespace bondc::testing {

inline std::unique_ptr<Compilation> compile(const std::string& text, Stage last = Stage::kCausality,
                                            const std::string& name = "test.bg", std::size_t error_limit = 0) {
  auto c = std::make_unique<Compilation>(error_limit);
  PipelineOptions options;
  options.last = last;
  run_pipeline(*c, name, options, text);
  return c;
}

/// The codes of all errors and warnings, in order.
inline std::vector<std::string> codes(const Compilation& c) {
  std::vector<std::string> out;
  for (const Diagnostic& d : c.diags.diagnostics()) out.push_back(d.code);
  return out;
}

/// Everything the engine would print.
inline std::string rendered(const Compilation& c) {
  std::ostringstream s;
  c.diags.print(s);
  return s.str();
}

/// The bundled models: the stems in models/bondgraphs and, prefixed with
/// "robots/" and "controllers/", those in models/bondgraphs/robots and
/// models/bondgraphs/controllers (paths without ".bg").
inline std::vector<std::string> bundled_models() {
  std::vector<std::string> names = bg_files_in("models/bondgraphs");
  for (const char* dir : {"robots", "controllers"})
    for (const std::string& m : bg_files_in(std::string("models/bondgraphs/") + dir)) names.push_back(dir + ("/" + m));
  return names;
}

/// A test name for a bundled model's path ("robots/iiwa_free" -> "robots_iiwa_free").
inline std::string test_name(std::string path) {
  std::replace(path.begin(), path.end(), '/', '_');
  return path;
}

/// A DC motor: voltage source, coil, gyrator (torque constant), rotor.
inline const char* const kDcMotor = R"(model Motor {
  param kt: N*m/A = 0.1; param L: H = 1; param J: kg*m^2 = 1;
  input u: V;
  Se src { e = u; }
  I coil { state phi: Wb; H = phi^2 / (2*L); }
  GY g { r = kt; }
  I rotor { state p: N*m*s; H = p^2 / (2*J); }
  1 i; 1 w;
  bond src -> i; bond i -> coil; bond i -> g -> w; bond w -> rotor;
})";

/// Index of the element with this name, or -1.
inline int element(const ir::Graph& g, const std::string& name) {
  for (std::size_t i = 0; i < g.elements.size(); ++i)
    if (g.elements[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace bondc::testing
