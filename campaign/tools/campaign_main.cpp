// bondc-campaign (`bondc campaign CAMPAIGN`): one scenario of `bondc run`
// at many points, on the MPI ranks a launcher started (campaign/).

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "bondc/campaign/campaign.h"
#include "bondc/campaign/campaign_run.h"
#include "bondc/campaign/ranks.h"
#include "bondc/campaign/results.h"
#include "bondc/campaign/run_plan.h"
#include "support/plot_script.h"
#include "support/read_file.h"

namespace {

namespace fs = std::filesystem;
namespace cp = bondc::campaign;

constexpr int kOk = 0, kFailed = 1, kUsage = 2;
// Scenario and campaign files are small; a larger one is not ours.
constexpr std::uintmax_t kMaxKeyFile = std::uintmax_t{16} << 20;

const char* const kHelp =
    "usage: bondc campaign CAMPAIGN.toml [--out DIR] [--resume | --restart] [--no-plots]\n"
    "       bondc campaign CAMPAIGN.toml --run K [--out DIR] [--no-cache] [--no-plots]\n"
    "       mpirun -np N bondc campaign CAMPAIGN.toml ...\n"
    "\n"
    "Runs the campaign's scenario at every point of its dimensions (lists,\n"
    "grids, uniform draws), on every MPI rank a launcher started (mpirun,\n"
    "srun; one process without), each run as soon as a rank is free. Every\n"
    "finished run's row is written at once (DIR/rows/); at the end\n"
    "DIR/results.csv, summary.md (aggregates, limits, worst runs) and the\n"
    "plots. The campaign's keys: docs/campaigns.md.\n"
    "\n"
    "  --out DIR    output folder (default: the campaign's [output] dir, else\n"
    "               its name, in the current directory)\n"
    "  --resume     keep the rows in DIR and run only the runs they lack\n"
    "  --restart    discard the rows in DIR and run everything\n"
    "  --run K      run K alone, as bondc run would (DIR/run-K: run.csv,\n"
    "               summary.md, plots)\n"
    "  --no-cache   compile the controller anew (--run only)\n"
    "  --no-plots   write no plots\n"
    "\n"
    "exit status: 0 every run finished and every limit holds, 1 otherwise or\n"
    "on errors in the input, 2 wrong usage\n";

int usage(const std::string& message) {
  std::cerr << "bondc campaign: error: " << message << "\nrun 'bondc campaign --help' for usage\n";
  return kUsage;
}

struct Args {
  std::string campaign, out;
  bool resume = false, restart = false, no_cache = false, no_plots = false;
  long run = -1;
};

int parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "-h" || s == "--help") {
      std::cout << kHelp;
      std::exit(kOk);
    } else if (s == "--out" || s == "--run") {
      if (i + 1 == argc) return usage(s + " takes a value");
      const std::string v = argv[++i];
      if (s == "--out") {
        a.out = v;
        continue;
      }
      char* end = nullptr;
      a.run = std::strtol(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != '\0' || a.run < 0) return usage("--run takes a run index (0, 1, ...)");
    } else if (s == "--resume" || s == "--restart" || s == "--no-cache" || s == "--no-plots") {
      (s == "--resume" ? a.resume : s == "--restart" ? a.restart : s == "--no-cache" ? a.no_cache : a.no_plots) = true;
    } else if (!s.empty() && s[0] == '-') {
      return usage("unknown option '" + s + "'");
    } else if (a.campaign.empty()) {
      a.campaign = s;
    } else {
      return usage("expected one campaign file");
    }
  }
  if (a.resume && a.restart) return usage("--resume and --restart exclude each other");
  return a.campaign.empty() ? usage("no campaign file") : kOk;
}

// What the rows in an output folder were computed from: the campaign's
// and the scenario's text. --resume refuses rows of another campaign.
std::string identity(const cp::Campaign& c, const bondc::SourceManager& sources) {
  const bondc::FileText scenario = bondc::read_regular_file(c.scenario.string(), kMaxKeyFile);
  return "campaign " + c.file.string() + "\n" + std::string(sources.text(c.file_id)) + "\nscenario " +
         c.scenario.string() + "\n" + scenario.text.value_or("");
}

// Rank 0's checks of the output folder before any run; an error or "".
std::string prepare_out_dir(const cp::Campaign& c, const fs::path& dir, const Args& a, const std::string& key) {
  std::error_code ec;
  const bool has_rows = fs::exists(dir / "rows", ec) && !fs::is_empty(dir / "rows", ec);
  const fs::path key_file = dir / "campaign.key";
  if (has_rows && !a.resume && !a.restart)
    return dir.string() + ": error: holds the rows of an earlier campaign; --resume to run only what they lack, "
                          "--restart to discard them";
  if (a.resume && has_rows && bondc::read_regular_file(key_file.string(), kMaxKeyFile).text != key)
    return dir.string() + ": error: its rows were computed from another version of '" + c.file.string() +
           "' or its scenario; --restart to discard them";
  if (a.restart) fs::remove_all(dir / "rows", ec);
  fs::create_directories(dir / "rows", ec);
  if (ec) return dir.string() + ": error: cannot create the folder (" + ec.message() + ")";
  std::ofstream(key_file, std::ios::binary) << key;
  return {};
}

