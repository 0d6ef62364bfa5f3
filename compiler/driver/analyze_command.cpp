#include "driver/analyze_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bondc/dexterity/configuration_analysis.h"
#include "bondc/dexterity/joint_coordinates_file.h"
#include "bondc/dexterity/report.h"
#include "bondc/dexterity/tasks_file.h"
#include "bondc/dexterity/trajectory_file.h"
#include "bondc/robot/urdf_loader.h"
#include "support/plot_script.h"
#include "support/diagnostics.h"
#include "support/source_manager.h"
#include "support/spelling.h"

namespace bondc {

const char* const kAnalyzeHelp =
    "usage: bondc analyze ROBOT --q VALUES [--frame NAME] [--joint-coords FILE]\n"
    "                     [--tasks FILE] [--direction X,Y,Z] [--json]\n"
    "       bondc analyze ROBOT --trajectory CSV [-o DIR] [same options]\n"
    "\n"
    "Dexterity and task-conflict analysis (chapter 2 and sec. 3.3-3.4 of the\n"
    "dissertation) of the robot in the URDF file ROBOT. Prints, with units, the\n"
    "hybrid and body Jacobians of the frame, J J^T (with a warning when the joint\n"
    "coordinates mix units), M(q), the mobility tensor Lambda^-1 = J M^-1 J^T,\n"
    "its rotational block Lambda_eps^-1 with the dexterity ellipsoid, its\n"
    "translational block Lambda_p^-1 and, on request, the reflected mass m_u and\n"
    "the task hierarchy. Singular configurations are reported with the wrenches\n"
    "that produce no motion. docs/analysis.md explains how to read the output.\n"
    "\n"
    "  --q VALUES           the configuration, comma-separated, one value per joint\n"
    "                       in the URDF's coordinates (rad, or m for prismatic)\n"
    "  --frame NAME         the task frame, a URDF link (default: the last link)\n"
    "  --joint-coords FILE  other joint coordinates: per joint a chart such as\n"
    "                       'joint3: 1.0 * sin(theta) [m]' (appendix A.2)\n"
    "  --tasks FILE         a task hierarchy: 'task NAME frame=LINK\n"
    "                       parts=translation|rotation|both priority=N' lines and\n"
    "                       the thresholds 'a = 0.3', 'b = 1400'\n"
    "  --direction X,Y,Z    also the reflected mass along this world direction\n"
    "  --json               print JSON instead of text (with --q)\n"
    "  --trajectory CSV     analyse every row 'time, q_1, ..., q_n' of CSV; writes\n"
    "                       DIR/frame.csv, DIR/tasks.csv (with --tasks) and PNG\n"
    "                       plots (python3-matplotlib)\n"
    "  -o DIR               output directory of --trajectory (default out/analysis)\n"
    "  --tolerance X        threshold of the rank tests (default 1e-9)\n"
    "\n"
    "exit status: 0 success, 1 bad input, 2 wrong usage\n";

namespace {

namespace fs = std::filesystem;

constexpr int kOk = 0;
constexpr int kUserError = 1;
constexpr int kUsage = 2;

struct Options {
  std::string robot;
  std::optional<std::string> q;
  std::string frame;
  std::string joint_coords;
  std::string tasks;
  std::optional<std::string> direction;
  std::string trajectory;
  std::string output;
  double tolerance = dexterity::kRankTolerance;
  bool json = false;
  bool help = false;
};

int usage(const std::string& message) {
  std::cerr << "bondc: error: " << message << "\nrun 'bondc analyze --help' for usage\n";
  return kUsage;
}

int user_error(const std::string& message) {
  std::cerr << "bondc: error: " << message << "\n";
  return kUserError;
}

// Comma-separated numbers, or nullopt.
std::optional<std::vector<double>> numbers(const std::string& text) {
  std::vector<double> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    std::size_t pos = 0;
    try {
      out.push_back(std::stod(item, &pos));
    } catch (const std::exception&) {
      return std::nullopt;
    }
    if (item.find_first_not_of(" \t", pos) != std::string::npos) return std::nullopt;
  }
  if (out.empty() || text.back() == ',') return std::nullopt;
  return out;
}

int parse(const std::vector<std::string>& args, Options& o) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&]() -> const std::string* { return i + 1 < args.size() ? &args[++i] : nullptr; };
    if (a == "-h" || a == "--help") {
      o.help = true;
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--q" || a == "--frame" || a == "--joint-coords" || a == "--tasks" || a == "--direction" ||
               a == "--trajectory" || a == "-o" || a == "--output" || a == "--tolerance") {
      const std::string* v = value();
      if (v == nullptr) return usage("option '" + a + "' needs a value");
      if (a == "--q") o.q = *v;
      if (a == "--frame") o.frame = *v;
      if (a == "--joint-coords") o.joint_coords = *v;
      if (a == "--tasks") o.tasks = *v;
      if (a == "--direction") o.direction = *v;
      if (a == "--trajectory") o.trajectory = *v;
      if (a == "-o" || a == "--output") o.output = *v;
      if (a == "--tolerance") {
        const std::optional<std::vector<double>> t = numbers(*v);
        if (!t || t->size() != 1 || !((*t)[0] > 0.0 && (*t)[0] < 1.0)) {
          return usage("--tolerance takes a number between 0 and 1, not '" + *v + "'");
        }
        o.tolerance = (*t)[0];
      }
    } else if (a.size() > 1 && a[0] == '-') {
      return usage("unknown option '" + a + "'");
    } else if (o.robot.empty()) {
      o.robot = a;
    } else {
      return usage("expected one robot (URDF file), got '" + o.robot + "' and '" + a + "'");
    }
  }
  if (o.help) return kOk;
  if (o.robot.empty()) return usage("no robot (URDF file) given");
  if (o.q.has_value() == !o.trajectory.empty()) return usage("give either --q VALUES or --trajectory CSV");
  if (o.json && !o.trajectory.empty()) return usage("--json applies to --q; --trajectory writes CSV files");
  if (!o.output.empty() && o.trajectory.empty()) return usage("-o applies to --trajectory");
  return kOk;
}

