#include "driver/simulate_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <vector>

#include <ginac/ginac.h>

#include "bondc/simulate/simulator.h"
#include "codegen/cpp_expr_writer.h"
#include "codegen/model_codegen.h"
#include "driver/shared_object.h"
#include "driver/pipeline.h"
#include "symbolic/symbols.h"

namespace bondc {

const char* const kSimulateHelp =
    "usage: bondc simulate FILE --t-end T --dt-out H [--input NAME=EXPR]...\n"
    "                      [--param NAME=VALUE]... [--method bdf|adams]\n"
    "                      [--rtol R] [--atol A] [--top NAME] [--no-cache] --out run.csv\n"
    "\n"
    "Generates the model's C++, compiles it with the system compiler ($CXX or\n"
    "c++) into a shared object and simulates it: CVODE (BDF by default, or\n"
    "Adams) for explicit models, IDA for DAEs. Inputs are expressions of t and\n"
    "the parameters (--input F=10*sin(2*pi*t)); an input not given is 0.\n"
    "The CSV holds t, the states, the effort and flow of every external port,\n"
    "H, the supplied power per port, the dissipated power and their integrals.\n"
    "At the end the energy balance H(T) - H(0) - integral(P_in - P_diss) dt is\n"
    "printed. A solver failure names the time and the state that went bad; the\n"
    "CSV keeps the rows written before it.\n"
    "The compiled model is kept in $XDG_CACHE_HOME/bondc/models (else\n"
    "~/.cache/bondc/models), keyed by the generated code, the compiler, its\n"
    "flags and the runtime headers, and reused while they are unchanged;\n"
    "--no-cache compiles anew.\n";

namespace {


int usage(const std::string& message) {
  std::cerr << "bondc: error: " << message << "\nrun 'bondc simulate --help' for usage\n";
  return 2;
}

struct Options {
  std::string file, out, top;
  double t_end = -1.0, dt_out = -1.0;
  std::map<std::string, std::string> inputs;
  std::map<std::string, double> params;
  bool no_cache = false;
  simulate::SimulationOptions sim;
};

bool parse_double(const std::string& text, double& out) {
  try {
    std::size_t pos = 0;
    out = std::stod(text, &pos);
    return pos == text.size();
  } catch (const std::exception&) {
    return false;
  }
}

int parse(const std::vector<std::string>& a, Options& o) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& s = a[i];
    auto value = [&]() -> const std::string* { return i + 1 < a.size() ? &a[++i] : nullptr; };
    auto pair = [](const std::string& v, std::string& name, std::string& rhs) {
      std::size_t eq = v.find('=');
      if (eq == std::string::npos || eq == 0) return false;
      name = v.substr(0, eq);
      rhs = v.substr(eq + 1);
      return true;
    };
    if (s == "--t-end" || s == "--dt-out" || s == "--rtol" || s == "--atol") {
      const std::string* v = value();
      double d = 0.0;
      if (!v || !parse_double(*v, d) || !std::isfinite(d) || !(d > 0.0))
        return usage(s + " takes a positive finite number");
      (s == "--t-end" ? o.t_end : s == "--dt-out" ? o.dt_out : s == "--rtol" ? o.sim.rtol : o.sim.atol) = d;
    } else if (s == "--input" || s == "--param") {
      const std::string* v = value();
      std::string name, rhs;
      if (!v || !pair(*v, name, rhs)) return usage(s + " takes NAME=" + (s == "--input" ? "EXPR" : "VALUE"));
      if (s == "--input") {
        o.inputs[name] = rhs;
      } else {
        double d = 0.0;
        if (!parse_double(rhs, d) || !std::isfinite(d))
          return usage("--param " + name + " takes a finite number (SI), not '" + rhs + "'");
        o.params[name] = d;
      }
    } else if (s == "--no-cache") {
      o.no_cache = true;
    } else if (s == "--method") {
      const std::string* v = value();
      if (!v || (*v != "bdf" && *v != "adams")) return usage("--method takes bdf or adams");
      o.sim.method = *v == "bdf" ? simulate::Method::kBdf : simulate::Method::kAdams;
    } else if (s == "--out" || s == "-o") {
      const std::string* v = value();
      if (!v) return usage("--out takes a file name");
      o.out = *v;
    } else if (s == "--top") {
      const std::string* v = value();
      if (!v) return usage("--top takes a model name");
      o.top = *v;
    } else if (!s.empty() && s[0] == '-') {
      return usage("unknown option '" + s + "'");
    } else if (o.file.empty()) {
      o.file = s;
    } else {
      return usage("expected exactly one model file");
    }
  }
  if (o.file.empty()) return usage("no input file");
  if (o.t_end <= 0.0 || o.dt_out <= 0.0) return usage("--t-end and --dt-out are required");
  if (std::string why = simulate::check_time_grid(o.t_end, o.dt_out); !why.empty()) return usage(why);
  if (o.out.empty()) return usage("--out run.csv is required");
  o.sim.t_end = o.t_end;
  o.sim.dt_out = o.dt_out;
  return 0;
}

