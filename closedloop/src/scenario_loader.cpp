#include "bondc/closedloop/scenario_loader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <system_error>

#include "bondc/closedloop/quantity.h"
#include "bondc/closedloop/toml_reader.h"
#include "support/spelling.h"

namespace bondc::closedloop {
namespace fs = std::filesystem;

namespace {

Unit unit(std::string_view text) {
  std::string ignored;
  return parse_unit_text(text, ignored)->unit;
}

using Reader = TomlTable;

std::vector<FileId> origins(const std::vector<ScenarioPatch>& patches) {
  std::vector<FileId> files;
  for (const ScenarioPatch& p : patches) files.push_back(p.origin);
  return files;
}

class Loader : public TomlReader {
 public:
  Loader(FileId file, SourceManager& sources, DiagnosticEngine& diags, const std::vector<ScenarioPatch>& patches)
      : TomlReader(file, sources, diags, "scenario", origins(patches)) {}

  // Puts each patch's value in place of the file's (creating tables on the
  // way), remembering where to report it; false after an error.
  bool apply(toml::table& root, const std::vector<ScenarioPatch>& patches);
  // Keeps the run that patch `p` (key kRunSelector) names.
  void select_run(Scenario& s, const ScenarioPatch& p);

  bool joints(Reader& r, const std::string& key, const Unit& u, std::optional<JointValues>& out) {
    const toml::node* n = r.get(key);
    if (n == nullptr) return false;
    JointValues jv;
    jv.where = range(*n);
    if (const toml::array* a = n->as_array()) {
      for (std::size_t i = 0; i < a->size(); ++i) {
        double v = 0.0;
        if (!number_node(*a->get(i), key, u, v)) return false;
        jv.values.push_back(v);
      }
      if (jv.values.empty()) {
        error("scenario-wrong-type", jv.where, "'" + key + "' must be a number or an array of one per joint");
        return false;
      }
    } else {
      double v = 0.0;
      if (!number_node(*n, key, u, v)) return false;
      jv.values.push_back(v);
    }
    out = std::move(jv);
    return true;
  }
  Scenario read(const toml::table& root);