// Loads a file into `sources`, or reports why not.
std::optional<FileId> load(SourceManager& sources, const std::string& path) {
  std::string error;
  const std::optional<FileId> f = sources.load(path, error);
  if (!f) std::cerr << "bondc: error: cannot open '" << path << "': " << error << "\n";
  return f;
}

const robot::Frame* find_frame(const robot::RobotModel& model, const std::string& name) {
  if (name.empty()) {
    const robot::Frame* last = nullptr;
    for (const robot::Frame& f : model.frames()) {
      if (f.is_link) last = &f;
    }
    return last;
  }
  if (const robot::Frame* f = model.find_frame(name)) return f;
  std::vector<std::string> names;
  for (const robot::Frame& f : model.frames()) names.push_back(f.name);
  std::cerr << "bondc: error: robot '" << model.name() << "' has no link or frame '" << name << "'\n";
  if (auto s = closest_spelling(name, names)) std::cerr << "note: did you mean '" << *s << "'?\n";
  return nullptr;
}

// Runs the analysis; prints the error (clang-style where it has a position).
std::optional<dexterity::ConfigurationAnalysis> analyse(const robot::RobotModel& model, dexterity::Data& data,
                                                        const robot::Frame& frame,
                                                        const dexterity::JointCoordinates& coords,
                                                        const Eigen::VectorXd& q,
                                                        const dexterity::AnalysisOptions& options,
                                                        const SourceManager& sources) {
  dexterity::AnalysisOutcome out = dexterity::analyse_configuration(model, data, frame, coords, q, options);
  if (out.analysis) return std::move(out.analysis);
  if (out.where.valid()) {
    DiagnosticEngine diags(sources);
    diags.report(Severity::Error, "singular-chart", out.where, out.error);
    for (const Diagnostic& d : diags.diagnostics()) diags.print(std::cerr, d);
  } else {
    std::cerr << "bondc: error: " << out.error << "\n";
  }
  return std::nullopt;
}

