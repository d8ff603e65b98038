#include "experiments/experiment.h"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

#include "experiments/handeye/handeye_experiment.h"
#include "experiments/pas/pas_arm_experiment.h"
#include "experiments/pas/pas_head_experiment.h"
#include "experiments/saccades/saccades_experiment.h"
#include "experiments/scaffolding/scaffolding_experiment.h"
#include "report/report.h"

#ifndef ONTOGENY_VERSION
#define ONTOGENY_VERSION "unknown"
#endif

namespace ontogeny::experiments {

std::vector<std::unique_ptr<Experiment>> all_experiments() {
  std::vector<std::unique_ptr<Experiment>> out;
  out.push_back(std::make_unique<HandEyeExperiment>());
  out.push_back(std::make_unique<PasHeadExperiment>());
  out.push_back(std::make_unique<PasArmExperiment>());
  out.push_back(std::make_unique<SaccadesExperiment>());
  out.push_back(std::make_unique<ScaffoldingExperiment>());
  return out;
}

std::unique_ptr<Experiment> find_experiment(const std::string& name) {
  for (auto& e : all_experiments()) {
    if (e->name() == name) return std::move(e);
  }
  return nullptr;
}

core::ConfigSchema common_schema() {
  core::ConfigSchema s;
  s.add_int("seed", 1, 0, 2147483647, "random seed; same seed and config, same summary.json");
  return s;
}

void require_plotting_library() {
  if (!std::ifstream(report::chartjs_path())) {
    throw std::runtime_error(
        fmt::format("cannot read the plotting library '{}'; run scripts/setup "
                    "(Debian package libjs-chart.js)",
                    report::chartjs_path().string()));
  }
}

double RunClock::wall_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

nlohmann::json RunClock::summary_header(const std::string& experiment, std::int64_t seed,
                                        bool complete, double sim_seconds) const {
  const double wall = wall_seconds();
  nlohmann::json j;
  j["experiment"] = experiment;
  j["seed"] = seed;
  j["version"] = ONTOGENY_VERSION;
  j["complete"] = complete;
  j["sim_seconds"] = sim_seconds;
  j["wall_seconds"] = wall;
  j["real_time_factor"] = wall > 0 ? sim_seconds / wall : 0.0;
  return j;
}

}  // namespace ontogeny::experiments
