// The `ontogeny` program: run an experiment, sweep one over seeds and conditions, list experiments
// and their keys.
//
// Exit codes: 0 done; 1 the results could not be written, or the environment failed (out of
// memory, no GL, a crash): the folder has no summary.json; 2 bad input (nothing written); 3 the
// simulation failed (what was measured is written, marked incomplete); 4 the protocol could not
// do all its parts with this config (likewise); 130 stopped by Ctrl-C (likewise; a second Ctrl-C
// exits at once, leaving no summary.json). docs/development.md has the table.

#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <vector>

#include "core/config.h"
#include "core/run_folder.h"
#include "experiments/registry.h"
#include "experiments/runner.h"
#include "sim/errors.h"
#include "sweep/slurm_backend.h"
#include "sweep/sweep.h"
#include "sweep/sweep_summary.h"
#include "viewer/viewer.h"

namespace {

namespace core = ontogeny::core;
namespace ex = ontogeny::experiments;

// Written by the signal handler, read by the experiment between steps.
std::atomic<bool> g_stop{false};

void say(const char* text) { (void)!::write(STDERR_FILENO, text, std::strlen(text)); }

// The first Ctrl-C asks the run to stop and write what it measured; a second one exits at once,
// removing the temporary file of a write in progress (the folder then has no summary.json, so it
// does not claim to be whole). Only async-signal-safe calls here.
extern "C" void on_stop_signal(int) {
  if (!g_stop.exchange(true)) return;
  ontogeny::core::remove_unfinished_write();
  say("\nontogeny: stopped at once (second stop request); the run folder has no summary.json\n");
  ::_exit(ex::kExitStopped);
}

// A crash inside a library (OSMesa's rasteriser does not check every allocation, and crashes
// when the address space runs out) ends with one line and exit 1, not a bare "Segmentation
// fault"; the message is composed at start-up, since a handler cannot format.
char g_crash_message[512];
extern "C" void on_crash(int) {
  ontogeny::core::remove_unfinished_write();
  say(g_crash_message);
  ::_exit(1);
}

// The address-space limit, if one is set: a likely cause of a library's failure.
std::string memory_hint() {
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return "";
  return fmt::format(" (the address space is limited to {} KiB by ulimit -v: out of memory?)",
                     limit.rlim_cur / 1024);
}

void install_crash_handler() {
#if !defined(__SANITIZE_ADDRESS__)  // ASan reports crashes itself, better
  const std::string hint = memory_hint();
  std::snprintf(g_crash_message, sizeof(g_crash_message),
                "\nontogeny: crashed%s; the run folder has no summary.json\n",
                hint.empty() ? " (a bug, or out of memory)" : hint.c_str());
  // Its own stack, so that a stack overflow can still report.
  static std::vector<char> stack(64 * 1024);
  stack_t ss{};
  ss.ss_sp = stack.data();
  ss.ss_size = stack.size();
  ::sigaltstack(&ss, nullptr);
  struct sigaction sa {};
  sa.sa_handler = on_crash;
  sa.sa_flags = SA_ONSTACK | SA_RESETHAND;
  for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE}) ::sigaction(sig, &sa, nullptr);
#endif
}

void list_keys(const core::ConfigSchema& schema) {
  for (const core::KeySpec& k : schema.keys()) {
    std::cout << fmt::format("    {:<28} default {:<8} {}; {}\n", k.key,
                             core::format_value(k.default_value), k.allowed(), k.help);
  }
}

int list_experiments() {
  for (const auto& e : ex::all_experiments()) {
    std::cout << e->name() << ": " << e->description() << "\n  keys (--set key=value):\n";
    list_keys(e->schema());
  }
  std::cout << "every experiment: the video (--video is --set video.record=true):\n";
  list_keys(ex::run_keys());
  return 0;
}