 private:
  void read_controller(Reader& r, Scenario& s, bool required);
  bool start_coordinate(const toml::table& t, Scenario::Param& param);
  void read_collision_stop(Reader& r, Scenario& s);
  void read_runs(Reader& r, Scenario& s);
  void read_plant(Reader& r, Scenario& s);
  void read_control(Reader& r, Scenario& s);
  void read_environment(Reader& r, Scenario& s);
  void read_criteria(Reader& r, Scenario& s);
  // An option the CVODE plant (the robot's bond graph) cannot model, at
  // `where`; `hint` ends the note.
  void needs_simbody(SourceRange where, const std::string& what, const std::string& hint = {}) {
    error("scenario-needs-simbody", where, "engine = \"cvode\" cannot model " + what + " (engine = \"simbody\" can)",
          "the CVODE plant is the robot's own bond graph: the joint torques, gravity, the URDF's damping and "
          "viscous joint friction only" + hint);
  }
  Located<std::string> link(Reader& r, const toml::table& t) {
    Located<std::string> l;
    if (!string(r, "link", l)) error("scenario-missing-key", range(t), "this table needs 'link', a URDF link name");
    return l;
  }
};

bool Loader::apply(toml::table& root, const std::vector<ScenarioPatch>& patches) {
  bool ok = true;
  for (const ScenarioPatch& p : patches) {
    if (p.key == kRunSelector) continue;  // not a value: read() keeps that run
    // "a.b[2].c": names, each optionally indexing an array of tables.
    toml::table* table = &root;
    std::string rest = p.key;
    while (table != nullptr) {
      const std::size_t dot = rest.find('.');
      std::string part = rest.substr(0, dot);
      std::optional<std::size_t> index;
      if (const std::size_t open = part.find('['); open != std::string::npos) {
        std::size_t i = 0;
        const char* end = part.data() + part.size() - 1;
        const auto [stop, ec] = std::from_chars(part.data() + open + 1, end, i);
        if (ec != std::errc{} || stop != end || *end != ']') {
          error("scenario-bad-key", range(*p.where), "'" + p.key + "': an index is a number in brackets, as in plane[0]");
          ok = false;
          break;
        }
        index = i;
        part.resize(open);
      }
      if (dot == std::string::npos && !index) {
        table->insert_or_assign(toml::key(part, toml::source_region(p.where->source())), *p.value);
        remember(*table->get(part), *p.where);
        break;
      }
      toml::node* next = table->get(part);
      if (index) {
        toml::array* array = next != nullptr ? next->as_array() : nullptr;
        toml::node* element = array != nullptr && *index < array->size() ? array->get(*index) : nullptr;
        if (element == nullptr || !element->is_table() || dot == std::string::npos) {
          error("scenario-bad-key", range(*p.where),
                "'" + p.key + "': the scenario has no table " + part + "[" + std::to_string(*index) + "]",
                "an index counts the scenario's [[" + part + "]] tables from 0");
          ok = false;
          break;
        }
        table = element->as_table();
      } else {
        if (next == nullptr) next = table->insert(part, toml::table{}).first->second.as_table();
        table = next->as_table();
        if (table == nullptr) {
          error("scenario-bad-key", range(*p.where), "'" + p.key + "': '" + part + "' is not a table");
          ok = false;
        }
      }
      rest = rest.substr(dot + 1);
    }
  }
  return ok;
}

void Loader::read_controller(Reader& r, Scenario& s, bool required) {
  const toml::table* t = table(r, "controller");
  if (t == nullptr) {
    if (required)
      error("scenario-missing-key", range(r.table()),
            "a scenario needs a [controller] table with 'model' (or runs, [[run]], each with one)");
    return;
  }
  Reader c(*t, "controller", *this);
  const bool has_model = file(c, "model", s.controller) || c.table().get("model") != nullptr;
  // An experiment's own [controller] may give only the parameters its runs share.
  if (!has_model && required)
    error("scenario-missing-key", range(*t), "[controller] needs 'model', the controller's .bg file");
  Located<std::string> top;
  if (string(c, "top", top)) s.top = top.value;
  if (const toml::table* p = table(c, "params")) {
    for (const auto& [key, value] : *p) {
      Scenario::Param param{{std::string(key.str()), range(key.source())}, 0.0, std::nullopt, range(value), {}};
      if (const toml::table* start = value.as_table()) {
        if (start_coordinate(*start, param)) s.params.push_back(std::move(param));
        continue;
      }
      // A quantity's unit is checked against the parameter's once the model
      // is compiled (controller_library.cpp).
      if (any_quantity(value, param.name.value, "parameter '" + param.name.value + "'", param.value, param.unit))
        s.params.push_back(std::move(param));
    }
  }
  c.finish();
}

// { start = "LINK", axis = "x" }: the coordinate of LINK's origin at q0.
bool Loader::start_coordinate(const toml::table& t, Scenario::Param& param) {
  Reader r(t, "controller.params." + param.name.value, *this);
  Scenario::Param::Start start;
  Located<std::string> axis;
  const bool ok = string(r, "start", start.link) && string(r, "axis", axis);
  r.finish();
  if (!ok) {
    error("scenario-missing-key", range(t), "a parameter written as a table needs 'start', a link, and 'axis'",
          "{ start = \"LINK\", axis = \"x\" } is the x coordinate of LINK's origin at q0 (world, m)");
    return false;
  }
  if (axis.value.size() != 1 || axis.value[0] < 'x' || axis.value[0] > 'z') {
    error("scenario-bad-value", axis.where, "'axis' is \"x\", \"y\" or \"z\", not '" + axis.value + "'");
    return false;
  }
  start.axis = axis.value[0] - 'x';
  param.unit = Unit::base(Unit::kMetre);
  param.start = std::move(start);
  return true;
}

void Loader::read_plant(Reader& r, Scenario& s) {
  const toml::table* t = table(r, "plant");
  if (t == nullptr) return;
  Reader p(*t, "plant", *this);
  Located<std::string> engine;
  if (string(p, "engine", engine)) {
    s.engine.where = engine.where;
    if (engine.value == "cvode") s.engine.value = PlantEngine::kCvode;
    else if (engine.value != "simbody")
      error("scenario-bad-value", engine.where, "unknown plant engine '" + engine.value + "'",
            "the engines: \"simbody\" (the URDF's multibody model, the independent reference) and \"cvode\" "
            "(the robot's own bond graph)");
  }
  Located<fs::path> urdf;
  if (file(p, "urdf", urdf)) s.urdf = urdf;
  vec3(p, "gravity", unit("m/s^2"), s.gravity);
  boolean(p, "urdf_damping", s.urdf_damping);
  joints(p, "armature", unit("kg*m^2"), s.armature);
  joints(p, "viscous_friction", unit("N*m*s"), s.viscous_friction);
  joints(p, "coulomb_friction", unit("N*m"), s.coulomb_friction);
  number(p, "friction_velocity", unit("1/s"), s.friction_velocity, true);
  boolean(p, "joint_limits", s.joint_limits);
  number(p, "limit_stiffness", unit("N*m"), s.limit_stiffness, true);
  number(p, "limit_damping", unit("N*m*s"), s.limit_damping);
  boolean(p, "torque_limits", s.torque_limits);
  if (number(p, "accuracy", Unit::dimensionless(), s.accuracy, true) && s.accuracy >= 0.1)
    error("scenario-bad-value", range(*t->get("accuracy")), "'accuracy' is a relative tolerance below 0.1");
  if (s.engine.value == PlantEngine::kCvode) {
    // The stops are on unless the file says otherwise.
    if (s.joint_limits) {
      const toml::node* n = t->get("joint_limits");
      needs_simbody(n != nullptr ? range(*n) : s.engine.where, "the joint stops at the URDF's limits",
                    n != nullptr ? "" : "; write joint_limits = false");
    }
    if (const toml::node* n = t->get("armature")) needs_simbody(range(*n), "rotor inertia ('armature')");
    if (const toml::node* n = t->get("coulomb_friction")) needs_simbody(range(*n), "'coulomb_friction'");
  }
  p.finish();
}

void Loader::read_control(Reader& r, Scenario& s) {
  const toml::table* t = table(r, "control");
  if (t == nullptr) return;
  Reader c(*t, "control", *this);
  number(c, "period", Unit::second(), s.period, true);
  number(c, "duration", Unit::second(), s.duration, true);
  if (s.duration / s.period > 1e7)
    error("scenario-bad-value", range(*t), "more than 10^7 control cycles (duration / period)");
  joints(c, "q0", Unit::dimensionless(), s.q0);
  joints(c, "qd0", unit("1/s"), s.qd0);
  if (const toml::table* n = table(c, "noise")) {
    Reader nr(*n, "control.noise", *this);
    number(nr, "q", Unit::dimensionless(), s.noise_q);
    number(nr, "qd", unit("1/s"), s.noise_qd);
    double seed = 1;
    if (number(nr, "seed", Unit::dimensionless(), seed)) s.noise_seed = static_cast<unsigned>(seed);
    if (s.noise_q < 0.0 || s.noise_qd < 0.0)
      error("scenario-bad-value", range(*n), "noise standard deviations must not be negative");
    nr.finish();
  }
  c.finish();
}

void Loader::read_environment(Reader& r, Scenario& s) {
  const Unit m = unit("m"), newton = unit("N");
  for (const toml::table* t : tables(r, "wrench")) {
    Reader w(*t, "wrench", *this);
    WrenchLoad l;
    l.link = link(w, *t);
    vec3(w, "point", m, l.point);
    vec3(w, "force", newton, l.force);
    vec3(w, "moment", unit("N*m"), l.moment);
    number(w, "start", Unit::second(), l.start);
    number(w, "end", Unit::second(), l.end);
    number(w, "ramp", Unit::second(), l.ramp, true);
    if (!(l.end > l.start)) error("scenario-bad-value", range(*t), "a wrench's 'end' must come after its 'start'");
    w.finish();
    s.wrenches.push_back(std::move(l));
  }
  for (const toml::table* t : tables(r, "plane")) {
    Reader p(*t, "plane", *this);
    PlaneContact c;
    c.link = link(p, *t);
    vec3(p, "point", m, c.point);
    vec3(p, "origin", m, c.origin);
    direction(p, "normal", c.normal);
    number(p, "stiffness", unit("N/m"), c.stiffness, true);
    number(p, "damping", unit("N*s/m"), c.damping);
    p.finish();
    s.planes.push_back(std::move(c));
  }
  for (const toml::table* t : tables(r, "device")) {
    Reader d(*t, "device", *this);
    Device dev;
    dev.link = link(d, *t);
    vec3(d, "point", m, dev.point);
    vec3(d, "surface_point", m, dev.params.surface_point);
    Eigen::Vector3d offset;
    if (vec3(d, "surface_offset", m, offset)) dev.surface_offset = offset;
    if (dev.surface_offset && t->get("surface_point") != nullptr)
      error("scenario-bad-value", range(*t), "a device has either 'surface_point' or 'surface_offset', not both");
    direction(d, "normal", dev.params.normal);
    number(d, "spring_stiffness", unit("N/m"), dev.params.spring_stiffness, true);
    number(d, "pad_thickness", m, dev.params.pad_thickness, true);
    number(d, "pad_stiffness", unit("N/m"), dev.params.pad_stiffness, true);
    d.finish();
    s.devices.push_back(std::move(dev));
  }
  for (const toml::table* t : tables(r, "payload")) {
    Reader p(*t, "payload", *this);
    Payload pl;
    pl.link = link(p, *t);
    number(p, "mass", unit("kg"), pl.mass, true);
    vec3(p, "com", m, pl.com);
    vec3(p, "inertia", unit("kg*m^2"), pl.inertia);
    if ((pl.inertia.array() < 0.0).any())
      error("scenario-bad-value", range(*t), "a payload's principal moments of inertia must not be negative");
    p.finish();
    s.payloads.push_back(std::move(pl));
  }
}

void Loader::read_criteria(Reader& r, Scenario& s) {
  for (const toml::table* t : tables(r, "criterion")) {
    Reader c(*t, "criterion", *this);
    Criterion k;
    k.where = range(*t);
    if (!string(c, "column", k.column))
      error("scenario-missing-key", k.where, "a criterion needs 'column', a column of the run's CSV");
    Located<std::string> stat;
    if (string(c, "statistic", stat)) {
      auto it = std::find_if(std::begin(kStatistics), std::end(kStatistics),
                             [&](const auto& p) { return stat.value == p.first; });
      std::string names;
      for (const auto& [name, statistic] : kStatistics) names += (names.empty() ? "" : ", ") + std::string(name);
      if (it == std::end(kStatistics))
        error("scenario-bad-value", stat.where, "unknown statistic '" + stat.value + "'", "one of: " + names);
      else k.statistic = it->second;
    }
    // A bound in SI, or a quantity in any unit (the columns' units are
    // those of docs/scenarios.md; the file converts to SI).
    for (const char* key : {"at_most", "at_least"}) {
      const toml::node* n = c.get(key);
      if (n == nullptr) continue;
      double v = 0.0;
      std::optional<Unit> unit;
      if (any_quantity(*n, key, std::string("'") + key + "'", v, unit))
        (std::string_view(key) == "at_most" ? k.at_most : k.at_least) = v;
    }
    number(c, "after", Unit::second(), k.after);
    if (t->get("at_most") == nullptr && t->get("at_least") == nullptr)
      error("scenario-missing-key", k.where, "a criterion needs 'at_most' or 'at_least'");
    c.finish();
    s.criteria.push_back(std::move(k));
  }
}

void Loader::read_collision_stop(Reader& r, Scenario& s) {
  const toml::table* t = table(r, "collision_stop");
  if (t == nullptr) return;
  Reader c(*t, "collision_stop", *this);
  CollisionStopSpec stop;
  number(c, "observer_gain", unit("1/s"), stop.observer_gain, true);
  number(c, "threshold", unit("N*m"), stop.threshold, true);
  boolean(c, "brakes", stop.brakes);
  joints(c, "brake_torque", unit("N*m"), stop.brake_torque);
  number(c, "slip_velocity", unit("1/s"), stop.slip_velocity, true);
  if (s.engine.value == PlantEngine::kCvode && stop.brakes) {
    const toml::node* n = t->get("brakes");
    needs_simbody(n != nullptr ? range(*n) : range(*t), "the collision stop's brakes",
                  n != nullptr ? "" : "; write brakes = false for the observer and the stop without brakes");
  }
  if (stop.observer_gain * s.period >= 2.0)
    error("scenario-bad-value", range(*t), "'observer_gain' times the period must stay below 2 (the sampled observer's stability)");
  c.finish();
  s.collision_stop = std::move(stop);
}

void Loader::read_runs(Reader& r, Scenario& s) {
  for (const toml::table* t : tables(r, "run")) {
    Scenario run = s;
    Reader rr(*t, "run", *this);
    Located<std::string> text;
    if (string(rr, "name", text)) run.name = text.value;
    else error("scenario-missing-key", range(*t), "a run needs 'name' (its files' stem)");
    run.label = string(rr, "label", text) ? text.value : run.name;
    run.controller = {};
    run.top.clear();
    read_controller(rr, run, true);
    read_collision_stop(rr, run);
    rr.finish();
    run.out_dir = s.out_dir / run.name;
    s.runs.push_back(std::move(run));
  }
}

Scenario Loader::read(const toml::table& root) {
  Scenario s;
  s.file = fs::absolute(sources().path(file()));
  s.name = s.file.stem().string();
  Reader r(root, "", *this);
  Located<std::string> text;
  if (string(r, "name", text)) s.name = text.value;
  if (string(r, "description", text)) s.description = text.value;
  if (string(r, "label", text)) s.label = text.value;
  read_controller(r, s, root.get("run") == nullptr);
  read_plant(r, s);
  read_control(r, s);
  read_environment(r, s);
  if (s.engine.value == PlantEngine::kCvode)
    for (const char* key : {"wrench", "plane", "device", "payload"})
      if (const toml::node* n = root.get(key)) needs_simbody(range(*n), std::string("a [[") + key + "]]");
  read_collision_stop(r, s);
  if (const toml::table* t = table(r, "output")) {
    Reader o(*t, "output", *this);
    if (string(o, "dir", text)) s.out_dir = text.value;
    boolean(o, "plots", s.plots);
    o.finish();
  }
  read_criteria(r, s);
  if (s.out_dir.empty()) s.out_dir = s.name;
  if (s.label.empty()) s.label = s.name;
  read_runs(r, s);
  r.finish();
  return s;
}

void Loader::select_run(Scenario& s, const ScenarioPatch& p) {
  const auto* name = p.value->as_string();
  if (name == nullptr) {
    error("scenario-wrong-type", range(*p.where), "'run' names one of the scenario's [[run]] tables, a string");
    return;
  }
  std::string names;
  for (const Scenario& run : s.runs) names += (names.empty() ? "'" : ", '") + run.name + "'";
  const auto it = std::find_if(s.runs.begin(), s.runs.end(), [&](const Scenario& run) { return run.name == name->get(); });
  if (it == s.runs.end()) {
    error("scenario-bad-value", range(*p.where), "the scenario has no run '" + name->get() + "'",
          s.runs.empty() ? "it has no [[run]] tables" : "its runs are " + names);
    return;
  }
  Scenario chosen = std::move(*it);
  s.runs.clear();
  s.runs.push_back(std::move(chosen));
}

}  // namespace

bool JointValues::expand(int dof, Eigen::VectorXd& out) const {
  if (values.size() == 1) {
    out = Eigen::VectorXd::Constant(dof, values.front());
    return true;
  }
  if (values.size() != std::size_t(dof)) return false;
  out = Eigen::Map<const Eigen::VectorXd>(values.data(), dof);
  return true;
}

std::optional<Scenario> load_scenario(const std::string& path, SourceManager& sources, DiagnosticEngine& diags,
                                      const std::vector<ScenarioPatch>& patches) {
  // Read once per SourceManager: a campaign loads it for every run.
  std::optional<FileId> file;
  for (FileId f = 0; f < sources.file_count() && !file; ++f)
    if (sources.path(f) == path) file = f;
  std::string why;
  if (!file) file = sources.load(path, why);
  if (!file) {
    diags.error("scenario-missing-file", SourceRange{}, why);
    return std::nullopt;
  }
  Loader loader(*file, sources, diags, patches);
  std::optional<toml::table> root = loader.parse();
  if (!root || !loader.apply(*root, patches)) return std::nullopt;
  Scenario s = loader.read(*root);
  for (const ScenarioPatch& p : patches)
    if (p.key == kRunSelector) loader.select_run(s, p);
  if (diags.has_errors()) return std::nullopt;
  return s;
}

}  // namespace bondc::closedloop