int run_alone(const cp::Campaign& c, bondc::SourceManager& sources, const Args& a, const fs::path& dir) {
  if (std::size_t(a.run) >= c.run_count())
    return usage("the campaign has runs 0 to " + std::to_string(c.run_count() - 1));
  bondc::closedloop::ControllerMemo controllers;
  std::optional<bondc::closedloop::PreparedRun> run =
      cp::prepare_point(c, cp::run_point(c, std::size_t(a.run)), sources, controllers, a.no_cache, std::cerr);
  if (!run) return kFailed;
  run->scenario.out_dir = dir / ("run-" + std::to_string(a.run));
  run->scenario.name = c.name + " run " + std::to_string(a.run);
  if (a.no_plots) run->scenario.plots = false;
  return bondc::closedloop::execute_and_report(*run, std::cout, std::cerr);
}

}  // namespace

int main(int argc, char** argv) {
  cp::Ranks ranks(&argc, &argv);
  Args args;
  if (int rc = parse(argc, argv, args)) return rc;
  const bool lead = ranks.rank() == 0;

  bondc::SourceManager sources;
  bondc::DiagnosticEngine diags(sources);
  std::optional<cp::Campaign> loaded = cp::load_campaign(args.campaign, sources, diags);
  if (loaded && !cp::check_dimensions(*loaded, sources, diags)) loaded.reset();
  if (!loaded) {
    if (lead) diags.print(std::cerr);
    return kFailed;
  }
  const cp::Campaign& c = *loaded;
  const fs::path dir = args.out.empty() ? c.out_dir : fs::path(args.out);
  if (args.run >= 0) return lead ? run_alone(c, sources, args, dir) : kOk;

  // Rank 0 checks the folder and compiles run 0's controller (into the
  // user's cache) before the others start, so that they do not all
  // compile it at once.
  int status = kOk;
  bondc::closedloop::ControllerMemo controllers;
  if (lead) {
    const std::string problem = prepare_out_dir(c, dir, args, identity(c, sources));
    if (!problem.empty()) {
      std::cerr << problem << "\n";
      status = kFailed;
    } else if (!cp::prepare_point(c, cp::run_point(c, 0), sources, controllers, false, std::cerr)) {
      status = kFailed;
    }
  }
  if (ranks.broadcast(status) != kOk) return kFailed;

  // Every rank sees the same finished rows: nobody writes before start().
  const std::map<std::size_t, cp::RunRow> done = cp::read_rows(c, dir);
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < c.run_count(); ++i)
    if (!done.count(i)) pending.push_back(i);
  if (lead)
    std::cout << "campaign " << c.name << ": " << c.run_count() << " runs"
              << (done.empty() ? "" : ", " + std::to_string(done.size()) + " done before") << ", on " << ranks.size()
              << (ranks.size() == 1 ? " rank\n" : " ranks\n")
              << std::flush;
  ranks.barrier();
  ranks.start(pending.size());
  cp::RowWriter writer(c, dir, ranks.rank());
  bool write_failed = !writer.error().empty();
  if (write_failed) std::cerr << writer.error() << "\n";
  const auto started = std::chrono::steady_clock::now();
  auto shown = started;
  int mine = 0;
  for (std::optional<std::size_t> j = write_failed ? std::nullopt : ranks.next(); j; j = ranks.next()) {
    const cp::RunRow row = cp::run_point_row(c, cp::run_point(c, pending[*j]), sources, controllers, ranks.rank());
    ++mine;
    if (!writer.append(row)) {
      std::cerr << writer.error() << "\n";
      write_failed = true;
      break;
    }
    const auto now = std::chrono::steady_clock::now();
    if (lead && now - shown > std::chrono::seconds(2)) {
      std::fprintf(stderr, "campaign: %zu of %zu runs started (%d on this rank, %.0f s)\n", ranks.handed_out(),
                   pending.size(), mine,
                   std::chrono::duration<double>(now - started).count());
      shown = now;
    }
  }
  ranks.stop();
  if (ranks.count(write_failed) > 0) return kFailed;
  if (!lead) return ranks.broadcast(kOk);

  const std::map<std::size_t, cp::RunRow> rows = cp::read_rows(c, dir);
  std::string report, error;
  status = cp::write_results(c, dir, rows, ranks.size(), "bondc campaign " + args.campaign + " --run", report, error);
  if (!error.empty()) {
    std::cerr << error << "\n";
    status = kFailed;
  }
  std::cout << report << "wrote " << (dir / "results.csv").string() << " and summary.md";
  if (!args.no_plots && error.empty()) {
    const bondc::PlotOutcome plot = bondc::run_plot_script("plot_campaign.py", "BONDC_PLOT_CAMPAIGN_SCRIPT", dir.string());
    if (plot.kind == bondc::PlotOutcome::Kind::kDrawn) std::cout << " and plots";
    else std::cerr << "\nbondc campaign: warning: no plots: " << plot.message;
  }
  std::cout << "\n";
  return ranks.broadcast(status);
}
