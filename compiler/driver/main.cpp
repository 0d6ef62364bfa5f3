// bondc: the command-line driver. Each command runs the pipeline up to the
// stage it needs and prints its result; diagnostics go to stderr.
// Exit codes: 0 success, 1 errors in the input, 2 wrong usage.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "driver/analyze_command.h"
#include "driver/simulate_command.h"
#include "driver/pipeline.h"
#include "emit/causality_report.h"
#include "emit/dot_writer.h"
#include "codegen/controller_abi_wrapper.h"
#include "codegen/controller_codegen.h"
#include "driver/model_cache.h"
#include "codegen/model_codegen.h"
#include "emit/equations_report.h"
#include "emit/passivity_report.h"
#include "support/install_layout.h"
#include "support/read_file.h"

namespace {

namespace fs = std::filesystem;
using bondc::Compilation;
using bondc::PipelineOptions;

constexpr int kOk = 0;
constexpr int kUserError = 1;
constexpr int kUsage = 2;

const char* const kMainHelp =
    "usage: bondc <command> [options] FILE\n"
    "\n"
    "bondc compiles port-Hamiltonian bond graphs written in the .bg language.\n"
    "\n"
    "commands:\n"
    "  check FILE              parse and check a model (names, ports, dimensions,\n"
    "                          units, causality); silent when all is well\n"
    "  causality FILE [--json] assign causality (SCAP) and print it\n"
    "  dot FILE -o OUT         draw the bond graph (.dot, .svg, .png, .pdf)\n"
    "  equations FILE [--json] derive the port-Hamiltonian equations (or the DAE)\n"
    "  passivity FILE [--json] [--require-passive]\n"
    "                          verify passivity with respect to the external ports\n"
    "  generate FILE -o DIR    generate C++ (a header and a source) for the model\n"
    "  simulate FILE --t-end T --dt-out H --out CSV\n"
    "                          simulate the generated code with SUNDIALS\n"
    "  analyze ROBOT --q VALUES\n"
    "                          dexterity and task conflicts of a URDF robot\n"
    "  report [PATH...] [-o DIR]\n"
    "                          check, analyse and draw every model in the given\n"
    "                          files or directories (default models/bondgraphs)\n"
    "  rtcheck FILE... [--entry NAME...] [-- COMPILER-ARGS]\n"
    "                          check that real-time C++ does not allocate, throw,\n"
    "                          block or recurse (runs bondc-rtcheck; see its --help)\n"
    "  experiment [ch3-line|ch3-circle|ch4-collision] [--out DIR] [--duration S]\n"
    "                          closed-loop experiments on the Simbody iiwa: CSV,\n"
    "                          summary and plots (runs bondc-experiment)\n"
    "  run SCENARIO [--out DIR] [--duration S] [--no-cache] [--no-plots]\n"
    "                          a controller model in closed loop on the Simbody\n"
    "                          plant of its URDF, as a scenario file (TOML) says:\n"
    "                          CSV, summary, plots, pass/fail (runs bondc-run)\n"
    "  campaign CAMPAIGN [--out DIR] [--resume|--restart] [--run K] [--no-plots]\n"
    "                          a scenario at many points (lists, grids, draws) on\n"
    "                          the MPI ranks of mpirun/srun: results, limits,\n"
    "                          summary, safety maps (runs bondc-campaign)\n"
    "\n"
    "common options:\n"
    "  --top NAME              analyse model NAME (default: the file's last model)\n"
    "  --error-limit N         stop after N errors (default 20, 0 = no limit)\n"
    "  -h, --help              help for bondc or for one command\n"
    "  --version               print the version\n"
    "\n"
    "exit status: 0 success, 1 errors in the model, 2 wrong usage\n"
    "language reference: dsl/reference.md\n";

const char* const kCheckHelp =
    "usage: bondc check [--top NAME] [--error-limit N] FILE\n"
    "\n"
    "Parses FILE and its imports, elaborates the model (submodels inlined),\n"
    "checks names, port counts, multibond dimensions and units, and assigns\n"
    "causality. Prints diagnostics (clang style) and nothing else.\n";

const char* const kCausalityHelp =
    "usage: bondc causality [--json] [--top NAME] FILE\n"
    "\n"
    "Assigns causality with the Sequential Causality Assignment Procedure and\n"
    "prints, per bond, which end sets the effort (the causal stroke is at the\n"
    "other end), the storage elements in integral and derivative causality and\n"
    "the algebraic loops. --json prints the same as JSON (schema in\n"
    "compiler/emit/causality_report.h).\n";

const char* const kDotHelp =
    "usage: bondc dot [--top NAME] FILE -o OUT\n"
    "\n"
    "Draws the bond graph with its causal strokes. OUT ending in .dot gets the\n"
    "Graphviz source; .svg, .png and .pdf are rendered with Graphviz's dot.\n"
    "Storage in derivative causality is red, algebraic loops are orange,\n"
    "submodel instances are dashed clusters, multibonds are double lines.\n";

const char* const kPassivityHelp =
    "usage: bondc passivity [--json] [--require-passive] [--top NAME] FILE\n"
    "\n"
    "Verifies passivity with respect to the model's external ports (sources\n"
    "and top-level ports): the junction structure is power continuous, every\n"
    "storage energy is bounded below and not modulated from outside its port,\n"
    "every resistor is dissipative (e*f >= 0) over the declared parameter\n"
    "ranges, and no source reads a state. Prints every obstacle with its source\n"
    "location, one line per check, and the verdict: passive, passive-with-guard\n"
    "(a modulated storage is paid from an energy tank) or not-proved. --json\n"
    "prints the same as JSON (schema in compiler/emit/passivity_report.h).\n"
    "\n"
    "exit status: 0 when the model compiles, whatever the verdict; with\n"
    "--require-passive, 1 when the verdict is not-proved.\n";

const char* const kEquationsHelp =
    "usage: bondc equations [--json] [--top NAME] FILE\n"
    "\n"
    "Derives the equations of the model from its causal bond graph: the state\n"
    "and its energy H, the external ports (sources and top-level ports), the\n"
    "port-Hamiltonian form x' = (J - R) dH/dx + (G - P) u, y = (G + P)^T dH/dx\n"
    "+ (M + S) u when every resistor law is linear, and the explicit right-hand\n"
    "sides. Storage in derivative causality and algebraic loops give a DAE,\n"
    "with the reason for each residual. --json prints the same as JSON (schema\n"
    "in compiler/emit/equations_report.h).\n";

const char* const kGenerateHelp =
    "usage: bondc generate [--top NAME] [--expect model|controller]\n"
    "                      [--shared-sources FILE] [--registry-entry] FILE -o DIR\n"
    "\n"
    "Writes DIR/<stem>.h and DIR/<stem>.cpp, <stem> being FILE's name without\n"
    ".bg: a class named after the model with Params (the model's defaults,\n"
    "units in comments), a fixed-size Eigen state, derivatives() (or residual()\n"
    "for a DAE), outputs(), hamiltonian(), port_powers() and dissipated_power(),\n"
    "all noexcept and free of heap allocation, plus the C table of\n"
    "runtime/include/bondc/sim/model_abi.h. Compile with the runtime's include\n"
    "directory and Eigen on the include path. A controller model (one with\n"
    "controller elements) gives DIR/<stem>.h and DIR/<stem>.cpp (its class and\n"
    "step()) and the files its step() needs besides the runtime: its robot's\n"
    "kinematics and dynamics (DIR/bondc_robot_<robot>.h and .cpp, the same for\n"
    "every controller of the robot) and, when it uses them, the kernels for\n"
    "its joint count (DIR/bondc_kernels_<n>.h and .cpp, DIR/bondc_task_kernels.cpp).\n"
    "A program is built from every .cpp in DIR, with DIR and the runtime's\n"
    "headers on the include path. --expect names the kind a build system\n"
    "declared the outputs for; a model of the other kind is an error that says\n"
    "so. --shared-sources FILE also writes FILE, an #include line for each\n"
    "of those shared sources the model needs: they are include-guarded, so a\n"
    "build system that cannot know their names before reading the models\n"
    "compiles them once, through one file including the FILEs of all its\n"
    "controllers (bondc_generate()). --registry-entry also writes, for a\n"
    "controller, DIR/<stem>_registry.cpp: its C interface as an entry of a\n"
    "program's registry (bondc/control/controller_abi_export.h), with the hash\n"
    "of the code generated, so that a program linking it uses it only for a\n"
    "model that still generates that code.\n";

const char* const kReportHelp =
    "usage: bondc report [PATH...] [-o DIR]\n"
    "\n"
    "For every .bg file given (directories: the .bg files directly in them;\n"
    "default models/bondgraphs), runs check and causality and draws an SVG\n"
    "diagram into DIR (default out/diagrams). Prints one line per model, with\n"
    "the codes of its warnings in brackets ('bondc check FILE' shows them in\n"
    "full); the errors of failing models follow the table. Exits 1 if any\n"
    "model has errors.\n";

struct Args {
  std::string command;
  std::vector<std::string> positional;
  std::string output;
  bool json = false;
  bool require_passive = false;
  bool help = false;
  std::string expect;  ///< generate --expect: "model" or "controller", empty for either
  std::string shared_sources;  ///< generate --shared-sources FILE
  bool registry_entry = false;  ///< generate --registry-entry
  PipelineOptions pipeline;
};

int usage_error(const std::string& message, const std::string& command) {
  std::cerr << "bondc: error: " << message << "\n";
  std::cerr << "run 'bondc " << (command.empty() ? "" : command + " ") << "--help' for usage\n";
  return kUsage;
}

// Parses argv; returns kOk or kUsage (after printing why).
int parse_args(int argc, char** argv, Args& args) {
  std::vector<std::string> a(argv + 1, argv + argc);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& s = a[i];
    auto need_value = [&](const char* flag) -> const std::string* {
      if (i + 1 >= a.size()) {
        usage_error(std::string("option '") + flag + "' needs a value", args.command);
        return nullptr;
      }
      return &a[++i];
    };
    if (s == "-h" || s == "--help") {
      args.help = true;
    } else if (s == "--version") {
      args.command = "version";
    } else if (s == "--json") {
      args.json = true;
    } else if (s == "--require-passive") {
      args.require_passive = true;
    } else if (s == "-o" || s == "--output") {
      const std::string* v = need_value("-o");
      if (!v) return kUsage;
      args.output = *v;
    } else if (s == "--expect") {
      const std::string* v = need_value("--expect");
      if (!v) return kUsage;
      if (*v != "model" && *v != "controller")
        return usage_error("--expect takes 'model' or 'controller', not '" + *v + "'", args.command);
      args.expect = *v;
    } else if (s == "--registry-entry") {
      args.registry_entry = true;
    } else if (s == "--shared-sources") {
      const std::string* v = need_value("--shared-sources");
      if (!v) return kUsage;
      args.shared_sources = *v;
    } else if (s == "--top") {
      const std::string* v = need_value("--top");
      if (!v) return kUsage;
      args.pipeline.top = *v;
    } else if (s == "--error-limit") {
      const std::string* v = need_value("--error-limit");
      if (!v) return kUsage;
      try {
        std::size_t pos = 0;
        long n = std::stol(*v, &pos);
        if (pos != v->size() || n < 0) throw std::invalid_argument(*v);
        args.pipeline.error_limit = static_cast<std::size_t>(n);
      } catch (const std::exception&) {
        return usage_error("--error-limit takes a number, not '" + *v + "'", args.command);
      }
    } else if (s.size() > 1 && s[0] == '-') {
      return usage_error("unknown option '" + s + "'", args.command);
    } else if (args.command.empty()) {
      args.command = s;
      if (s == "analyze" || s == "simulate") {  // parse their own options (driver/*_command.cpp)
        args.positional.assign(a.begin() + static_cast<std::ptrdiff_t>(i) + 1, a.end());
        break;
      }
    } else {
      args.positional.push_back(s);
    }
  }
  return kOk;
}

