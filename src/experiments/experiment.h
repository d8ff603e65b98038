#pragma once
// The experiment extension point: one protocol per paper, run by `ontogeny run NAME`.
//
// To add an experiment: derive from Experiment, declare every settable key in schema() (with
// defaults, ranges and units), do the work in run(), and add it to all_experiments() in
// registry.cc. The app resolves and validates the config, opens the run folder and writes
// config.json before run() is called, so run() only simulates, measures and writes results.

#include <atomic>
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/run_folder.h"

namespace ontogeny::experiments {

struct RunContext {
  const core::Config& config;
  const core::RunFolder& folder;
  // Set by Ctrl-C: stop soon, write what was measured, mark it incomplete.
  const std::atomic<bool>& stop_requested;
  bool show_progress = true;  // a progress bar on a terminal
};

class Experiment {
 public:
  virtual ~Experiment() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  // Every key run() reads, "seed" included.
  virtual core::ConfigSchema schema() const = 0;
  // Checks that need several keys at once; throws core::ConfigError. Runs before anything is
  // written.
  virtual void validate(const core::Config& /*config*/) const {}
  // Runs the protocol and writes summary.json, series.csv, report.html into ctx.folder. Returns
  // true if the run completed (false if stopped). Throws body::PhysicsError if the simulation
  // failed, after writing what it had.
  virtual bool run(const RunContext& ctx) = 0;
};

std::vector<std::unique_ptr<Experiment>> all_experiments();
// nullptr if there is no experiment of that name.
std::unique_ptr<Experiment> find_experiment(const std::string& name);

// Keys every experiment has.
core::ConfigSchema common_schema();

// Throws std::runtime_error, before any simulation, if report.html could not be drawn (the
// plotting library is missing).
void require_plotting_library();

// Wall-clock and body-time bookkeeping shared by every experiment's summary.json: experiment,
// seed, version, complete, sim_seconds, wall_seconds, real_time_factor.
class RunClock {
 public:
  RunClock() : start_(std::chrono::steady_clock::now()) {}
  double wall_seconds() const;
  nlohmann::json summary_header(const std::string& experiment, std::int64_t seed, bool complete,
                                double sim_seconds) const;

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace ontogeny::experiments
