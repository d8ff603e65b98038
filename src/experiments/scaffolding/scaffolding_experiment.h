#pragma once
// Experiment `scaffolding` (paper 003, Ugur et al., "Learning to grasp with parental
// scaffolding"), issue 4 section 3:
//  1. the gravity scan (q5, q6 over +-60 deg, q7 over +-180 deg from the paper's initial posture)
//     with noise added to the force/torque readings, the eq. 1 fit, two-fold cross-validation
//     with repeats (Table I) and the error histograms (Fig. 2);
//  2. guided trials over the training mugs in varied orientations (a scripted caregiver pushes
//     and twists the wrist towards a handle grasp, partially and with a noisy aim; the robot
//     follows by force-guided motion on the compensated reading) and as many unguided centre
//     reaches, each closing on the first touch and lifting (scaffolding_trial.h);
//  3. the handle classifier trained on the first-touch voxels of the guided lifts and scored
//     against the handle geoms on those lifts and on the novel objects;
//  4. autonomous lifts of the training mug in new orientations by the lookup table.
// summary.json, series.csv (the gravity samples), trials.csv and report.html are drawn by
// ScaffoldingResults (scaffolding_results.h); the keys are ScaffoldingSettings
// (scaffolding_settings.h).

#include "experiments/experiment.h"

namespace ontogeny::experiments {

class ScaffoldingExperiment final : public Experiment {
 public:
  std::string name() const override { return "scaffolding"; }
  std::string description() const override {
    return "paper 003: learned gravity compensation, caregiver-guided grasping, first-touch "
           "handle regions, the distance-histogram classifier and autonomous lifts";
  }
  core::ConfigSchema schema() const override;
  // Loads every object file (the repo's and objects.extra_dir's): a malformed file is a
  // ConfigError naming the file and the problem, before anything is written.
  void validate(const core::Config& config) const override;
  std::unique_ptr<Results> make_results(const core::Config& config) const override;
  bool run(const RunContext& ctx, Results& results) const override;
};

}  // namespace ontogeny::experiments