// Built with a sanitizer, bondc frees everything before it exits, so that
// LeakSanitizer checks that it can.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define BONDC_FREE_AT_EXIT 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(leak_sanitizer) || __has_feature(memory_sanitizer) || \
    __has_feature(thread_sanitizer)
#define BONDC_FREE_AT_EXIT 1
#endif
#endif

// The compilation of a command on one file. It outlives the command: main
// ends the process without destroying it (as clang's -disable-free), since
// freeing a large model's IR node by node costs more than the kernel
// reclaiming its pages at once.
Compilation& new_compilation(const Args& args) {
  static std::vector<std::unique_ptr<Compilation>> compilations;
  return *compilations.emplace_back(std::make_unique<Compilation>(args.pipeline.error_limit));
}

// Ends the process with status `rc` once its output is flushed, without
// running destructors (of new_compilation's compilations in particular);
// returns `rc` instead when built with a sanitizer.
int end_process(int rc) {
#ifdef BONDC_FREE_AT_EXIT
  return rc;
#else
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(rc);
#endif
}

void print_diagnostics(const Compilation& c) { c.diags.print(std::cerr); }

int finish(const Compilation& c) {
  print_diagnostics(c);
  return c.ok() ? kOk : kUserError;
}

int one_file(const Args& args) {
  if (args.positional.size() != 1)
    return usage_error(args.positional.empty() ? "no input file" : "expected exactly one input file", args.command);
  return kOk;
}

