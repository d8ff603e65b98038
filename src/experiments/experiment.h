#pragma once
// The experiment extension point: one protocol per paper, run by `ontogeny run NAME`.
//
// An experiment is its protocol and its figures, nothing else. It declares its keys (an options
// struct bound once per key, core/keys.h), runs its protocol into a Results object that it
// fills as it goes, and that object knows its summary, its tables and how to draw its report.
// The shared runner (runner.h) does the rest for every experiment: the run folder and its stale
// files, the clock and real-time factor, stop requests and physics failures, and the order of
// writing. Add an experiment: derive from Experiment and Results, and add one line to
// registry.cc. docs/extending.md has the recipe.

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "body/image.h"
#include "core/check.h"
#include "core/config.h"
#include "core/keys.h"
#include "core/run_folder.h"

namespace ontogeny::report {
class Report;
}
namespace ontogeny::sim {
struct IcubPlatformParams;
}  // namespace ontogeny::sim

namespace ontogeny::body {
class Body;
}

namespace ontogeny::experiments {

// Whether the protocol should stop now: set by Ctrl-C. Protocols check it between steps and
// return early, leaving in their Results what was measured. Tests script it: a stop or an
// injected physics failure at the N-th check, so that a run can be interrupted at a known place.
class StopRequest {
 public:
  explicit StopRequest(const std::atomic<bool>& flag) : flag_(&flag) {}
  // A stop from the `checks`-th check on (counting from 1), or with `fail` a body::PhysicsError
  // thrown by that one check; otherwise the flag decides.
  StopRequest(const std::atomic<bool>& flag, std::int64_t checks, bool fail)
      : flag_(&flag), trigger_at_(checks), fail_(fail) {}

  bool requested() const;
  // Whether a stop was requested, without counting as a check (for the runner, after the run).
  bool was_requested() const;
  explicit operator bool() const { return requested(); }
  bool load() const { return requested(); }
  std::int64_t checks() const { return checks_; }  // how often requested() was asked
  // requested() as a callback, for a learner's long loop (training, cross-validation) that
  // polls it; the StopRequest must outlive the callback.
  std::function<bool()> as_callback() const {
    return [this] { return requested(); };
  }

 private:
  const std::atomic<bool>* flag_;
  std::int64_t trigger_at_ = -1;
  bool fail_ = false;
  mutable std::int64_t checks_ = 0;
};

// A learner's options with the run's stop request as their `stop_requested` callback.
template <class Options>
Options stoppable(Options options, const StopRequest& stop) {
  options.stop_requested = stop.as_callback();
  return options;
}

struct RunContext {
  const core::Config& config;
  const StopRequest& stop_requested;
  bool show_progress = true;  // a progress bar on a terminal
  // The run folder, for an experiment's checkpoints (null where a test runs a protocol bare).
  const core::RunFolder* folder = nullptr;
  // Go on from the folder's checkpoint (`ontogeny run EXPERIMENT --resume DIR`).
  bool resume = false;
};

// A resumable experiment's checkpoint in its run folder: written after each completed part,
// read by --resume, removed when a fresh run starts in the folder.
inline constexpr const char* kCheckpointFile = "checkpoint.cbor";

// How the run ended, for the report's opening lines.
struct RunStatus {
  bool complete = false;
  std::string error;  // the physics failure that ended the run, if any
};

// A CSV file of the run folder.
struct TableFile {
  std::string file;  // "series.csv"
  core::SeriesTable table;
};

// A JSON file of the run folder besides summary.json: learned memory, for example.
struct JsonFile {
  std::string file;  // "memory.json"
  nlohmann::json content;
};

// What a run measured. The protocol fills it as it runs, so that whatever it holds when the run
// stops or fails is what gets written. All methods must work on a fresh (empty) object too: the
// runner asks a fresh one for its file names, to remove files an earlier run left.
class Results {
 public:
  virtual ~Results() = default;
  // Body time simulated so far, seconds.
  double sim_seconds = 0.0;
  // The viewer's insets: the image each camera last gave the learner, developed as it sees at
  // its stage. Filled only where keep_views is set before the run (a copy a frame, which a plain
  // run need not pay), and only by experiments whose vision develops; read like caption().
  bool keep_views = false;
  std::map<std::string, body::ImageRGB> views;

