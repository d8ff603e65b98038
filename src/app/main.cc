// The `ontogeny` program: run an experiment, list experiments and their keys.
//
// Exit codes: 0 done; 2 bad input (nothing written); 3 the simulation failed (what was measured
// is written, marked incomplete); 4 the protocol could not do all its parts with this config
// (likewise); 130 stopped by Ctrl-C (likewise).

#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "core/config.h"
#include "experiments/registry.h"
#include "experiments/runner.h"

namespace {

namespace core = ontogeny::core;
namespace ex = ontogeny::experiments;

// Written by the signal handler, read by the experiment between steps.
std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) { g_stop = true; }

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

int run_experiment(ex::RunRequest request, bool quiet) {
  std::signal(SIGINT, on_sigint);
  std::signal(SIGTERM, on_sigint);
  request.show_progress = !quiet && ::isatty(STDERR_FILENO) == 1;
  const ex::RunOutcome out = ex::run_command(request, ex::StopRequest(g_stop));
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
      std::printf("%s: %s\nreport: %s\n", request.experiment.c_str(),
                  out.complete ? "complete" : "stopped early; partial results marked complete: false",
                  (out.folder / "report.html").c_str());
  }
  return out.exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Ontogeny: robots that develop sensorimotor skills the way infants do"};
  app.require_subcommand(1);
  ex::RunRequest args;
  std::optional<std::int64_t> seed;
  std::string out, config_file;
  bool quiet = false;
  CLI::App* run = app.add_subcommand("run", "run an experiment and write its run folder");
  run->add_option("experiment", args.experiment, "experiment name (see `ontogeny list`)")
      ->required();
  run->add_option("--seed", seed, "random seed (same as --set seed=N)");
  run->add_option("--out", out, "run folder (default runs/EXPERIMENT-seedN)");
  run->add_option("--config", config_file, "a config.json to start from");
  run->add_option("--set", args.sets, "override a config key: --set key=value (repeatable)");
  run->add_flag("--quiet", quiet, "no progress bar");
  CLI::App* list = app.add_subcommand("list", "name the experiments and their settable keys");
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
    if (*run) {
      args.seed = seed;
      args.out = out;
      if (!config_file.empty()) args.config_file = config_file;
      return run_experiment(args, quiet);
    }
  } catch (const std::exception& e) {
    // Anything else is a bug or an environment problem (no GL, missing model files): say what.
    std::fprintf(stderr, "ontogeny: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