int cmd_check(const Args& args) {
  if (int rc = one_file(args)) return rc;
  Compilation& c = new_compilation(args);
  bondc::run_pipeline(c, args.positional[0], args.pipeline);
  return finish(c);
}

int cmd_causality(const Args& args) {
  if (int rc = one_file(args)) return rc;
  Compilation& c = new_compilation(args);
  bondc::run_pipeline(c, args.positional[0], args.pipeline);
  print_diagnostics(c);
  if (!c.ok() || !c.causality) return kUserError;
  if (args.json)
    bondc::write_causality_json(std::cout, *c.graph, *c.causality);
  else
    bondc::write_causality_text(std::cout, *c.graph, *c.causality);
  return kOk;
}

// Writes the diagram of a compiled model to `output` (.dot or rendered).
std::optional<std::string> draw(const Compilation& c, const std::string& output) {
  std::ostringstream dot;
  bondc::write_dot(dot, *c.graph, c.causality ? &*c.causality : nullptr);
  if (fs::path(output).extension() == ".dot") {
    std::ofstream f(output);
    f << dot.str();
    if (!f) return "cannot write '" + output + "'";
    return std::nullopt;
  }
  return bondc::render_with_graphviz(dot.str(), output);
}

// Runs the pipeline on the one input file up to `last` and prints the
// diagnostics; false when the model has errors.
bool compile_until(const Args& args, Compilation& c, bondc::Stage last) {
  PipelineOptions options = args.pipeline;
  options.last = last;
  bondc::run_pipeline(c, args.positional[0], options);
  print_diagnostics(c);
  return c.ok();
}