int run_trajectory(const Options& o, const dexterity::ReportContext& context, dexterity::Data& data,
                   const dexterity::AnalysisOptions& options, SourceManager& sources) {
  const std::optional<FileId> file = load(sources, o.trajectory);
  if (!file) return kUserError;
  DiagnosticEngine diags(sources);
  const auto samples = dexterity::parse_trajectory(context.model, sources, *file, diags);
  if (!samples) {
    diags.print(std::cerr);
    return kUserError;
  }
  const std::string dir = o.output.empty() ? "out/analysis" : o.output;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return user_error("cannot create '" + dir + "': " + ec.message());
  std::ofstream frame_csv(fs::path(dir) / "frame.csv");
  std::ofstream tasks_csv;
  dexterity::write_frame_csv_header(frame_csv, context);
  if (context.hierarchy != nullptr) {
    tasks_csv.open(fs::path(dir) / "tasks.csv");
    dexterity::write_tasks_csv_header(tasks_csv);
  }
  int singular = 0;
  for (const dexterity::TrajectorySample& s : *samples) {
    const auto a = analyse(context.model, data, context.frame, context.coordinates, s.q, options, sources);
    if (!a) {
      std::cerr << "note: at the sample of time " << s.time << " s\n";
      return kUserError;
    }
    singular += a->mobility.rank.singular() ? 1 : 0;
    dexterity::write_frame_csv_row(frame_csv, context, s.time, *a);
    if (context.hierarchy != nullptr) dexterity::write_tasks_csv_rows(tasks_csv, context, s.time, *a);
  }
  frame_csv.close();
  tasks_csv.close();
  if (!frame_csv || (context.hierarchy != nullptr && !tasks_csv)) return user_error("cannot write into '" + dir + "'");
  std::cout << "analysed " << samples->size() << " samples from " << samples->front().time << " s to "
            << samples->back().time << " s, " << singular << " singular; wrote " << dir << "/frame.csv"
            << (context.hierarchy != nullptr ? " and " + dir + "/tasks.csv" : std::string()) << "\n";
  if (const PlotOutcome plot = run_plot_script("plot_dexterity.py", "BONDC_PLOT_SCRIPT", dir);
      plot.kind != PlotOutcome::Kind::kDrawn) {
    std::cerr << "bondc: warning: no plots: " << plot.message << "\n";
  } else {
    std::cout << "plots in " << dir << "/*.png\n";
  }
  return kOk;
}

}  // namespace

int run_analyze(const std::vector<std::string>& args) {
  Options o;
  if (const int rc = parse(args, o)) return rc;
  if (o.help) {
    std::cout << kAnalyzeHelp;
    return kOk;
  }
  std::optional<Eigen::Vector3d> direction;
  if (o.direction) {
    const std::optional<std::vector<double>> d = numbers(*o.direction);
    if (!d || d->size() != 3 || Eigen::Vector3d((*d)[0], (*d)[1], (*d)[2]).norm() == 0.0) {
      return usage("--direction takes three numbers X,Y,Z, not all zero; got '" + *o.direction + "'");
    }
    direction = Eigen::Vector3d((*d)[0], (*d)[1], (*d)[2]);
  }
  std::optional<std::vector<double>> q_values;
  if (o.q) {
    q_values = numbers(*o.q);
    if (!q_values) return usage("--q takes comma-separated numbers, not '" + *o.q + "'");
  }

  const robot::UrdfLoadResult loaded = robot::load_urdf(o.robot);
  if (!loaded) {
    std::cerr << loaded.error << "\n";
    return kUserError;
  }
  const robot::RobotModel& model = *loaded.model;
  const robot::Frame* frame = find_frame(model, o.frame);
  if (frame == nullptr) return kUserError;

  SourceManager sources;
  DiagnosticEngine diags(sources);
  dexterity::JointCoordinates coords(model);
  if (!o.joint_coords.empty()) {
    const std::optional<FileId> f = load(sources, o.joint_coords);
    if (!f) return kUserError;
    std::optional<dexterity::JointCoordinates> parsed = dexterity::parse_joint_coordinates(model, sources, *f, diags);
    if (!parsed) {
      diags.print(std::cerr);
      return kUserError;
    }
    coords = std::move(*parsed);
  }
  std::optional<dexterity::TaskHierarchy> hierarchy;
  if (!o.tasks.empty()) {
    const std::optional<FileId> f = load(sources, o.tasks);
    if (!f) return kUserError;
    hierarchy = dexterity::parse_tasks(model, sources, *f, diags);
    if (!hierarchy) {
      diags.print(std::cerr);
      return kUserError;
    }
  }

  const dexterity::ReportContext context{model, *frame, coords, o.joint_coords,
                                         hierarchy ? &*hierarchy : nullptr, direction};
  dexterity::AnalysisOptions options;
  options.direction = direction;
  options.hierarchy = context.hierarchy;
  options.tolerance = o.tolerance;
  dexterity::Data data(model);
  if (!o.trajectory.empty()) return run_trajectory(o, context, data, options, sources);

  if (q_values->size() != static_cast<std::size_t>(model.dof())) {
    std::string joints;
    for (const robot::Joint& j : model.joints()) joints += (joints.empty() ? "" : ", ") + j.name;
    return user_error("--q has " + std::to_string(q_values->size()) + " value" + (q_values->size() == 1 ? "" : "s") +
                      " but robot '" + model.name() + "' has " + std::to_string(model.dof()) + " joints (" +
                      joints + ")");
  }
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(q_values->data(), model.dof());
  const auto a = analyse(model, data, *frame, coords, q, options, sources);
  if (!a) return kUserError;
  if (o.json) {
    dexterity::write_json_report(std::cout, context, *a);
  } else {
    dexterity::write_text_report(std::cout, context, *a);
  }
  return kOk;
}

}  // namespace bondc
