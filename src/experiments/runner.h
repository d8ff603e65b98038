#pragma once
// The shared runner: everything about a run that is not the experiment's protocol.
//
// For every experiment alike it resolves and validates the config before anything is written,
// opens the run folder and writes config.json, removes the files an earlier run left there
// (summary.json, report.html and the files the experiment's Results declare), keeps the clock,
// and writes the results when the protocol returns, when it was stopped, and when the
// simulation failed: whatever was measured is written, marked complete: false, with a notice at
// the top of the report. summary.json is written last, after every other file, so a summary
// that exists and says complete means the folder is whole.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/run_folder.h"
#include "experiments/experiment.h"

namespace ontogeny::experiments {

// Exit codes of `ontogeny run`.
inline constexpr int kExitComplete = 0;
inline constexpr int kExitCannotWrite = 1;  // the results could not be written (a full disk)
inline constexpr int kExitBadInput = 2;          // nothing was written
inline constexpr int kExitSimulationFailed = 3;  // what was measured is written, incomplete
inline constexpr int kExitIncomplete = 4;  // ran, but the protocol could not do all its parts
inline constexpr int kExitStopped = 130;   // stopped by a request; what was measured is written

// One `ontogeny run` command line.
struct RunRequest {
  std::string experiment;
  std::optional<std::int64_t> seed;
  std::filesystem::path out;  // empty: runs/EXPERIMENT-seedN
  std::optional<std::filesystem::path> config_file;
  std::vector<std::string> sets;  // "key=value", applied after the config file
  bool show_progress = false;
  // Go on from this run folder's checkpoint with its config.json (a resumable experiment only).
  std::optional<std::filesystem::path> resume;
};

struct RunOutcome {
  int exit_code = kExitComplete;
  bool complete = false;
  std::string message;           // what went wrong: the bad input, or the physics failure
  std::string warning;           // a problem that spared the results (the video could not be made)
  std::filesystem::path folder;  // the run folder; empty when the input was refused
};

// The keys every run has besides its experiment's: the video's (video.record, video.period_s,
// video.max_frames, video.fps; docs/video-and-viewer.md). config.json holds them only when
// video.record is on, so a run without video writes what it always did.
core::ConfigSchema run_keys();
// The experiment's keys and run_keys(): what `ontogeny run` resolves a config against.
core::ConfigSchema run_schema(const Experiment& experiment);
// The run's video file in its folder.
inline constexpr const char* kVideoFile = "video.mp4";

// Runs one command: bad input (unknown experiment or key, a value out of range, an unwritable
// folder) is an outcome with exit code 2 and nothing written, never an exception.
RunOutcome run_command(const RunRequest& request, const StopRequest& stop);

// Runs `experiment` with a resolved, validated `config` into `folder` (config.json already
// there), and writes its results.
RunOutcome run_in_folder(const Experiment& experiment, const core::Config& config,
                         const core::RunFolder& folder, const StopRequest& stop,
                         bool show_progress, bool resume = false);

// Throws std::runtime_error, before any simulation, if report.html could not be drawn (the
// plotting library is missing).
void require_plotting_library();

}  // namespace ontogeny::experiments
