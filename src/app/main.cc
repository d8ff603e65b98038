// The `ontogeny` program: run an experiment, list experiments and their keys.
//
// Exit codes: 0 done; 2 bad input (nothing written); 3 the simulation failed (what was measured
// is written, marked incomplete); 130 stopped by Ctrl-C (likewise written, marked incomplete).

#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "body/body.h"
#include "core/config.h"
#include "core/run_folder.h"
#include "experiments/experiment.h"

namespace {

namespace core = ontogeny::core;
namespace ex = ontogeny::experiments;

// Written by the signal handler, read by the experiment between steps.
std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) { g_stop = true; }

constexpr int kBadInput = 2;
constexpr int kSimulationFailed = 3;
constexpr int kInterrupted = 130;

int fail_input(const std::string& message) {
  std::fprintf(stderr, "ontogeny: %s\n", message.c_str());
  return kBadInput;
}

std::string experiment_names() {
  std::string out;
  for (const auto& e : ex::all_experiments()) out += (out.empty() ? "" : ", ") + e->name();
  return out;
}

int list_experiments() {
  for (const auto& e : ex::all_experiments()) {
    std::cout << e->name() << ": " << e->description() << "\n  keys (--set key=value):\n";
    const core::ConfigSchema schema = e->schema();
    for (const core::KeySpec& k : schema.keys()) {
      std::cout << fmt::format("    {:<28} default {:<8} {}; {}\n", k.key,
                               core::format_value(k.default_value), k.allowed(), k.help);
    }
  }
  return 0;
}

struct RunArgs {
  std::string experiment;
  std::optional<std::int64_t> seed;
  std::string out;
  std::string config_file;
  std::vector<std::string> sets;
  bool quiet = false;
};

int run_experiment(const RunArgs& args) {
  auto experiment = ex::find_experiment(args.experiment);
  if (!experiment) {
    return fail_input(fmt::format("unknown experiment '{}'; experiments: {}", args.experiment,
                                  experiment_names()));
  }
  // Resolve and validate everything before anything is written.
  std::vector<std::string> sets = args.sets;
  if (args.seed) sets.push_back(fmt::format("seed={}", *args.seed));
  std::optional<core::Config> config;
  try {
    std::optional<std::filesystem::path> file;
    if (!args.config_file.empty()) file = args.config_file;
    config = core::Config::resolve(experiment->schema(), file, sets);
    experiment->validate(*config);
  } catch (const core::ConfigError& e) {
    return fail_input(e.what());
  }
  const std::string out =
      args.out.empty() ? fmt::format("runs/{}-seed{}", experiment->name(), config->get_int("seed"))
                       : args.out;
  std::optional<core::RunFolder> folder;
  try {
    folder = core::RunFolder::open(out);
    folder->write_json("config.json", config->to_json());
  } catch (const core::RunFolderError& e) {
    return fail_input(e.what());
  }

  std::signal(SIGINT, on_sigint);
  std::signal(SIGTERM, on_sigint);
  const bool progress = !args.quiet && ::isatty(STDERR_FILENO) == 1;
  ex::RunContext ctx{*config, *folder, g_stop, progress};
  bool complete = false;
  try {
    complete = experiment->run(ctx);
  } catch (const ontogeny::body::PhysicsError& e) {
    std::fprintf(stderr, "ontogeny: the simulation failed: %s\n", e.what());
    std::fprintf(stderr, "ontogeny: partial results (complete: false) in %s\n",
                 folder->path().c_str());
    return kSimulationFailed;
  }
  std::printf("%s: %s\nreport: %s\n", experiment->name().c_str(),
              complete ? "complete" : "stopped early; partial results marked complete: false",
              folder->file("report.html").c_str());
  return complete ? 0 : kInterrupted;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Ontogeny: robots that develop sensorimotor skills the way infants do"};
  app.require_subcommand(1);
  RunArgs args;
  CLI::App* run = app.add_subcommand("run", "run an experiment and write its run folder");
  run->add_option("experiment", args.experiment, "experiment name (see `ontogeny list`)")
      ->required();
  run->add_option("--seed", args.seed, "random seed (same as --set seed=N)");
  run->add_option("--out", args.out, "run folder (default runs/EXPERIMENT-seedN)");
  run->add_option("--config", args.config_file, "a config.json to start from");
  run->add_option("--set", args.sets, "override a config key: --set key=value (repeatable)");
  run->add_flag("--quiet", args.quiet, "no progress bar");
  CLI::App* list = app.add_subcommand("list", "name the experiments and their settable keys");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadInput;
  }
  try {
    if (*list) return list_experiments();
    if (*run) return run_experiment(args);
  } catch (const std::exception& e) {
    // Anything else is a bug or an environment problem (no GL, missing model files): say what.
    std::fprintf(stderr, "ontogeny: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
