#include "bondc/closedloop/plant_model.h"

#include <sstream>

#include "bondc/robot/urdf_loader.h"
#include "codegen/model_codegen.h"
#include "driver/pipeline.h"

namespace bondc::closedloop {

namespace {

// "a, b, c" of f(1) ... f(n).
template <class F>
std::string joined(int n, F f) {
  std::string out;
  for (int i = 0; i < n; ++i) out += (i == 0 ? "" : ", ") + f(i);
  return out;
}

}  // namespace

std::string plant_bond_graph(const PlantModelSpec& spec, const robot::RobotModel& robot) {
  const int n = robot.dof();
  std::ostringstream m;
  m.precision(17);
  m << "// The plant of a scenario with engine = \"cvode\" (bondc run): the robot\n"
       "// driven by its joint torques, with viscous joint friction.\n"
       "model plant {\n";
  for (int i = 0; i < n; ++i) {
    const bool prismatic = robot.joints()[std::size_t(i)].type == robot::JointType::kPrismatic;
    m << "  param " << kPlantFrictionParam << i + 1 << ": " << (prismatic ? "N*s/m" : "N*m*s")
      << " = 0 in [0, inf];\n  input tau_" << i + 1 << ": " << (prismatic ? "N" : "N*m") << ";\n";
  }
  m << "  robot " << kPlantRobot << " = urdf(\"" << spec.urdf.string() << "\") {\n    gravity = [" << spec.gravity.x()
    << ", " << spec.gravity.y() << ", " << spec.gravity.z() << "];\n    damping = " << (spec.urdf_damping ? 1 : 0)
    << ";\n  }\n  Se " << kPlantDrive << "[" << n << "] { e = ["
    << joined(n, [](int i) { return "tau_" + std::to_string(i + 1); }) << "]; }\n  R friction[" << n << "] { e = ["
    << joined(n, [](int i) {
         return kPlantFrictionParam + std::to_string(i + 1) + " * f[" + std::to_string(i) + "]";
       })
    << "]; }\n  bond " << kPlantDrive << " -> " << kPlantRobot << ";\n  bond " << kPlantRobot << " -> friction;\n}\n";
  return m.str();
}

std::optional<PlantModel> load_plant_model(const PlantModelSpec& spec, bool no_cache,
                                           const std::function<void()>& on_compile, std::string& error) {
  robot::UrdfLoadResult urdf = robot::load_urdf(spec.urdf.string());
  if (!urdf) {
    error = urdf.error;
    return std::nullopt;
  }
  if (spec.urdf.string().find_first_of("\"\\") != std::string::npos) {
    error = spec.urdf.string() + ": error: a URDF path with a quote or a backslash cannot be named in a model";
    return std::nullopt;
  }
  // Shown as this name in the (unexpected) diagnostics of the model.
  const std::string label = spec.urdf.string() + ".plant.bg";
  Compilation c;
  PipelineOptions po;
  po.last = Stage::kEquations;
  run_pipeline(c, label, po, plant_bond_graph(spec, *urdf.model));
  if (!c.ok() || !c.equations) {
    std::ostringstream diags;
    c.diags.print(diags);
    error = "cannot make the CVODE plant's bond graph:\n" + diags.str();
    return std::nullopt;
  }
  codegen::ModelCodegenOptions co;
  co.stem = "model";
  co.source_label = label;
  co.command_line = "bondc run (engine = \"cvode\")";
  const codegen::GeneratedModel gm = codegen::generate_model(*c.graph, *c.equations, co);
  if (!gm.error.empty()) {
    error = "cannot generate the CVODE plant: " + gm.error;
    return std::nullopt;
  }
  PlantModel out;
  SharedObjectRequest request;
  request.files = {{"model.h", gm.header}, {"model.cpp", gm.source}};
  request.purpose = "plant";
  request.no_cache = no_cache;
  request.on_compile = [&] {
    out.compiled = true;
    if (on_compile) on_compile();
  };
  out.library = load_compiled(request, error);
  if (!out.library) return std::nullopt;
  auto* entry = reinterpret_cast<const bondc_model_abi* (*)()>(
      out.library->symbol(codegen::abi_function_name(gm.class_name)));
  out.abi = entry ? entry() : nullptr;
  if (out.abi == nullptr || out.abi->abi_version != BONDC_MODEL_ABI_VERSION) {
    error = "the compiled CVODE plant exports no " + codegen::abi_function_name(gm.class_name) + " of version " +
            std::to_string(BONDC_MODEL_ABI_VERSION);
    return std::nullopt;
  }
  return out;
}

}  // namespace bondc::closedloop
