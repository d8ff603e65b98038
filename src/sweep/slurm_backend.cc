#include "sweep/slurm_backend.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include "core/progress.h"
#include "sweep/process.h"

namespace ontogeny::sweep {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// How often squeue is asked: a run takes seconds to hours, and the controller serves everyone.
constexpr auto kPollInterval = std::chrono::seconds(1);
// squeue failing this many polls in a row (a minute) ends the sweep: the controller is gone.
constexpr int kSqueueFailuresAllowed = 60;
// After scancel, how long the tasks may take to leave the queue: Slurm's KillWait (30 s by
// default) between SIGTERM and SIGKILL, and the controller's clean-up.
constexpr auto kCancelWait = std::chrono::seconds(90);

// The backend's files (slurm_backend.h), by absolute paths: the nodes read them.
struct Files {
  fs::path dir, list, script, job, logs;
};

Files files_of(const SweepPlan& plan) {
  const fs::path out = fs::absolute(plan.out);
  const fs::path dir = out / "slurm";
  return {dir, dir / "runs.txt", dir / "array.sh", dir / "job", out / "logs"};
}

std::string trim(const std::string& text) {
  const std::size_t a = text.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  return text.substr(a, text.find_last_not_of(" \t\r\n") - a + 1);
}

// The word as the shell reads it back: in single quotes, each ' as '\''.
std::string shell_quote(const std::string& word) {
  std::string out = "'";
  for (const char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

fs::path slurm_command(const std::string& name) {
  const fs::path path = find_on_path(name);
  if (path.empty()) {
    throw SlurmError(fmt::format(
        "--backend slurm: '{}' is not on PATH (Slurm's client commands are needed; Debian: "
        "slurm-client, which scripts/setup installs)",
        name));
  }
  return path;
}

// Sleeps for `interval`, waking early on a stop request so that Ctrl-C cancels at once.
void nap(Clock::duration interval, const std::atomic<bool>& stop) {
  const auto until = Clock::now() + interval;
  while (!stop && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

// How many of the array's tasks are queued, running or completing (squeue --array prints one
// line for each); nullopt, with squeue's message in `error`, when squeue failed.
std::optional<int> tasks_left(const std::string& job, std::string& error) {
  const CommandResult r = run_command(slurm_command("squeue"),
                                      {"--noheader", "--array", "--jobs=" + job, "--format=%i"});
  if (r.exit_code != 0) {
    // The controller forgets a job MinJobAge (300 s by default) after its end, and then squeue
    // calls its id invalid: none of its tasks is left.
    if (r.err.find("Invalid job id") != std::string::npos) return 0;
    error = trim(r.err.empty() ? r.out : r.err);
    return std::nullopt;
  }
  std::istringstream lines(r.out);
  int left = 0;
  for (std::string line; std::getline(lines, line);) left += trim(line).empty() ? 0 : 1;
  return left;
}

// A second array over the same run folders while the first is still queued would run some runs
// twice (and both would write the same folders): refused until the first has left the queue.
void refuse_if_previous_array_queued(const Files& files) {
  std::ifstream in(files.job);
  std::string job;
  if (!(in >> job)) return;
  std::string error;
  const std::optional<int> left = tasks_left(job, error);
  if (!left) throw SlurmError(fmt::format("squeue -j {} failed: {}", job, error));
  if (*left == 0) return;
  throw SlurmError(fmt::format(
      "this sweep's previous job array {} still has {} task(s) queued or running; wait for them "
      "(squeue -j {}) or cancel them (scancel {}), then run the same command again",
      job, *left, job, job));
}

// runs.txt: line i (from 1) is the name of the run array task i runs, then its command, each
// word shell-quoted.
void write_list(const Files& files, const SweepPlan& plan, const std::vector<SweepRun>& todo,
                const fs::path& program) {
  std::ofstream out(files.list);
  for (const SweepRun& run : todo) {
    out << shell_quote(run.name) << ' ' << shell_quote(program.string());
    for (const std::string& a : run_arguments(plan, run)) out << ' ' << shell_quote(a);
    out << '\n';
  }
  if (!out.flush()) throw SlurmError(fmt::format("cannot write {}", files.list.string()));
}

// array.sh: task i reads line i of runs.txt at its start and becomes that run's `ontogeny run`
// (exec: scancel's SIGTERM then reaches the run itself, which writes what it measured).
void write_script(const Files& files) {
  std::ofstream out(files.script);
  out << "#!/bin/bash\n"
      << "# Written by `ontogeny sweep --backend slurm` (src/sweep/slurm_backend.h): array task i\n"
      << "# runs line i of runs.txt, its output in logs/NAME.log.\n"
      << "set -euo pipefail\n"
      << "line=$(sed -n \"${SLURM_ARRAY_TASK_ID}p\" " << shell_quote(files.list.string()) << ")\n"
      << "[ -n \"$line\" ] || { echo \"no line $SLURM_ARRAY_TASK_ID in runs.txt\" >&2; exit 2; }\n"
      << "eval \"set -- $line\"\n"
      << "name=$1\n"
      << "shift\n"
      << "exec \"$@\" >" << shell_quote(files.logs.string()) << "/\"$name.log\" 2>&1\n";
  if (!out.flush()) throw SlurmError(fmt::format("cannot write {}", files.script.string()));
  fs::permissions(files.script, fs::perms::owner_exec | fs::perms::group_exec,
                  fs::perm_options::add);
}

// Submits the array of `tasks` tasks and returns its job id (also written to DIR/slurm/job).
std::string submit(const Files& files, std::size_t tasks, const SweepPlan& plan,
                   const SlurmOptions& options) {
  std::vector<std::string> args{"--parsable", fmt::format("--array=1-{}", tasks),
                                "--job-name=ontogeny-" + plan.experiment,
                                "--output=" + (files.dir / "task-%a.out").string()};
  if (!options.partition.empty()) args.push_back("--partition=" + options.partition);
  if (!options.time_limit.empty()) args.push_back("--time=" + options.time_limit);
  args.push_back(files.script.string());
  const CommandResult r = run_command(slurm_command("sbatch"), args);
  if (r.exit_code != 0) {
    throw SlurmError(fmt::format("sbatch refused the job array of {} runs (exit {}): {}", tasks,
                                 r.exit_code, trim(r.err.empty() ? r.out : r.err)));
  }
  // --parsable prints "id" or "id;cluster".
  const std::string job = trim(r.out.substr(0, r.out.find(';')));
  if (job.empty() ||
      !std::all_of(job.begin(), job.end(), [](unsigned char c) { return std::isdigit(c) != 0; })) {
    throw SlurmError(fmt::format("sbatch printed no job id: '{}'", trim(r.out)));
  }
  std::ofstream(files.job) << job << '\n';
  return job;
}

// Polls squeue until none of the array's tasks is left (false) or a stop request (true).
bool wait_for_array(const std::string& job, int tasks, const std::atomic<bool>& stop) {
  core::Progress progress(fmt::format("slurm job {}", job), tasks);
  int failures = 0;
  while (!stop) {
    std::string error;
    const std::optional<int> left = tasks_left(job, error);
    if (!left && ++failures >= kSqueueFailuresAllowed) {
      throw SlurmError(fmt::format(
          "squeue failed {} times in a row ({}); the job array {} may still be running "
          "(squeue -j {}); run the same command again to resume once it has left the queue",
          failures, error, job, job));
    }
    if (left) {
      failures = 0;
      if (*left == 0) {
        progress.finish();
        return false;
      }
      progress.update(tasks - *left, fmt::format("{} queued or running", *left));
    }
    nap(kPollInterval, stop);
  }
  return true;
}

// Cancels the array and waits, up to kCancelWait, until its tasks have left the queue, so that
// the runs in flight have written their partial results before the sweep ends.
void cancel_array(const std::string& job) {
  const CommandResult r = run_command(slurm_command("scancel"), {job});
  if (r.exit_code != 0) {
    throw SlurmError(fmt::format("scancel {} failed: {}", job, trim(r.err)));
  }
  const auto until = Clock::now() + kCancelWait;
  while (Clock::now() < until) {
    std::string error;
    const std::optional<int> left = tasks_left(job, error);
    if (left && *left == 0) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  throw SlurmError(
      fmt::format("job array {} was cancelled but still has tasks after {} s (squeue -j {})", job,
                  std::chrono::duration_cast<std::chrono::seconds>(kCancelWait).count(), job));
}

}  // namespace

void check_slurm_client() {
  for (const char* name : {"sbatch", "squeue", "scancel"}) slurm_command(name);
  const char* conf = std::getenv("SLURM_CONF");
  std::error_code ec;
  if (conf && !fs::is_regular_file(conf, ec)) {
    throw SlurmError(fmt::format(
        "--backend slurm: SLURM_CONF is '{}', which is not a file (it names the cluster's "
        "slurm.conf; unset it to use the system's)",
        conf));
  }
}

SweepOutcome run_slurm(const SweepPlan& plan, const std::vector<SweepRun>& runs,
                       const fs::path& program, const SlurmOptions& options,
                       const std::atomic<bool>& stop) {
  SweepOutcome out;
  const Files files = files_of(plan);
  // The incomplete runs, their folders absolute: the tasks may start in another folder.
  std::vector<SweepRun> todo;
  for (const SweepRun& run : runs) {
    if (run_complete(run)) {
      ++out.kept;
      continue;
    }
    todo.push_back(run);
    todo.back().folder = fs::absolute(run.folder);
  }
  if (todo.empty()) return out;
  if (stop) {
    out.stopped = true;
    return out;
  }
  fs::create_directories(files.dir);
  fs::create_directories(files.logs);
  refuse_if_previous_array_queued(files);
  // A run's log is made when its task starts: with the old ones gone, the logs say which started.
  for (const SweepRun& run : todo) fs::remove(files.logs / (run.name + ".log"));
  write_list(files, plan, todo, fs::absolute(program));
  write_script(files);
  const std::string job = submit(files, todo.size(), plan, options);
  std::printf("sweep %s: %zu runs submitted as Slurm job array %s\n", plan.experiment.c_str(),
              todo.size(), job.c_str());
  std::fflush(stdout);
  out.stopped = wait_for_array(job, static_cast<int>(todo.size()), stop);
  if (out.stopped) cancel_array(job);
  for (const SweepRun& run : todo) {
    if (out.stopped && !fs::exists(files.logs / (run.name + ".log"))) continue;  // never started
    ++out.ran;
    if (!run_complete(run)) ++out.failed;
  }
  return out;
}

}  // namespace ontogeny::sweep
