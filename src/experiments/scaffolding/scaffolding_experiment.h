#pragma once
// Experiment `scaffolding` (paper 003, Ugur et al., "Learning to grasp with parental
// scaffolding"), issue 4 section 3. What it runs today:
//  1. the gravity scan (q5, q6 over +-60 deg, q7 over +-180 deg from the paper's initial posture)
//     on the simulated platform, with noise added to the force/torque readings, the eq. 1 fit,
//     two-fold cross-validation with repeats (Table I) and the error histograms (Fig. 2);
//  2. range perception of every object (training mugs, novel objects, objects.extra_dir) on the
//     table: the segmented point cloud in the robot frame, drawn as images; an object the camera
//     does not see is reported and skipped.
// Not yet: the guided and unguided reach-grasp-lift trials with the caregiver, first-touch
// regions, the classifier's precision and recall, the autonomous lifts. Their summary keys are
// written as null and listed in `not_implemented`.
#include "experiments/experiment.h"

namespace ontogeny::experiments {

class ScaffoldingExperiment : public Experiment {
 public:
  std::string name() const override { return "scaffolding"; }
  std::string description() const override {
    return "paper 003: learned gravity compensation of the wrist force/torque sensor and range "
           "perception of mugs and novel objects (guided grasping not yet)";
  }
  core::ConfigSchema schema() const override;
  // Loads every object file (the repo's and objects.extra_dir's): a malformed file is a
  // ConfigError naming the file and the problem, before anything is written.
  void validate(const core::Config& config) const override;
  bool run(const RunContext& ctx) override;
};

}  // namespace ontogeny::experiments
