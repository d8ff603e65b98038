#include "experiments/runner.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <stdexcept>

#include "body/body.h"
#include "core/check.h"
#include "core/video_encoder.h"
#include "experiments/registry.h"
#include "report/report.h"
#include "sim/body_watch.h"
#include "sim/video_recorder.h"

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
  std::vector<std::string> names{"summary.json", "report.html", kVideoFile};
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
  ours.insert(ours.end(), {"config.json", ".ontogeny.lock", kCheckpointFile});
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && std::find(ours.begin(), ours.end(), name) == ours.end()) {
      return name;
    }
  }
  return std::nullopt;
}

// The video's options when the config asks for one.
std::optional<sim::VideoOptions> video_options(const core::Config& config) {
  if (!config.schema().find("video.record") || !config.get_bool("video.record")) {
    return std::nullopt;
  }
  sim::VideoOptions o;
  o.period_s = config.get_double("video.period_s");
  o.max_frames = static_cast<int>(config.get_int("video.max_frames"));
  o.fps = config.get_double("video.fps");
  return o;
}

// What the video came to, for the report and the command's warning.
struct VideoNote {
  int frames = 0;
  double covered_s = 0.0;
  int time_lapse = 1;
  std::string error;
};

// Runs the protocol, recording every body it makes when the config asks for a video. A video
// that cannot be made is a note, never the run's failure.
bool run_protocol(const Experiment& experiment, const RunContext& ctx, Results& results,
                  const core::RunFolder& folder, std::optional<VideoNote>* note) {
  const std::optional<sim::VideoOptions> options = video_options(ctx.config);
  if (!options) return experiment.run(ctx, results);
  const std::string title =
      fmt::format("{}, seed {}", experiment.name(), ctx.config.get_int("seed"));
  std::unique_ptr<sim::VideoRecorder> video;
  try {
    video =
        std::make_unique<sim::VideoRecorder>(folder.file(kVideoFile), *options, [&results, title] {
          const std::string c = results.caption();
          return c.empty() ? title : title + "\n" + c;
        });
  } catch (const std::runtime_error& e) {
    *note = VideoNote{.error = e.what()};
    return experiment.run(ctx, results);
  }
  // The video ends however the protocol does: completed, stopped, or a physics failure.
  struct Finish {
    sim::VideoRecorder& v;
    std::optional<VideoNote>* note;
    ~Finish() {
      const std::string error = v.finish();
      *note = VideoNote{v.frames(), v.covered_seconds(), v.time_lapse(), error};
    }
  } finish{*video, note};
  const sim::ScopedBodyWatch watch(video->observer_factory());
  return experiment.run(ctx, results);
}

// The report's video section.
void add_video(report::Report& report, const VideoNote& v) {
  std::string caption = fmt::format(
      "{} frames over {:.1f} s of body time; left: the scene from a free camera; right: the "
      "robot's cameras, as it sees them.",
      v.frames, v.covered_s);
  if (v.time_lapse > 1) {
    caption += fmt::format(
        " To keep the file small, frames grow further apart as the run goes on: the end plays "
        "{}x faster than the start (the overlay says how much).",
        v.time_lapse);
  }
  report.add_video("Video of the run", kVideoFile, sim::VideoRecorder::kWidth, caption);
}

void write_report(const Results& results, const RunStatus& status, const core::RunFolder& folder,
                  bool stopped, const std::optional<VideoNote>& video) {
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
  if (video && video->frames > 0 && std::filesystem::exists(folder.file(kVideoFile))) {
    add_video(report, *video);
  }
  results.draw_report(report, status);
  report.write(folder.file("report.html"));
}

