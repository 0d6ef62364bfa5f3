#include "bondc/dexterity/plot.h"

#include <cstdlib>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>

#include "support/install_layout.h"

extern char** environ;

namespace bondc::dexterity {

namespace {

// Exit status of the script when matplotlib cannot be imported.
constexpr int kNoMatplotlib = 3;

}  // namespace

std::string run_plot_script(const std::string& directory) {
  // BONDC_PLOT_SCRIPT overrides the installed script.
  const char* from_env = std::getenv("BONDC_PLOT_SCRIPT");
  std::string script = from_env != nullptr ? from_env : (data_dir() / "plot_dexterity.py").string();
  std::string dir = directory;
  // Debian's interpreter first: python3-matplotlib installs there, while a
  // python3 earlier on PATH (pyenv, a virtual environment) may lack it.
  bool ran = false;
  for (const char* python : {"/usr/bin/python3", "python3"}) {
    std::vector<char*> argv = {const_cast<char*>(python), script.data(), dir.data(), nullptr};
    pid_t pid = 0;
    if (posix_spawnp(&pid, python, nullptr, nullptr, argv.data(), environ) != 0) continue;
    ran = true;
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
    if (!WIFEXITED(status) || WEXITSTATUS(status) != kNoMatplotlib) return "the plot script " + script + " failed";
  }
  return ran ? "python3 has no matplotlib; install python3-matplotlib to get the plots"
             : "cannot run python3; install python3 and python3-matplotlib to get the plots";
}

}  // namespace bondc::dexterity