int cmd_passivity(const Args& args) {
  if (int rc = one_file(args)) return rc;
  Compilation& c = new_compilation(args);
  if (!compile_until(args, c, bondc::Stage::kPassivity) || !c.passivity) return kUserError;
  if (args.json)
    bondc::write_passivity_json(std::cout, c.sources, *c.graph, *c.equations, *c.passivity);
  else
    bondc::write_passivity_text(std::cout, c.sources, *c.graph, *c.equations, *c.passivity);
  bool proved = c.passivity->verdict != bondc::passivity::Verdict::kNotProved;
  return args.require_passive && !proved ? kUserError : kOk;
}

int cmd_equations(const Args& args) {
  if (int rc = one_file(args)) return rc;
  Compilation& c = new_compilation(args);
  if (!compile_until(args, c, bondc::Stage::kEquations) || !c.equations) return kUserError;
  if (args.json)
    bondc::write_equations_json(std::cout, *c.graph, *c.equations);
  else
    bondc::write_equations_text(std::cout, *c.graph, *c.equations);
  return kOk;
}

int cmd_generate(const Args& args) {
  if (int rc = one_file(args)) return rc;
  if (args.output.empty()) return usage_error("missing '-o DIR' (the output directory)", args.command);
  Compilation& c = new_compilation(args);
  PipelineOptions options = args.pipeline;
  options.last = bondc::Stage::kEquations;
  bondc::run_pipeline(c, args.positional[0], options);
  print_diagnostics(c);
  if (!c.ok() || !c.equations) return kUserError;
  fs::path input(args.positional[0]);
  const bondc::codegen::ControllerCodegenOptions co =
      bondc::codegen::generate_command_options(input.generic_string(), args.pipeline.top);
  bondc::codegen::ModelCodegenOptions o;
  o.stem = co.stem;
  o.source_label = co.source_label;
  o.command_line = co.command_line;
  // A model with controller elements is a controller: one header, its class
  // computing the torque of everything but the robot's own storage.
  std::vector<std::pair<std::string, std::string>> files;  // file name, text
  const bool controller = bondc::codegen::is_controller_model(*c.graph);
  // A build system declares the outputs before the model is read
  // (bondc_generate()): a model of the other kind would leave one missing.
  if (!args.expect.empty() && (args.expect == "controller") != controller) {
    std::cerr << "bondc: error: " << input.generic_string() << " is a "
              << (controller ? "controller model (it has controller elements), which gives a header, a source and "
                               "its robot's shared files"
                             : "plant model (no controller elements), which gives a header and a source")
              << ", not a " << args.expect << "\n"
              << "note: in bondc_generate(), list " << (controller ? "controllers after" : "plant models before")
              << " the keyword CONTROLLERS\n";
    return kUserError;
  }
  if (controller) {
    bondc::codegen::GeneratedController g = bondc::codegen::generate_controller(*c.graph, *c.equations, co);
    if (!g.error.empty()) {
      std::cerr << "bondc: error: cannot generate controller '" << c.graph->model << "': " << g.error << "\n";
      return kUserError;
    }
    files.emplace_back(o.stem + ".h", std::move(g.header));
    files.emplace_back(o.stem + ".cpp", std::move(g.source));
    for (bondc::codegen::GeneratedFile& f : g.shared_files) files.emplace_back(f.name, std::move(f.text));
    if (args.registry_entry) {
      const bondc::codegen::RegistryEntry entry{"bondc_registered_" + o.stem, o.source_label, args.pipeline.top,
                                                bondc::code_hash(files)};
      files.emplace_back(o.stem + "_registry.cpp",
                         bondc::codegen::controller_abi_wrapper(*c.graph, g, o.stem + ".h", &entry));
    }
  } else {
    bondc::codegen::GeneratedModel m = bondc::codegen::generate_model(*c.graph, *c.equations, o);
    if (!m.error.empty()) {
      std::cerr << "bondc: error: " << m.error << "\n";
      return kUserError;
    }
    files.emplace_back(o.stem + ".h", std::move(m.header));
    files.emplace_back(o.stem + ".cpp", std::move(m.source));
  }
  if (!args.shared_sources.empty()) {
    std::string includes = "// The shared sources " + input.generic_string() + " needs (bondc generate).\n";
    for (const auto& [name, text] : files)
      if (fs::path(name).extension() == ".cpp" && name != o.stem + ".cpp") includes += "#include \"" + name + "\"\n";
    files.emplace_back(args.shared_sources, std::move(includes));
  }
  std::error_code ec;
  fs::create_directories(args.output, ec);
  for (const auto& [name, text] : files) {
    // (An absolute --shared-sources path replaces the directory.)
    fs::path out = fs::path(args.output) / name;
    // Rewrite only on change, so that build systems do not recompile (a
    // larger or unreadable old file differs).
    const bondc::FileText old = bondc::read_regular_file(out.string(), text.size());
    if (old.text && *old.text == text) continue;
    std::ofstream f(out);
    f << text;
    if (!f) {
      std::cerr << "bondc: error: cannot write '" << out.string() << "'\n";
      return kUserError;
    }
  }
  return kOk;
}