// Every file but summary.json, then summary.json.
void write_results(const Experiment& experiment, const core::Config& config, const Results& results,
                   const RunStatus& status, bool stopped, double wall_seconds,
                   const core::RunFolder& folder, const std::optional<VideoNote>& video) {
  for (const TableFile& t : results.tables()) folder.write_text(t.file, t.table.to_csv());
  for (const JsonFile& d : results.documents()) folder.write_json(d.file, d.content);
  write_report(results, status, folder, stopped, video);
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
                         bool show_progress, bool resume) {
  const auto start = std::chrono::steady_clock::now();
  require_plotting_library();  // fail before simulating, not after
  std::unique_ptr<Results> results = experiment.make_results(config);
  std::vector<std::string> stale = run_files(*results);
  if (!resume) stale.push_back(kCheckpointFile);  // a fresh run never goes on from an old one
  folder.remove_stale(stale);

  RunStatus status;
  bool finished = false;
  std::optional<VideoNote> video;
  try {
    finished =
        run_protocol(experiment, RunContext{config, stop, show_progress, &folder, resume}, *results,
                     folder, &video);
  } catch (const body::PhysicsError& e) {
    status.error = e.what();
  }
  const bool stopped = stop.was_requested();
  status.complete = finished && !stopped && status.error.empty();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RunOutcome out;
  try {
    write_results(experiment, config, *results, status, stopped, wall, folder, video);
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
  if (video && !video->error.empty()) {
    out.warning = fmt::format("no video.mp4 ({}); the run's results are whole", video->error);
  }
  // 130 means a stop request and nothing else.
  out.exit_code = !status.error.empty() ? kExitSimulationFailed
                  : status.complete     ? kExitComplete
                  : stopped             ? kExitStopped
                                        : kExitIncomplete;
  return out;
}

core::ConfigSchema run_keys() {
  core::ConfigSchema s;
  s.add_bool("video.record", false,
             "write video.mp4: the scene beside the robot's cameras, with the phase (needs "
             "ffmpeg)")
      .add_double("video.period_s", 0.1, 0.001, 1000.0,
                  "body seconds between frames at the start; the spacing doubles after each "
                  "tenth of video.max_frames")
      .add_int("video.max_frames", 1200, 1, 100000, "frames at most, whatever the run's length")
      .add_double("video.fps", 10.0, 1.0, 120.0, "playback frames per second");
  return s;
}

core::ConfigSchema run_schema(const Experiment& experiment) {
  core::ConfigSchema schema = experiment.schema();
  schema.merge(run_keys());
  return schema;
}

namespace {

// config.json: the resolved config, without the video's keys when there is no video (a run
// without video writes what runs always did; its repeat with --config gets the same defaults).
nlohmann::json config_document(const core::Config& config) {
  nlohmann::json j = config.to_json();
  if (!video_options(config)) j.erase("video");
  return j;
}

// Why `--resume DIR` cannot be done, if it cannot: the experiment writes no checkpoints, the
// command also sets keys (a resumed run is the run it continues), or DIR holds no config.json.
std::optional<std::string> resume_refusal(const RunRequest& request, const Experiment& experiment) {
  const std::filesystem::path& dir = *request.resume;
  if (!experiment.resumable()) {
    return fmt::format("{} writes no checkpoints, so it cannot be resumed; run it again instead",
                       experiment.name());
  }
  if (!request.sets.empty() || request.seed || request.config_file || !request.out.empty()) {
    return fmt::format(
        "--resume {} goes on with that folder's config.json; it takes no --set, --seed, "
        "--config or --out",
        dir.string());
  }
  if (!std::filesystem::is_regular_file(dir / "config.json")) {
    return fmt::format("--resume {}: no config.json there, so it is not a run folder",
                       dir.string());
  }
  return std::nullopt;
}

}  // namespace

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
  if (request.resume) {
    if (const auto why = resume_refusal(request, *experiment)) return refused(*why);
  }
  // Resolve and validate everything before anything is written.
  std::vector<std::string> sets = request.sets;
  if (request.seed) sets.push_back(fmt::format("seed={}", *request.seed));
  const std::optional<std::filesystem::path> config_file =
      request.resume ? std::optional(*request.resume / "config.json") : request.config_file;
  std::optional<core::Config> config;
  try {
    config = core::Config::resolve(run_schema(*experiment), config_file, sets);
    experiment->validate(*config);
  } catch (const core::ConfigError& e) {
    return refused(e.what());
  }
  if (video_options(*config)) {
    if (const auto why = core::video_unavailable()) {
      return refused(fmt::format("video.record: no video can be made here: {}", *why));
    }
  }
  const std::filesystem::path out =
      request.resume ? *request.resume
      : request.out.empty()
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
    folder->write_json("config.json", config_document(*config));
  } catch (const core::RunFolderError& e) {
    return refused(e.what());
  }
  return run_in_folder(*experiment, *config, *folder, stop, request.show_progress,
                       request.resume.has_value());
}

}  // namespace ontogeny::experiments
