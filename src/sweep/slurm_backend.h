#pragma once
// The Slurm backend of `ontogeny sweep` (issue 19; docs/sweeps.md): the incomplete runs of a
// sweep go to the cluster as one job array, submitted with `sbatch` and watched with `squeue`.
//
// In DIR/slurm/ it writes runs.txt (line i: the name and the `ontogeny run` command of the run
// that array task i runs, shell-quoted), array.sh (the batch script: task i runs line i, its
// output into DIR/logs/NAME.log as the local backend's), task-<i>.out (what Slurm itself caught
// of task i: only a failure before the run started) and job (the array's job id). The program,
// DIR and the run folders are named by absolute paths, so the nodes must see this machine's
// files at the same paths (a shared file system), as a cluster's users' home folders usually are.
//
// The Slurm commands are those on $PATH; they reach the cluster that $SLURM_CONF (or the
// system's slurm.conf) names.

#include <atomic>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "sweep/sweep.h"

namespace ontogeny::sweep {

struct SlurmOptions {
  std::string partition;   // sbatch --partition; empty: the cluster's default partition
  std::string time_limit;  // sbatch --time for each task (e.g. 30, 1:00:00); empty: the default
};

// The cluster cannot take the sweep: a Slurm command is missing, sbatch refused the job (the
// message holds its stderr), the sweep's previous array is still queued, or squeue kept failing.
class SlurmError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws SlurmError naming the first of sbatch, squeue and scancel that is not on $PATH, or a
// $SLURM_CONF that is set but names no file (sbatch would retry reading it for a minute).
void check_slurm_client();

// Submits the incomplete runs as one array and polls squeue (every second) until none of its
// tasks is left. `stop` (Ctrl-C) cancels the array with scancel, waits until its tasks have left
// the queue (the runs in flight get SIGTERM and write what they measured, marked incomplete),
// and returns stopped. Counts: kept, the runs complete before; ran, those submitted (when
// stopped: those that started); failed, those of `ran` without a complete summary at the end.
SweepOutcome run_slurm(const SweepPlan& plan, const std::vector<SweepRun>& runs,
                       const std::filesystem::path& program, const SlurmOptions& options,
                       const std::atomic<bool>& stop);

}  // namespace ontogeny::sweep