int cmd_dot(const Args& args) {
  if (int rc = one_file(args)) return rc;
  if (args.output.empty()) return usage_error("missing '-o OUT' (a .dot, .svg, .png or .pdf file)", args.command);
  Compilation& c = new_compilation(args);
  bondc::run_pipeline(c, args.positional[0], args.pipeline);
  print_diagnostics(c);
  if (!c.graph || (!c.ok() && !c.causality)) return kUserError;
  if (auto err = draw(c, args.output)) {
    std::cerr << "bondc: error: " << *err << "\n";
    return kUserError;
  }
  return c.ok() ? kOk : kUserError;
}

int cmd_analyze(const Args& args) { return bondc::run_analyze(args.positional); }
int cmd_simulate(const Args& args) { return bondc::run_simulate(args.positional); }

int cmd_report(const Args& args) {
  std::vector<std::string> inputs = args.positional;
  if (inputs.empty()) inputs.push_back("models/bondgraphs");
  std::vector<std::string> files;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      for (const auto& entry : fs::directory_iterator(in, ec))
        if (entry.is_regular_file() && entry.path().extension() == ".bg") files.push_back(entry.path().string());
    } else if (fs::exists(in, ec)) {
      files.push_back(in);
    } else {
      std::cerr << "bondc: error: no such file or directory: '" << in << "'\n";
      return kUserError;
    }
  }
  std::sort(files.begin(), files.end());
  std::string outdir = args.output.empty() ? "out/diagrams" : args.output;
  std::error_code ec;
  fs::create_directories(outdir, ec);
  if (ec) {
    std::cerr << "bondc: error: cannot create '" << outdir << "': " << ec.message() << "\n";
    return kUserError;
  }
  std::cout << std::left << std::setw(34) << "model file" << std::setw(9) << "elements" << std::setw(7) << "bonds"
            << std::setw(10) << "integral" << std::setw(12) << "derivative" << std::setw(7) << "loops" << "result\n";
  // The table stays short: warnings are named by code in the row (`bondc
  // check FILE` shows them in full); errors are printed in full after it.
  int failed = 0;
  std::vector<std::unique_ptr<Compilation>> with_errors;
  for (const std::string& file : files) {
    auto c = std::make_unique<Compilation>(args.pipeline.error_limit);
    bondc::run_pipeline(*c, file, args.pipeline);
    std::string name = fs::path(file).filename().string();
    std::cout << std::setw(34) << name;
    if (!c->ok() || !c->causality) {
      ++failed;
      std::cout << "errors: " << c->diags.error_count() << " (below)\n";
      with_errors.push_back(std::move(c));
      continue;
    }
    const bondc::Causality& k = *c->causality;
    std::string svg = (fs::path(outdir) / fs::path(file).stem()).string() + ".svg";
    auto err = draw(*c, svg);
    std::set<std::string> warnings;
    for (const bondc::Diagnostic& d : c->diags.diagnostics()) warnings.insert(d.code);
    std::string result = err ? "ok (no diagram: " + *err + ")" : "ok -> " + svg;
    for (const std::string& w : warnings) result += " [" + w + "]";
    std::cout << std::setw(9) << c->graph->elements.size() << std::setw(7) << c->graph->bonds.size()
              << std::setw(10) << k.integral.size() << std::setw(12) << k.derivative.size() << std::setw(7)
              << k.algebraic_loops.size() << result << "\n";
  }
  std::cout.flush();
  for (const auto& c : with_errors) print_diagnostics(*c);
  std::cout << files.size() << " models, " << failed << " with errors; diagrams in " << outdir << "/\n";
  return failed ? kUserError : kOk;
}

