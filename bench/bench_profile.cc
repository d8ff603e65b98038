// Where each experiment's wall time goes (issue 18): runs the real protocol, at its defaults or
// with key=value overrides, with the section profiler on (core/profile.h), and prints one table
// per experiment: per rendered frame and per simulated second, the scene update, rasterisation,
// readback, image conversion, detectors, learner, physics and bookkeeping (the rest).
//
//   build/bench/ontogeny_bench_profile                       # all five, seed 1, defaults
//   build/bench/ontogeny_bench_profile pas-head saccades     # some
//   build/bench/ontogeny_bench_profile handeye --set handeye.movements=50
//
// A plain timing harness, not Google Benchmark: one run of a protocol is the unit, and its mix of
// frames, steps and learning is what we want to see, not a repeated micro-loop. Wall-clock
// figures on a shared machine: compare two builds side by side, never across days.

#include <fmt/format.h>
#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/profile.h"
#include "experiments/experiment.h"
#include "experiments/registry.h"

namespace {

using namespace ontogeny;
using core::ProfileSection;

struct Request {
  std::vector<std::string> experiments;
  std::vector<std::string> overrides;  // key=value, applied to every experiment that has the key
};

Request parse(int argc, char** argv) {
  Request r;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--set" && i + 1 < argc) {
      r.overrides.push_back(argv[++i]);
    } else {
      r.experiments.push_back(a);
    }
  }
  if (r.experiments.empty()) {
    for (const auto& e : experiments::all_experiments()) r.experiments.push_back(e->name());
  }
  return r;
}

// The overrides whose key this experiment declares.
std::vector<std::string> overrides_for(const core::ConfigSchema& schema,
                                       const std::vector<std::string>& all) {
  std::vector<std::string> mine;
  for (const auto& kv : all) {
    if (schema.find(kv.substr(0, kv.find('='))) != nullptr) mine.push_back(kv);
  }
  return mine;
}

// CPU seconds of this process, all threads (llvmpipe's included): on a shared machine a steadier
// measure of the work than wall time, which also counts waiting for a core.
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * t.tv_usec; };
  return seconds(u.ru_utime) + seconds(u.ru_stime);
}

struct Profiled {
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;
  double sim_seconds = 0.0;
  core::ProfileTotals totals;
};

Profiled profile_run(const experiments::Experiment& experiment, const core::Config& config) {
  const std::atomic<bool> never{false};
  const experiments::StopRequest stop(never);
  const experiments::RunContext ctx{config, stop, /*show_progress=*/false};
  auto results = experiment.make_results(config);
  core::enable_profiling(true);
  const double cpu_start = process_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  experiment.run(ctx, *results);
  Profiled p;
  p.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  p.cpu_seconds = process_cpu_seconds() - cpu_start;
  p.totals = core::profile_totals();
  core::enable_profiling(false);
  p.sim_seconds = results->sim_seconds;
  return p;
}

void print_row(const char* what, double seconds, const Profiled& p, double frames) {
  fmt::print("| {} | {:.1f} | {:.0f}% | {} |\n", what, 1e3 * seconds / p.sim_seconds,
             100.0 * seconds / p.wall_seconds,
             frames > 0 ? fmt::format("{:.3f}", 1e3 * seconds / frames) : std::string("-"));
}

void print_table(const std::string& name, const Profiled& p) {
  const double frames = static_cast<double>(p.totals.calls_of(ProfileSection::kSceneUpdate));
  fmt::print("\n### {}\n\n", name);
  fmt::print(
      "wall {:.2f} s (CPU {:.2f} s) for {:.1f} s simulated: real_time_factor {:.1f} (by CPU "
      "time {:.1f}); {:.0f} frames rendered ({:.1f} per simulated second)\n\n",
      p.wall_seconds, p.cpu_seconds, p.sim_seconds, p.sim_seconds / p.wall_seconds,
      p.sim_seconds / p.cpu_seconds, frames, frames / p.sim_seconds);
  fmt::print("| section | ms per simulated s | share of wall | ms per frame |\n|---|---|---|---|\n");
  double accounted = 0.0;
  for (int s = 0; s < static_cast<int>(ProfileSection::kCount); ++s) {
    const auto section = static_cast<ProfileSection>(s);
    accounted += p.totals.of(section);
    print_row(core::profile_section_name(section), p.totals.of(section), p, frames);
  }
  print_row("bookkeeping (the rest)", p.wall_seconds - accounted, p, frames);
  print_row("**total**", p.wall_seconds, p, frames);
}

}  // namespace

int main(int argc, char** argv) {
  const Request request = parse(argc, argv);
  for (const std::string& name : request.experiments) {
    const auto experiment = experiments::find_experiment(name);
    if (!experiment) {
      std::cerr << "unknown experiment '" << name << "'; expected one of "
                << experiments::experiment_names() << "\n";
      return 2;
    }
    const core::ConfigSchema schema = experiment->schema();
    const core::Config config =
        core::Config::resolve(schema, std::nullopt, overrides_for(schema, request.overrides));
    experiment->validate(config);
    print_table(name, profile_run(*experiment, config));
    std::fflush(stdout);
  }
  return 0;
}
