// bondc-rtcheck: checks that the code reachable from real-time entry points
// does not allocate, throw, block or recurse. `bondc rtcheck` runs it.
// Exit codes: 0 no findings, 1 findings (or a file does not compile),
// 2 wrong usage.

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "rtcheck/options.h"
#include "rtcheck/tool.h"

namespace {

constexpr int kOk = 0;
constexpr int kFindings = 1;
constexpr int kUsage = 2;

const char* const kHelp =
    "usage: bondc-rtcheck FILE... [--entry NAME...] [-p DIR] [-j N] [-- COMPILER-ARGS]\n"
    "       (also: bondc rtcheck ...)\n"
    "\n"
    "Follows every call reachable from the entry points whose body is visible\n"
    "(inline functions, templates as instantiated, the runtime, the standard\n"
    "library, Eigen) and reports, clang style with the call chain:\n"
    "  [rt-heap]       new/delete, malloc family, allocating std containers,\n"
    "                  std::string, std::function, dynamic-size Eigen matrices\n"
    "  [rt-exception]  throw, try, functions that throw\n"
    "  [rt-blocking]   locks, condition variables, sleeps, threads, file and\n"
    "                  stream I/O, printf family, system calls\n"
    "  [rt-recursion]  cycles in the call graph\n"
    "  [rt-virtual]    virtual calls (warnings)\n"
    "Calls it cannot see into are listed as unverified notes.\n"
    "\n"
    "options:\n"
    "  --entry NAME...  entry points (default: step derivatives outputs); a name\n"
    "                   selects functions and methods by their qualified name or\n"
    "                   its tail ('step', 'Ctrl::step'); '*' matches anything\n"
    "                   ('bondc::robots::*')\n"
    "  -p DIR           take the compiler arguments from DIR/compile_commands.json\n"
    "  -j N             check N files at once (default: one per hardware thread)\n"
    "  -- ARGS          extra compiler arguments (default: -std=c++20, Eigen, the\n"
    "                   runtime and generated/ headers)\n"
    "  -h, --help       this help\n"
    "\n"
    "Suppress one finding with a comment on its line or the line above:\n"
    "  // rtcheck: allow(heap) reason: sized once in the constructor\n"
    "\n"
    "exit status: 0 no findings, 1 findings, 2 wrong usage\n"
    "documentation: docs/rtcheck.md\n";

int usage_error(const std::string& message) {
  std::cerr << "bondc-rtcheck: error: " << message << "\n"
            << "run 'bondc-rtcheck --help' for usage\n";
  return kUsage;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  bondc::rtcheck::Options options;
  if (auto error = bondc::rtcheck::parse_options(std::vector<std::string>(argv + 1, argv + argc), options))
    return usage_error(*error);
  if (options.help) {
    std::cout << kHelp;
    return kOk;
  }
  for (const std::string& file : options.files) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) return usage_error("no such file: '" + file + "'");
  }
  bondc::rtcheck::Report report;
  bondc::rtcheck::RunStats stats = bondc::rtcheck::check_files(options, report);
  if (!stats.database_error.empty()) return usage_error(stats.database_error);
  std::cerr << stats.compiler_output;
  bondc::rtcheck::Summary summary = report.print(std::cerr, stats.entries, stats.functions);
  for (const std::string& file : stats.files_without_entries)
    std::cerr << "bondc-rtcheck: error: no entry point in '" << file << "' (looked for " << joined(options.entries)
              << "); name them with --entry\n";
  for (const bondc::rtcheck::TemplateEntry& t : stats.template_entries)
    std::cerr << to_string(t.where) << ": note: '" << t.name
              << "' is a template: rtcheck checks its instantiations; instantiate it in the file\n";
  if (!stats.files_without_entries.empty()) return kUsage;
  if (stats.compile_errors) {
    std::cerr << "bondc-rtcheck: error: some files do not compile; they were not checked\n";
    return kFindings;
  }
  return summary.errors + summary.warnings > 0 ? kFindings : kOk;
}
