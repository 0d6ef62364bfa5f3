#include "rtcheck/options.h"

namespace bondc::rtcheck {

namespace {

bool looks_like_file(const std::string& a) { return a.find('/') != std::string::npos || a.find('.') != std::string::npos; }

}  // namespace

std::optional<std::string> parse_options(const std::vector<std::string>& args, Options& options) {
  bool in_entries = false;  // after --entry: names until a file or an option
  bool need_name = false;   // --entry and no name yet
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (need_name && (a.empty() || a[0] == '-' || looks_like_file(a)))
      return "option '--entry' needs at least one name";
    need_name = false;
    if (a == "--") {
      options.compiler_args.assign(args.begin() + static_cast<std::ptrdiff_t>(i) + 1, args.end());
      break;
    }
    if (a == "-h" || a == "--help") {
      options.help = true;
    } else if (a == "--entry") {
      in_entries = need_name = true;
      continue;
    } else if (a.rfind("--entry=", 0) == 0) {
      options.entries.push_back(a.substr(8));
    } else if (a == "-p") {
      if (i + 1 >= args.size()) return "option '-p' needs a directory (the one with compile_commands.json)";
      options.database_dir = args[++i];
    } else if (a == "-j" || (a.rfind("-j", 0) == 0 && a.size() > 2)) {
      std::string n = a.size() > 2 ? a.substr(2) : (i + 1 < args.size() ? args[++i] : "");
      if (n.empty() || n.size() > 4 || n.find_first_not_of("0123456789") != std::string::npos || std::stoi(n) == 0)
        return "option '-j' needs a number of jobs, not '" + n + "'";
      options.jobs = static_cast<unsigned>(std::stoi(n));
    } else if (!a.empty() && a[0] == '-') {
      return "unknown option '" + a + "'";
    } else if (in_entries && !looks_like_file(a)) {
      options.entries.push_back(a);
      continue;
    } else {
      options.files.push_back(a);
    }
    in_entries = false;
  }
  if (need_name) return "option '--entry' needs at least one name";
  if (options.help) return std::nullopt;
  if (options.files.empty()) return "no input files";
  if (options.entries.empty()) options.entries = kDefaultEntries;
  return std::nullopt;
}

}  // namespace bondc::rtcheck
