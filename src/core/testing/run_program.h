#pragma once
// Runs a shell command line for the `ontogeny` program's tests: its stdout and stderr together,
// and its exit code (-N when signal N killed it, so a death is never mistaken for an exit code).

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace ontogeny::core::testing {

struct ProgramResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr, if the command line redirects stderr (2>&1)
};

inline ProgramResult run_shell(const std::string& command) {
  ProgramResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  return r;
}

}  // namespace ontogeny::core::testing