  // The headline metrics: a flat JSON object. The runner adds experiment, seed, version,
  // complete, sim_seconds, wall_seconds, real_time_factor (and error, after a failure).
  virtual nlohmann::json summary() const = 0;
  // The CSV files, always the same names whatever the run measured.
  virtual std::vector<TableFile> tables() const = 0;
  // Further JSON files (learned memory); none by default.
  virtual std::vector<JsonFile> documents() const { return {}; }
  // report.html: its title, then its content below the runner's notice of an incomplete run.
  virtual std::string report_title() const = 0;
  virtual void draw_report(report::Report& report, const RunStatus& status) const = 0;
  // The run's phase and a few key numbers as they stand, for the video's and the viewer's
  // overlay: short lines separated by '\n'; "" by default. Called between the protocol's steps
  // (from inside the body's advance), so it reads only what the protocol has filled so far.
  virtual std::string caption() const { return ""; }
  // Where the learner is reaching now, world frame, for the viewer's marker; none by default.
  // Read like caption(), from inside the body's advance.
  virtual std::vector<Eigen::Vector3d> targets() const { return {}; }
};

class Experiment {
 public:
  virtual ~Experiment() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  // Every key the protocol reads, "seed" included: core::declare_keys of the experiment's
  // settings, whose bind() starts with bind_seed().
  virtual core::ConfigSchema schema() const = 0;
  // Checks that need several keys at once, or files the keys name; throws core::ConfigError.
  // Runs before anything is written.
  virtual void validate(const core::Config& /*config*/) const {}
  // A fresh, empty Results of this experiment's kind for a run with `config`.
  virtual std::unique_ptr<Results> make_results(const core::Config& config) const = 0;
  // Runs the protocol into `results` (made by make_results). Returns true when the protocol ran
  // to its end; false when it stopped early (ctx.stop_requested) or could not do all its parts.
  // Throws body::PhysicsError when the simulation fails; the runner writes what `results` holds.
  virtual bool run(const RunContext& ctx, Results& results) const = 0;
  // Whether run() writes checkpoints to ctx.folder and can go on from one (ctx.resume).
  virtual bool resumable() const { return false; }
};

// Binds the key every experiment has, "seed"; call it first in a settings struct's bind().
void bind_seed(core::Keys& keys, std::int64_t& seed);

// The iCub platform's morphology and physics keys, for the experiments on it:
// robot.upper_arm_length and robot.forearm_length (both arms), robot.timestep, robot.contacts.
void bind_icub_body(core::Keys& keys, sim::IcubPlatformParams& robot);

// For validate(): calls `build` (which makes the platform a run will use, from the config) and
// turns a model MuJoCo rejects into a core::ConfigError, so that a bad model file or a morphology
// MuJoCo cannot compile is refused before anything is written.
void require_model_builds(const std::function<void()>& build);

// `results` as the experiment's own kind (a bug, not bad input, if it is another).
template <class R>
R& results_as(Results& results) {
  R* typed = dynamic_cast<R*>(&results);
  ONTOGENY_CHECK(typed != nullptr, "results of the wrong kind for this experiment");
  return *typed;
}

// Keeps `total` current with a body's time: on destruction, also when a PhysicsError unwinds
// the protocol, it adds the time the body simulated since this keeper was made.
class SimTimeKeeper {
 public:
  SimTimeKeeper(double& total, const body::Body& body);
  ~SimTimeKeeper();
  SimTimeKeeper(const SimTimeKeeper&) = delete;
  SimTimeKeeper& operator=(const SimTimeKeeper&) = delete;

 private:
  double& total_;
  const body::Body& body_;
  double start_;
};

// A summary value: the number, or JSON null for none (nullopt, NaN or infinite).
nlohmann::json number_or_null(std::optional<double> value);

}  // namespace ontogeny::experiments
