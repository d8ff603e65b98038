#pragma once
// Child processes for the sweep's backends (sweep.h, slurm_backend.h): a run's `ontogeny run`
// with its output in a log, and a short command (sbatch, squeue, scancel) whose output is read
// back. Each child gets its own process group, so that a Ctrl-C at the terminal reaches the sweep
// alone, which relays it once (a run told twice would stop at once, losing what it measured).

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace ontogeny::sweep {

// Starts `program args`, its stdout and stderr into `log` (created or truncated); returns the
// child's pid, to be waited for by the caller. Throws std::runtime_error when fork fails.
pid_t start_process(const std::filesystem::path& program, const std::vector<std::string>& args,
                    const std::filesystem::path& log);

struct CommandResult {
  // The exit status; 128 + N when signal N ended it; 127 when it could not be started.
  int exit_code = 0;
  std::string out, err;
};

// Runs `program args` to its end, stdin from /dev/null, and returns its status and output.
// Throws std::runtime_error when fork or pipe fails.
CommandResult run_command(const std::filesystem::path& program,
                          const std::vector<std::string>& args);

// Where `name` is found on $PATH (the first executable file of that name), or an empty path.
std::filesystem::path find_on_path(const std::string& name);

}  // namespace ontogeny::sweep
