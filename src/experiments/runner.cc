#include "experiments/runner.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <stdexcept>

#include "body/body.h"
#include "core/check.h"
#include "experiments/registry.h"
#include "report/report.h"

#ifndef ONTOGENY_VERSION
#define ONTOGENY_VERSION "unknown"
#endif

namespace ontogeny::experiments {
namespace {

// The summary's header: the same keys in every experiment's summary.json.
nlohmann::json summary_header(const std::string& experiment, std::int64_t seed, bool complete,
                              double sim_seconds, double wall_seconds) {
  nlohmann::json j;
  j["experiment"] = experiment;
  j["seed"] = seed;
  j["version"] = ONTOGENY_VERSION;
  j["complete"] = complete;
  j["sim_seconds"] = sim_seconds;
  j["wall_seconds"] = wall_seconds;
  j["real_time_factor"] = wall_seconds > 0 ? sim_seconds / wall_seconds : 0.0;
  return j;
}

// The files a run of this experiment writes, so that an earlier run's never sit beside ours.
std::vector<std::string> run_files(const Results& fresh) {
  std::vector<std::string> names{"summary.json", "report.html"};
  for (const TableFile& t : fresh.tables()) names.push_back(t.file);
  for (const JsonFile& d : fresh.documents()) names.push_back(d.file);
  return names;
}

// A reused folder may hold only the files a run of this experiment writes (which the run
// replaces), never another run's: the first other file in `dir`, if any.
std::optional<std::string> foreign_file(const std::filesystem::path& dir,
                                        const Experiment& experiment, const core::Config& config) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return std::nullopt;
  std::vector<std::string> ours = run_files(*experiment.make_results(config));
  ours.insert(ours.end(), {"config.json", ".ontogeny.lock"});
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && std::find(ours.begin(), ours.end(), name) == ours.end()) {
      return name;
    }
  }
  return std::nullopt;
}

void write_report(const Results& results, const RunStatus& status, const core::RunFolder& folder,
                  bool stopped) {
  report::Report report(results.report_title());
  if (!status.complete) {
    report.add_notice(
        !status.error.empty()
            ? "This run did not complete: the simulation failed (" + status.error +
                  "). What follows is what was measured before the failure."
            : std::string(stopped ? "This run did not complete: it was stopped early."
                                  : "This run did not complete: the protocol could not run all "
                                    "its parts.") +
                  " What follows is what was measured.");
  }
  results.draw_report(report, status);
  report.write(folder.file("report.html"));
}

// Every file but summary.json, then summary.json.
void write_results(const Experiment& experiment, const core::Config& config,
                   const Results& results, const RunStatus& status, bool stopped,
                   double wall_seconds, const core::RunFolder& folder) {
  for (const TableFile& t : results.tables()) folder.write_text(t.file, t.table.to_csv());
  for (const JsonFile& d : results.documents()) folder.write_json(d.file, d.content);
  write_report(results, status, folder, stopped);
  nlohmann::json summary = summary_header(experiment.name(), config.get_int("seed"),
                                          status.complete, results.sim_seconds, wall_seconds);
  if (!status.error.empty()) summary["error"] = status.error;
  const nlohmann::json metrics = results.summary();
  for (auto it = metrics.begin(); it != metrics.end(); ++it) {
    ONTOGENY_CHECK(!summary.contains(it.key()), "summary key '{}' is the runner's", it.key());
    summary[it.key()] = it.value();
  }
  folder.write_json("summary.json", summary);
}

}  // namespace

void require_plotting_library() {
  if (!std::ifstream(report::chartjs_path())) {
    throw std::runtime_error(
        fmt::format("cannot read the plotting library '{}'; run scripts/setup "
                    "(Debian package libjs-chart.js)",
                    report::chartjs_path().string()));
  }
}

RunOutcome run_in_folder(const Experiment& experiment, const core::Config& config,
                         const core::RunFolder& folder, const StopRequest& stop,
                         bool show_progress) {
  const auto start = std::chrono::steady_clock::now();
  require_plotting_library();  // fail before simulating, not after
  std::unique_ptr<Results> results = experiment.make_results(config);
  folder.remove_stale(run_files(*results));

  RunStatus status;
  bool finished = false;
  try {
    finished = experiment.run(RunContext{config, stop, show_progress}, *results);
  } catch (const body::PhysicsError& e) {
    status.error = e.what();
  }
  const bool stopped = stop.was_requested();
  status.complete = finished && !stopped && status.error.empty();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RunOutcome out;
  try {
    write_results(experiment, config, *results, status, stopped, wall, folder);
  } catch (const core::RunFolderError& e) {
    // summary.json comes last, so the folder has none: it does not claim to be whole.
    out.exit_code = kExitCannotWrite;
    out.folder = folder.path();
    out.message = fmt::format("{}; the run folder holds no summary.json, so it is incomplete",
                              e.what());
    return out;
  }

  out.complete = status.complete;
  out.folder = folder.path();
  out.message = status.error;
  // 130 means a stop request and nothing else.
  out.exit_code = !status.error.empty() ? kExitSimulationFailed
                  : status.complete     ? kExitComplete
                  : stopped             ? kExitStopped
                                        : kExitIncomplete;
  return out;
}

RunOutcome run_command(const RunRequest& request, const StopRequest& stop) {
  auto refused = [](std::string message) {
    RunOutcome out;
    out.exit_code = kExitBadInput;
    out.message = std::move(message);
    return out;
  };
  const std::unique_ptr<Experiment> experiment = find_experiment(request.experiment);
  if (!experiment) {
    return refused(fmt::format("unknown experiment '{}'; experiments: {}", request.experiment,
                               experiment_names()));
  }
  // Resolve and validate everything before anything is written.
  std::vector<std::string> sets = request.sets;
  if (request.seed) sets.push_back(fmt::format("seed={}", *request.seed));
  std::optional<core::Config> config;
  try {
    config = core::Config::resolve(experiment->schema(), request.config_file, sets);
    experiment->validate(*config);
  } catch (const core::ConfigError& e) {
    return refused(e.what());
  }
  const std::filesystem::path out =
      request.out.empty()
          ? std::filesystem::path(fmt::format("runs/{}-seed{}", experiment->name(),
                                              config->get_int("seed")))
          : request.out;
  if (const auto foreign = foreign_file(out, *experiment, *config)) {
    return refused(fmt::format(
        "output folder '{}' holds '{}', which is not a file of a {} run; choose an empty folder "
        "or another --out (nothing was changed)",
        out.string(), *foreign, experiment->name()));
  }
  std::optional<core::RunFolder> folder;
  try {
    folder = core::RunFolder::open(out);
    folder->write_json("config.json", config->to_json());
  } catch (const core::RunFolderError& e) {
    return refused(e.what());
  }
  return run_in_folder(*experiment, *config, *folder, stop, request.show_progress);
}

}  // namespace ontogeny::experiments
