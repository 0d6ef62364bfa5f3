#include "bondc/closedloop/controller_library.h"

#include <functional>

#include "codegen/controller_abi_wrapper.h"
#include "codegen/controller_codegen.h"
#include "ir/graph.h"
#include "bondc/experiments/table.h"
#include "bondc/robot/robot_model.h"
#include "passivity/report.h"
#include "support/spelling.h"
#include "symbolic/symbols.h"

namespace bondc::closedloop {

namespace {

// The overrides, checked against the model's parameters.
bool apply_overrides(const Scenario& s, const ir::Graph& g, DiagnosticEngine& diags, std::vector<double>& values) {
  std::vector<std::string> names;
  for (const ir::Param& p : g.params) names.push_back(symbolic::identifier(p.name));
  bool ok = true;
  for (const Scenario::Param& o : s.params) {
    std::size_t i = 0;
    while (i < names.size() && names[i] != o.name.value) ++i;
    if (i == names.size()) {
      auto b = diags.error("scenario-unknown-param", o.name.where,
                           "the controller model '" + g.model + "' has no parameter '" + o.name.value + "'");
      if (auto near = closest_spelling(o.name.value, names)) b.note("did you mean '" + *near + "'?");
      ok = false;
      continue;
    }
    const ir::Param& p = g.params[i];
    if (o.unit && !(*o.unit == p.unit)) {
      diags.error("scenario-wrong-unit", o.value_where,
                  "wrong unit: parameter '" + o.name.value + "' is in " + p.unit.str() + ", not " + o.unit->str());
      ok = false;
      continue;
    }
    if (o.value < p.lower || o.value > p.upper) {
      diags.error("value-out-of-range", o.value_where,
                  "parameter '" + o.name.value + "' = " + experiments::format_number(o.value) + " is outside its declared range " +
                      ir::range_text(p))
          .note("the passivity verdict holds for the declared range only");
      ok = false;
      continue;
    }
    values[i] = o.value;
  }
  return ok;
}

}  // namespace

std::optional<ControllerModel> prepare_controller(const Scenario& scenario, Compilation& c,
                                                  DiagnosticEngine& diags) {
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
  if (!apply_overrides(scenario, g, diags, out.params)) return std::nullopt;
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
  out.urdf = std::filesystem::absolute(robot.model->source()).lexically_normal();
  out.dof = robot.model->dof();
  for (const auto& f : robot.model->frames()) out.links.push_back(f.name);
  out.telemetry = gc.telemetry_names;
  if (c.passivity) out.passivity = passivity::verdict_name(c.passivity->verdict);
  out.files = {{"controller.h", gc.header},
               {"controller.cpp", gc.source},
               {"abi.cpp", codegen::controller_abi_wrapper(g, gc, "controller.h")}};
  for (codegen::GeneratedFile& f : gc.shared_files) out.files.emplace_back(f.name, std::move(f.text));
  return out;
}

std::optional<ControllerLibrary> load_controller(const ControllerModel& model, bool no_cache,
                                                 const std::function<void()>& on_compile, std::string& error) {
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