// `bondc rtcheck ARGS` runs bondc-rtcheck from bondc's directory with ARGS
// (git style), so that bondc itself does not link libclang; `bondc
// experiment ARGS`, `bondc run ARGS` and `bondc campaign ARGS` run
// bondc-experiment, bondc-run (Simbody) and bondc-campaign (MPI) the same
// way: execv keeps the process, so an MPI launcher's rank is the tool's. They are not
// in the command table: parse_args() would reject the tools' own options.
int run_tool(const std::string& command, int argc, char** argv) {
  std::error_code ec;
  const std::string name = "bondc-" + command;
  const fs::path dir = bondc::executable_dir();
  const fs::path tool = dir / name;
  if (dir.empty() || !fs::is_regular_file(tool, ec))
    return usage_error("'" + command + "' needs " + name + " next to bondc (" + tool.string() +
                           "); build it with the target " + name,
                       "");
  std::vector<char*> tool_args{const_cast<char*>(tool.c_str())};
  tool_args.insert(tool_args.end(), argv + 2, argv + argc);
  tool_args.push_back(nullptr);
  execv(tool.c_str(), tool_args.data());
  return usage_error("cannot run '" + tool.string() + "'", "");
}

}  // namespace

static int run_bondc(int argc, char** argv) {
  if (argc > 1 && (std::string(argv[1]) == "rtcheck" || std::string(argv[1]) == "experiment" ||
                   std::string(argv[1]) == "run" || std::string(argv[1]) == "campaign"))
    return run_tool(argv[1], argc, argv);
  Args args;
  if (int rc = parse_args(argc, argv, args)) return rc;
  if (args.command == "version") {
    std::cout << "bondc 0.1.0\n";
    return kOk;
  }
  struct Command {
    const char* name;
    int (*run)(const Args&);
    const char* help;
  };
  static const Command kCommands[] = {
      {"check", cmd_check, kCheckHelp},
      {"causality", cmd_causality, kCausalityHelp},
      {"dot", cmd_dot, kDotHelp},
      {"equations", cmd_equations, kEquationsHelp},
      {"passivity", cmd_passivity, kPassivityHelp},
      {"generate", cmd_generate, kGenerateHelp},
      {"analyze", cmd_analyze, bondc::kAnalyzeHelp},
      {"simulate", cmd_simulate, bondc::kSimulateHelp},
      {"report", cmd_report, kReportHelp},
  };
  if (args.command.empty()) {
    std::cout << kMainHelp;
    return args.help ? kOk : kUsage;
  }
  for (const Command& c : kCommands) {
    if (args.command != c.name) continue;
    if (args.help) {
      std::cout << c.help;
      return kOk;
    }
    return c.run(args);
  }
  return usage_error("unknown command '" + args.command + "'", "");
}

int main(int argc, char** argv) { return end_process(run_bondc(argc, argv)); }
