// Runs a shell command line for the tests that drive the limner binary:
// stdout and stderr together, and the exit code.
#pragma once

#include "support/test_paths.h"

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace limner::testing {

struct CommandResult {
  int exit_code = -1;  // −1 when the command did not exit normally
  std::string output;  // stdout and stderr together
};

inline CommandResult run_shell(const std::string& command_line) {
  CommandResult result;
  FILE* pipe = popen((command_line + " 2>&1").c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  size_t count;
  while ((count = fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, count);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// `environment` goes before the command, e.g. "SLURM_ARRAY_TASK_ID=2".
inline CommandResult run_limner(const std::string& arguments, const std::string& environment = "") {
  return run_shell(environment + (environment.empty() ? "" : " ") + limner_binary() + " " + arguments);
}

}  // namespace limner::testing