// C++ for u(t, params) from the --input expressions, parsed by GiNaC over
// the symbols t, pi and the parameter names.
std::string inputs_source(const ir::Graph& g, const Options& o, const std::vector<std::string>& input_names,
                          std::string& error) {
  GiNaC::symtab table;
  GiNaC::realsymbol t("t");
  table["t"] = t;
  table["pi"] = GiNaC::Pi;
  std::map<std::string, std::string> text;
  text["t"] = "t";
  for (std::size_t i = 0; i < g.params.size(); ++i) {
    std::string id = symbolic::identifier(g.params[i].name);
    table[id] = GiNaC::realsymbol(id);
    text[id] = "params[" + std::to_string(i) + "]";
  }
  codegen::CppExprWriter w([&](const GiNaC::symbol& s) {
    auto it = text.find(s.get_name());
    return it == text.end() ? std::string() : it->second;
  });
  for (const auto& [name, expr] : o.inputs) {
    auto it = std::find(input_names.begin(), input_names.end(), name);
    if (it == input_names.end()) {
      error = "the model has no input '" + name + "'";
      return {};
    }
    GiNaC::parser reader(table, true);
    try {
      w.assign("u[" + std::to_string(it - input_names.begin()) + "]", reader(expr));
    } catch (const std::exception& e) {
      error = "--input " + name + "=" + expr + ": " + e.what() + " (use t, pi, the model's parameters)";
      return {};
    }
  }
  return "#include <cmath>\n\nextern \"C\" void bondc_inputs(double t, const double* params, double* u) {\n"
         "  (void)t;\n  (void)params;\n  (void)u;\n" + w.body("  ") + "}\n";
}

}  // namespace

int run_simulate(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a == "-h" || a == "--help") {
      std::cout << kSimulateHelp;
      return 0;
    }
  Options o;
  if (int rc = parse(args, o)) return rc;

  Compilation c;
  PipelineOptions po;
  po.top = o.top;
  po.last = Stage::kEquations;
  run_pipeline(c, o.file, po);
  c.diags.print(std::cerr);
  if (!c.ok() || !c.equations) return 1;

  codegen::ModelCodegenOptions co;
  co.stem = "model";
  co.source_label = o.file;
  co.command_line = "bondc simulate " + o.file;
  codegen::GeneratedModel gm = codegen::generate_model(*c.graph, *c.equations, co);
  if (!gm.error.empty()) {
    std::cerr << "bondc: error: " << gm.error << "\n";
    return 1;
  }
  std::vector<std::string> input_names;
  for (const ir::Input& u : c.graph->inputs) input_names.push_back(u.name);
  std::string error;
  std::string inputs = inputs_source(*c.graph, o, input_names, error);
  if (!error.empty()) {
    std::cerr << "bondc: error: " << error << "\n";
    return 1;
  }
  std::vector<double> params;
  for (const ir::Param& p : c.graph->params) params.push_back(p.value);
  for (const auto& [name, value] : o.params) {
    std::size_t i = 0;
    while (i < c.graph->params.size() && symbolic::identifier(c.graph->params[i].name) != name) ++i;
    if (i == c.graph->params.size()) {
      std::cerr << "bondc: error: the model has no parameter '" << name << "'\n";
      return 1;
    }
    params[i] = value;
  }
  o.sim.params = params;

  // The shared object is reused from the per-user cache while everything
  // it is built from is unchanged (driver/model_cache.h).
  SharedObjectRequest request;
  request.files = {{"model.h", gm.header}, {"model.cpp", gm.source}, {"inputs.cpp", inputs}};
  request.no_cache = o.no_cache;
  std::unique_ptr<SharedLibrary> lib = load_compiled(request, error);
  if (!lib) {
    std::cerr << "bondc: error: " << error << "\n";
    return 1;
  }
  auto* model = reinterpret_cast<const bondc_model_abi* (*)()>(lib->symbol(codegen::abi_function_name(gm.class_name)));
  auto* input_fn = reinterpret_cast<void (*)(double, const double*, double*)>(lib->symbol("bondc_inputs"));
  if (!model || !input_fn) {
    std::cerr << "bondc: error: cannot load the compiled model: missing symbol\n";
    return 1;
  }
  std::ofstream csv(o.out);
  if (!csv) {
    std::cerr << "bondc: error: cannot write '" << o.out << "'\n";
    return 1;
  }
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  o.sim.progress = [&](double t) {
    auto now = std::chrono::steady_clock::now();
    if (now - start > std::chrono::seconds(2) && now - last > std::chrono::milliseconds(500)) {
      std::fprintf(stderr, "\rsimulate: t = %.4g / %.4g s (%3.0f%%)", t, o.t_end, 100.0 * t / o.t_end);
      last = now;
    }
  };
  simulate::SimulationResult r = simulate::simulate(
      *model(), o.sim, [&](double t, double* u) { input_fn(t, params.data(), u); }, csv);
  if (last != start) std::fprintf(stderr, "\n");
  if (!r.ok) {
    std::cerr << "bondc: error: " << r.error << " (" << o.out << ")\n";
    return 1;
  }
  const auto& e = r.energy;
  std::printf("%s: simulated %g s (%ld steps, %d rows) -> %s\n", c.graph->model.c_str(), r.t_reached, r.steps,
              r.rows, o.out.c_str());
  std::printf("energy balance: H(T) - H(0) = %.9g J, supplied %.9g J, dissipated %.9g J, residual %.3g J\n",
              e.H_end - e.H0, e.supplied, e.dissipated, e.residual());
  return 0;
}

}  // namespace bondc