int run_experiment(ex::RunRequest request, bool quiet) {
  request.show_progress = !quiet && ::isatty(STDERR_FILENO) == 1;
  const ex::RunOutcome out = ex::run_command(request, ex::StopRequest(g_stop));
  if (!out.warning.empty()) std::fprintf(stderr, "ontogeny: warning: %s\n", out.warning.c_str());
  switch (out.exit_code) {
    case ex::kExitBadInput:
      std::fprintf(stderr, "ontogeny: %s\n", out.message.c_str());
      break;
    case ex::kExitSimulationFailed:
      std::fprintf(stderr, "ontogeny: the simulation failed: %s\n", out.message.c_str());
      std::fprintf(stderr, "ontogeny: partial results (complete: false) in %s\n",
                   out.folder.c_str());
      break;
    case ex::kExitCannotWrite:
      std::fprintf(stderr, "ontogeny: could not write the results: %s\n", out.message.c_str());
      break;
    case ex::kExitIncomplete:
      std::fprintf(stderr,
                   "ontogeny: %s could not carry out every part of its protocol with this config; "
                   "what it did is in %s (complete: false; summary.json says what is missing)\n",
                   request.experiment.c_str(), out.folder.c_str());
      break;
    default:
      std::printf(
          "%s: %s\nreport: %s\n", request.experiment.c_str(),
          out.complete ? "complete" : "stopped early; partial results marked complete: false",
          (out.folder / "report.html").c_str());
  }
  return out.exit_code;
}

// The sweep's backend and its options, as given on the command line.
struct SweepBackend {
  std::string name = "local";
  bool workers_given = false;
  ontogeny::sweep::SlurmOptions slurm;
};

// Bad combinations of backend options, refused before anything is written.
void check_backend(const SweepBackend& backend) {
  namespace sw = ontogeny::sweep;
  if (backend.name == "slurm") {
    if (backend.workers_given) {
      throw std::invalid_argument(
          "--workers is for --backend local; on Slurm the cluster decides how many runs go at "
          "once");
    }
    sw::check_slurm_client();
    return;
  }
  if (backend.name != "local") {
    throw std::invalid_argument("--backend '" + backend.name + "': expected local or slurm");
  }
  if (!backend.slurm.partition.empty() || !backend.slurm.time_limit.empty()) {
    throw std::invalid_argument("--partition and --time-limit are for --backend slurm");
  }
}

// `ontogeny sweep`: validates every condition, runs the incomplete runs, writes the aggregate.
// Exit 0 when every run is complete, 2 for bad input (a Slurm backend without Slurm's commands
// included), 130 when stopped, 4 when runs failed, 1 when the cluster refused or lost the sweep.
int run_sweep(ontogeny::sweep::SweepPlan plan, const std::string& seeds,
              const std::vector<std::string>& grid, const SweepBackend& backend) {
  namespace sw = ontogeny::sweep;
  try {
    check_backend(backend);
    plan.seeds = sw::parse_seeds(seeds);
    for (const std::string& g : grid) plan.grid.push_back(sw::parse_grid(g));
    sw::validate_plan(plan);
    sw::record_plan(plan);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "ontogeny: %s\n", e.what());
    return ex::kExitBadInput;
  } catch (const sw::SlurmError& e) {
    std::fprintf(stderr, "ontogeny: %s\n", e.what());
    return ex::kExitBadInput;
  }
  const std::vector<sw::SweepRun> runs = sw::expand(plan);
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
  sw::SweepOutcome out;
  try {
    out = backend.name == "slurm" ? sw::run_slurm(plan, runs, self, backend.slurm, g_stop)
                                  : sw::run_local(plan, runs, self, g_stop);
  } catch (const sw::SlurmError& e) {
    std::fprintf(stderr, "ontogeny: %s\n", e.what());
    return 1;
  }
  sw::write_sweep_outputs(plan, runs);
  std::printf("sweep %s: %zu runs; %d run now, %d already complete, %d failed%s\nreport: %s\n",
              plan.experiment.c_str(), runs.size(), out.ran, out.kept, out.failed,
              out.stopped ? "; stopped (run the same command again to resume)" : "",
              (plan.out / "report.html").c_str());
  if (out.stopped) return ex::kExitStopped;
  return out.failed > 0 ? ex::kExitIncomplete : 0;
}

