#include "bondc/closedloop/controller_library.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "codegen/controller_abi_wrapper.h"
#include "codegen/controller_codegen.h"
#include "driver/model_cache.h"
#include "ir/graph.h"
#include "bondc/experiments/table.h"
#include "bondc/robot/robot_model.h"
#include "passivity/report.h"
#include "support/spelling.h"
#include "symbolic/symbols.h"

namespace bondc::closedloop {

namespace {

// A parameter as the overrides are checked against it.
struct ParamInfo {
  std::string name;
  Unit unit;
  double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();
  std::string range;
};

// The overrides, checked against the model's parameters; those given as a
// link's coordinate at q0 are recorded in `m.start_params` (the runner
// fills them in once it has the plant's kinematics).
bool apply_overrides(const Scenario& s, const std::string& model, const std::vector<ParamInfo>& params,
                     DiagnosticEngine& diags, ControllerModel& m) {
  std::vector<std::string> names;
  for (const ParamInfo& p : params) names.push_back(p.name);
  bool ok = true;
  for (const Scenario::Param& o : s.params) {
    std::size_t i = 0;
    while (i < names.size() && names[i] != o.name.value) ++i;
    if (i == names.size()) {
      auto b = diags.error("scenario-unknown-param", o.name.where,
                           "the controller model '" + model + "' has no parameter '" + o.name.value + "'");
      if (auto near = closest_spelling(o.name.value, names)) b.note("did you mean '" + *near + "'?");
      ok = false;
      continue;
    }
    const ParamInfo& p = params[i];
    if (o.unit && !(*o.unit == p.unit)) {
      diags.error("scenario-wrong-unit", o.value_where,
                  "wrong unit: parameter '" + o.name.value + "' is in " + p.unit.str() + ", not " + o.unit->str());
      ok = false;
      continue;
    }
    if (o.start) {
      m.start_params.emplace_back(i, *o.start);
      continue;
    }
    if (o.value < p.lower || o.value > p.upper) {
      diags.error("value-out-of-range", o.value_where,
                  "parameter '" + o.name.value + "' = " + experiments::format_number(o.value) +
                      " is outside its declared range " + p.range)
          .note("the passivity verdict holds for the declared range only");
      ok = false;
      continue;
    }
    m.params[i] = o.value;
  }
  return ok;
}

// The generated files, named as `bondc generate` or the runner writes them.
std::vector<std::pair<std::string, std::string>> generated_files(codegen::GeneratedController& gc,
                                                                 const std::string& stem) {
  std::vector<std::pair<std::string, std::string>> files{{stem + ".h", gc.header}, {stem + ".cpp", gc.source}};
  for (codegen::GeneratedFile& f : gc.shared_files) files.emplace_back(f.name, std::move(f.text));
  return files;
}

}  // namespace

std::optional<ControllerModel> prepare_controller(const Scenario& scenario, Compilation& c,
                                                  DiagnosticEngine& diags, const ControllerRegistry* registry) {
  PipelineOptions po;
  po.top = scenario.top;
  po.last = Stage::kPassivity;
  run_pipeline(c, scenario.controller.value.string(), po);
  if (!c.ok() || !c.equations) return std::nullopt;
  const ir::Graph& g = *c.graph;
  if (!codegen::is_controller_model(g)) {
    diags.error("scenario-not-a-controller", scenario.controller.where,
                "'" + g.model + "' is no controller model (it has no controller elements)")
        .note("bondc simulate runs plant models");
    return std::nullopt;
  }
  const ir::Robot& robot = g.robots.front();
  for (const auto& theta : robot.joint_coordinate)
    if (theta) {
      diags.error("scenario-not-supported", scenario.controller.where,
                  "the robot of '" + g.model + "' has reparametrised joints, which the runner's plant does not map");
      return std::nullopt;
    }
  ControllerModel out;
  out.model = g.model;
  for (const ir::Param& p : g.params) out.params.push_back(p.value);
  std::vector<ParamInfo> params;
  for (const ir::Param& p : g.params)
    params.push_back({symbolic::identifier(p.name), p.unit, p.lower, p.upper, ir::range_text(p)});
  if (!apply_overrides(scenario, g.model, params, diags, out)) return std::nullopt;
  out.urdf = std::filesystem::absolute(robot.model->source()).lexically_normal();
  out.dof = robot.model->dof();
  for (const auto& f : robot.model->frames()) out.links.push_back(f.name);
  if (c.passivity) out.passivity = passivity::verdict_name(c.passivity->verdict);

  // A registry entry of this model is used while `bondc generate` with the
  // entry's own options writes the code it was compiled from (any of the
  // model's entries: two files may name their models alike).
  for (const control::RegisteredController* entry : registry ? *registry : ControllerRegistry{}) {
    if (g.model != entry->model) continue;
    const codegen::ControllerCodegenOptions co = codegen::generate_command_options(entry->source_label, entry->top);
    codegen::GeneratedController gc = codegen::generate_controller(g, *c.equations, co);
    if (gc.error.empty() && code_hash(generated_files(gc, co.stem)) == entry->code_hash) {
      out.telemetry = gc.telemetry_names;
      out.registered = entry;
      return out;
    }
  }
  codegen::ControllerCodegenOptions co;
  // Named by its absolute path only: every scenario of one model shares
  // the compiled object in the cache.
  std::error_code ec;
  const std::filesystem::path file = std::filesystem::weakly_canonical(scenario.controller.value, ec);
  co.source_label = (ec ? scenario.controller.value : file).string();
  co.command_line = "bondc generate " + co.source_label + " -o DIR";
  co.stem = "controller";
  codegen::GeneratedController gc = codegen::generate_controller(g, *c.equations, co);
  if (!gc.error.empty()) {
    diags.error("scenario-not-supported", scenario.controller.where, gc.error);
    return std::nullopt;
  }
  out.telemetry = gc.telemetry_names;
  const std::string wrapper = codegen::controller_abi_wrapper(g, gc, "controller.h");
  out.files = generated_files(gc, co.stem);
  out.files.insert(out.files.begin() + 2, {"abi.cpp", wrapper});
  return out;
}

std::optional<ControllerLibrary> load_controller(const ControllerModel& model, bool no_cache,
                                                 const std::function<void()>& on_compile, std::string& error) {
  if (model.registered != nullptr) {
    ControllerLibrary out;
    out.abi = model.registered->entry();
    return out;
  }
  SharedObjectRequest request;
  request.purpose = "run";
  request.files = model.files;
  request.no_cache = no_cache;
  request.on_compile = on_compile;
  ControllerLibrary out;
  out.library = load_compiled(request, error);
  if (!out.library) return std::nullopt;
  auto* entry = reinterpret_cast<bondc_controller_abi_fn>(out.library->symbol(BONDC_CONTROLLER_ABI_SYMBOL));
  out.abi = entry ? entry() : nullptr;
  if (out.abi == nullptr || out.abi->abi_version != BONDC_CONTROLLER_ABI_VERSION) {
    error = "the compiled controller exports no " + std::string(BONDC_CONTROLLER_ABI_SYMBOL) + " of version " +
            std::to_string(BONDC_CONTROLLER_ABI_VERSION);
    return std::nullopt;
  }
  return out;
}

}  // namespace bondc::closedloop
