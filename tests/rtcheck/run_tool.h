#pragma once
// Runs a command from the source root (so paths in its output are the
// repository-relative ones) and captures its output and exit status.

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace bondc::rtcheck::testing {

struct ToolRun {
  int status = -1;  ///< exit status, -1 if it did not exit normally
  std::string out;  ///< stdout and stderr
};

/// `command` is run by the shell in BONDC_SOURCE_DIR, stderr into stdout.
inline ToolRun run(const std::string& command) {
  const std::string line = std::string("cd '") + BONDC_SOURCE_DIR + "' && " + command + " 2>&1";
  ToolRun r;
  if (FILE* pipe = popen(line.c_str(), "r")) {
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) r.out.append(buffer, n);
    const int status = pclose(pipe);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  return r;
}

/// bondc-rtcheck with these arguments.
inline ToolRun rtcheck(const std::string& args) { return run(std::string("'") + BONDC_RTCHECK_EXE + "' " + args); }

}  // namespace bondc::rtcheck::testing
