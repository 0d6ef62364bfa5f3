#include "bondc/dexterity/plot.h"

#include <cstdlib>
#include <cstring>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>

extern char** environ;

namespace bondc::dexterity {

namespace {

// Exit status of the script when matplotlib cannot be imported.
constexpr int kNoMatplotlib = 3;

}  // namespace

std::string run_plot_script(const std::string& directory) {
  // BONDC_PLOT_SCRIPT overrides the path compiled in (a relocated checkout).
  const char* from_env = std::getenv("BONDC_PLOT_SCRIPT");
  std::string script = from_env != nullptr ? from_env : BONDC_PLOT_SCRIPT_PATH;
  std::string dir = directory;
  std::vector<char*> argv = {const_cast<char*>("python3"), script.data(), dir.data(), nullptr};
  pid_t pid = 0;
  if (const int rc = posix_spawnp(&pid, "python3", nullptr, nullptr, argv.data(), environ); rc != 0) {
    return "cannot run python3 (" + std::string(std::strerror(rc)) +
           "); install python3 and python3-matplotlib to get the plots";
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
  if (WIFEXITED(status) && WEXITSTATUS(status) == kNoMatplotlib) {
    return "python3 has no matplotlib; install python3-matplotlib to get the plots";
  }
  return "the plot script " + script + " failed";
}

}  // namespace bondc::dexterity
