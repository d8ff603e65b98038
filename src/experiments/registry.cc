#include "experiments/registry.h"

#include "experiments/grasping/grasping_experiment.h"
#include "experiments/handeye/handeye_experiment.h"
#include "experiments/infant/infant_experiment.h"
#include "experiments/pas/pas_arm_experiment.h"
#include "experiments/pas/pas_head_experiment.h"
#include "experiments/reaching/reaching_experiment.h"
#include "experiments/saccades/saccades_experiment.h"
#include "experiments/scaffolding/scaffolding_experiment.h"

namespace ontogeny::experiments {

std::vector<std::unique_ptr<Experiment>> all_experiments() {
  std::vector<std::unique_ptr<Experiment>> out;
  out.push_back(std::make_unique<HandEyeExperiment>());
  out.push_back(std::make_unique<PasHeadExperiment>());
  out.push_back(std::make_unique<PasArmExperiment>());
  out.push_back(std::make_unique<SaccadesExperiment>());
  out.push_back(std::make_unique<ScaffoldingExperiment>());
  out.push_back(std::make_unique<GraspingExperiment>());
  out.push_back(std::make_unique<ReachingExperiment>());
  out.push_back(std::make_unique<InfantExperiment>());
  return out;
}

std::unique_ptr<Experiment> find_experiment(const std::string& name) {
  for (auto& e : all_experiments()) {
    if (e->name() == name) return std::move(e);
  }
  return nullptr;
}

std::string experiment_names() {
  std::string out;
  for (const auto& e : all_experiments()) out += (out.empty() ? "" : ", ") + e->name();
  return out;
}

}  // namespace ontogeny::experiments
