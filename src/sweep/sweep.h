#pragma once
// Sweeps: one experiment over many seeds and conditions, each run in its own run folder, and
// the aggregate of their summaries (issue 19). `ontogeny sweep EXPERIMENT --seeds 1-20
// [--grid key=v1,v2]... [--set key=value]... [--workers N] --out DIR`.
//
// The runs are the product of the grid's axes (a condition) and the seeds, condition-major; the
// folder of each is DIR/runs/c<condition>-seed<seed>. Each runs as its own `ontogeny run` process
// (the local backend: a pool of `workers` processes), its output in DIR/logs. A run whose
// summary.json exists and says complete is kept: a sweep stopped or killed is resumed by running
// the same command again. Then DIR/sweep.csv (one row per run), DIR/summary.csv and
// DIR/report.html (per condition, for every numeric headline key: median, quartiles and a
// bootstrap 95 % interval of the median) are written from the run folders.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace ontogeny::sweep {

// A grid axis: a key and the values it takes.
struct GridAxis {
  std::string key;
  std::vector<std::string> values;
};

struct SweepPlan {
  std::string experiment;
  std::vector<std::int64_t> seeds;
  std::vector<GridAxis> grid;     // empty: one condition, the defaults
  std::vector<std::string> sets;  // "key=value" for every run
  std::filesystem::path out;
  int workers = 2;
};

// One run of a sweep.
struct SweepRun {
  int condition = 0;
  std::int64_t seed = 0;
  std::vector<std::pair<std::string, std::string>> values;  // the condition's grid values
  std::filesystem::path folder;                             // out / runs / name
  std::string name;                                         // c<condition>-seed<seed>
};

// "1-5", "1,3,7-9": the seeds in the order given. Bad text (not numbers, an empty or descending
// range, a repeated seed) throws std::invalid_argument naming it.
std::vector<std::int64_t> parse_seeds(const std::string& text);
// "key=v1,v2": throws std::invalid_argument for a missing key or no values.
GridAxis parse_grid(const std::string& text);

// Every run of the plan, condition-major. A key on two axes, or on an axis and in sets, throws
// std::invalid_argument.
std::vector<SweepRun> expand(const SweepPlan& plan);
// The condition's label: "key=value key2=value2", or "defaults".
std::string condition_label(const SweepRun& run);

// Checks every condition's config (with the first seed) as `ontogeny run` would, before anything
// is written: an unknown experiment or key or a bad value throws std::invalid_argument with the
// runner's message and the condition.
void validate_plan(const SweepPlan& plan);

// The plan's record, DIR/sweep.json: its experiment, grid and fixed sets, which name what each
// run folder holds. A folder whose record differs (another experiment, grid or sets: its run
// folders c<i>-seed<s> would be other conditions) throws std::invalid_argument; otherwise the
// record is written (seeds may change between calls: each run's name holds its seed).
void record_plan(const SweepPlan& plan);

// The arguments of the run's `ontogeny run` (after the program): the experiment, --quiet, its
// seed, its folder, the plan's sets and the condition's grid values.
std::vector<std::string> run_arguments(const SweepPlan& plan, const SweepRun& run);

// Whether a run's folder holds a complete summary.
bool run_complete(const SweepRun& run);

struct SweepOutcome {
  int ran = 0;     // runs started now
  int kept = 0;    // runs already complete, not run again
  int failed = 0;  // runs that exited without a complete summary
  bool stopped = false;
};

// Runs the incomplete runs with the local backend: `program` (the ontogeny binary) as child
// processes, at most plan.workers at once; `stop` ends the sweep after the runs in flight are
// told to stop (SIGINT) and have written what they measured.
SweepOutcome run_local(const SweepPlan& plan, const std::vector<SweepRun>& runs,
                       const std::filesystem::path& program, const std::atomic<bool>& stop);

}  // namespace ontogeny::sweep
