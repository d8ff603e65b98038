#pragma once
// TEMPORARY, while the experiments move onto the skeleton one by one: the old interface, in
// which run() wrote its own files. Deleted once every experiment derives from Experiment.

#include <atomic>
#include <chrono>

#include "experiments/experiment.h"

namespace ontogeny::experiments {

struct LegacyRunContext {
  const core::Config& config;
  const core::RunFolder& folder;
  const std::atomic<bool>& stop_requested;
  bool show_progress = true;
};

class LegacyExperiment : public Experiment {
 public:
  std::unique_ptr<Results> make_results(const core::Config&) const override { return nullptr; }
  bool run(const RunContext&, Results&) const override { return false; }
  virtual bool run(const LegacyRunContext& ctx) = 0;
};

void require_plotting_library();

class RunClock {
 public:
  RunClock() : start_(std::chrono::steady_clock::now()) {}
  double wall_seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  nlohmann::json summary_header(const std::string& experiment, std::int64_t seed, bool complete,
                                double sim_seconds) const {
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

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace ontogeny::experiments
