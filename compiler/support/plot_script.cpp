#include "support/plot_script.h"

#include <cstdlib>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>

#include "support/install_layout.h"

extern char** environ;

namespace bondc {

namespace {

// Exit status of the scripts when matplotlib cannot be imported.
constexpr int kNoMatplotlib = 3;

}  // namespace

PlotOutcome run_plot_script(const std::string& name, const std::string& override_variable,
                            const std::string& directory) {
  const char* from_env = std::getenv(override_variable.c_str());
  std::string script = from_env != nullptr ? from_env : (data_dir() / name).string();
  std::string dir = directory;
  bool ran = false;
  for (const char* python : {"/usr/bin/python3", "python3"}) {
    std::vector<char*> argv = {const_cast<char*>(python), script.data(), dir.data(), nullptr};
    pid_t pid = 0;
    if (posix_spawnp(&pid, python, nullptr, nullptr, argv.data(), environ) != 0) continue;
    ran = true;
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
    if (!WIFEXITED(status) || WEXITSTATUS(status) != kNoMatplotlib)
      return {PlotOutcome::Kind::kFailed, "the plot script " + script + " failed"};
  }
  return {PlotOutcome::Kind::kUnavailable,
          ran ? "python3 has no matplotlib; install python3-matplotlib to get the plots"
              : "cannot run python3; install python3 and python3-matplotlib to get the plots"};
}

}  // namespace bondc