// `ontogeny view`: 0 when the window was closed or the run ended, 2 for bad input, 1 when no
// window could be opened.
int view_live(const ontogeny::viewer::ViewRequest& request) {
  const ontogeny::viewer::ViewOutcome out = ontogeny::viewer::view(request, g_stop);
  if (!out.message.empty()) {
    std::fprintf(out.exit_code == 0 ? stdout : stderr, "ontogeny: %s\n", out.message.c_str());
  }
  return out.exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  // First, so that a Ctrl-C during start-up (model builds take a fraction of a second) is a stop
  // request like any other, not the default death.
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  ontogeny::sim::install_mujoco_handlers();
  install_crash_handler();
  CLI::App app{"Ontogeny: robots that develop sensorimotor skills the way infants do"};
  app.require_subcommand(1);
  ex::RunRequest args;
  std::string seed, out, config_file, resume;
  bool quiet = false, video = false;
  CLI::App* run = app.add_subcommand("run", "run an experiment and write its run folder");
  run->add_option("experiment", args.experiment, "experiment name (see `ontogeny list`)")
      ->required();
  // Text, checked by the config like --set seed=N: CLI11 would saturate an overlong number.
  run->add_option("--seed", seed, "random seed (same as --set seed=N)");
  run->add_option("--out", out, "run folder (default runs/EXPERIMENT-seedN)");
  run->add_option("--config", config_file, "a config.json to start from");
  run->add_option("--set", args.sets, "override a config key: --set key=value (repeatable)");
  run->add_flag("--quiet", quiet, "no progress bar");
  run->add_flag("--video", video, "write video.mp4 (same as --set video.record=true)");
  run->add_option("--resume", resume,
                  "go on from this run folder's last checkpoint, with its config.json (infant)");
  CLI::App* list = app.add_subcommand("list", "name the experiments and their settable keys");
  ontogeny::sweep::SweepPlan plan;
  std::string sweep_seeds, sweep_out;
  SweepBackend backend;
  std::vector<std::string> grid;
  CLI::App* sweep = app.add_subcommand(
      "sweep", "run an experiment over seeds and conditions, one run folder each, and aggregate");
  sweep->add_option("experiment", plan.experiment, "experiment name")->required();
  sweep->add_option("--seeds", sweep_seeds, "seeds: 1-20, or 1,3,5-9")->required();
  sweep->add_option("--grid", grid, "a key and its values: --grid key=v1,v2 (repeatable)");
  sweep->add_option("--set", plan.sets, "a key for every run: --set key=value (repeatable)");
  CLI::Option* workers =
      sweep->add_option("--workers", plan.workers, "runs at once (local backend; default 2)");
  sweep->add_option("--backend", backend.name,
                    "local (processes on this machine) or slurm (a job array via sbatch)");
  sweep->add_option("--partition", backend.slurm.partition,
                    "Slurm partition (default: the cluster's default)");
  sweep->add_option("--time-limit", backend.slurm.time_limit,
                    "Slurm time limit per run, as sbatch --time takes it (e.g. 30, 2:00:00)");
  sweep->add_option("--out", sweep_out, "the sweep's folder")->required();
  ontogeny::viewer::ViewRequest view_request;
  std::string view_model;
  CLI::App* view = app.add_subcommand(
      "view", "watch an experiment run live in a window, or look at a model file");
  view->add_option("experiment", view_request.experiment, "experiment name (or --model)");
  view->add_option("--model", view_model, "a platform template or MJCF file (an object file)");
  view->add_option("--set", view_request.sets, "override a config key: --set key=value");
  view->add_flag("--paused", view_request.paused, "start paused (a model file always does)");
  view->add_option("--frames", view_request.frames,
                   "draw every control period and quit after this many frames (tests)");
  view->add_option("--screenshot", view_request.screenshot,
                   "with --frames: write the window as a PNG at the last frame");
  // CLI11 would only say "A subcommand is required": name the word typed.
  if (argc > 1 && argv[1][0] != '-' && std::string(argv[1]) != "run" &&
      std::string(argv[1]) != "list" && std::string(argv[1]) != "sweep" &&
      std::string(argv[1]) != "view") {
    std::fprintf(stderr,
                 "ontogeny: unknown command '%s'; commands: run, sweep, view, list (see --help)\n",
                 argv[1]);
    return ex::kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return ex::kExitBadInput;
  }
  try {
    if (*list) return list_experiments();
    if (*view) {
      view_request.model = view_model;
      return view_live(view_request);
    }
    if (*sweep) {
      plan.out = sweep_out;
      backend.workers_given = workers->count() > 0;
      return run_sweep(plan, sweep_seeds, grid, backend);
    }
    if (*run) {
      if (!seed.empty()) args.sets.push_back("seed=" + seed);
      if (video) args.sets.push_back("video.record=true");
      args.out = out;
      if (!config_file.empty()) args.config_file = config_file;
      if (!resume.empty()) args.resume = resume;
      return run_experiment(args, quiet);
    }
  } catch (const std::bad_alloc& e) {
    std::fprintf(stderr, "ontogeny: out of memory (%s)%s; the run folder has no summary.json\n",
                 e.what(), memory_hint().c_str());
    return 1;
  } catch (const std::exception& e) {
    // Anything else is a bug or an environment problem (no GL, missing model files): say what.
    std::fprintf(stderr, "ontogeny: error: %s%s\n", e.what(), memory_hint().c_str());
    return 1;
  }
  return 0;
}
