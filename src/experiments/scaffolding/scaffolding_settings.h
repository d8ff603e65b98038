#pragma once
// The keys of `scaffolding`, each bound once to the field it sets (core/keys.h), and the values
// the protocol builds from them.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/keys.h"
#include "experiments/scaffolding/scaffolding_trial.h"
#include "learning/scaffolding/gravity_compensation.h"
#include "learning/scaffolding/handle_classifier.h"
#include "sim/scaffolding_platform.h"

namespace ontogeny::experiments::scaffolding {

struct ScaffoldingSettings {
  std::int64_t seed = 1;

  // 1. The gravity scan and Table I's cross-validation (gravity.*).
  learning::scaffolding::GravityScanOptions scan;  // step_deg is a key
  double settle_seconds = 0.1;                     // s at each scan posture before the reading
  double force_noise = 0.05;                       // N, standard deviation
  double moment_noise = 0.005;                     // N m
  // repeats and fit.offset are keys; its seed is the run's (cross_validation()).
  learning::scaffolding::CrossValidationOptions cv;

  // The objects (objects.*): object files in models/objects by name, and a folder of more.
  std::vector<std::string> training = {"mug_medium", "mug_large"};
  std::vector<std::string> novel = {"mug_small", "jug", "pan", "bucket", "box", "ball"};
  std::string extra_dir;
  double object_x = sim::kDefaultObjectPosition.x();  // m, robot frame
  double object_y = sim::kDefaultObjectPosition.y();

  // 2. The trials (guided.*, robot.*, guidance.*, caregiver.*, perception.*).
  int guided_trials = 30;   // and as many unguided
  double yaw_min = -130.0;  // deg
  double yaw_max = -50.0;
  // reach_seconds, carry_back, the caregiver, segmentation.edge_depth and the reach controller's
  // four keys (bind_reach) are keys.
  TrialOptions trial;
  double min_confidence = 0.5;  // trial.segmentation's (a float there), see trial_options()

  // 3. The handle classifier (classifier.*); delta and pool_radius are keys.
  learning::scaffolding::HandleClassifierOptions classifier;
  double voxel = 0.005;  // m
  bool on_points = true;
  bool diagnostic_true_labels = false;
  // Which points are no evidence of thinness and called body (ours, issue 15; trial.truncation):
  // "occluders", those whose neighbourhood a nearer surface hides; "occluders_and_cuts", those
  // and those whose neighbourhood the segmentation cut; "none", the paper's classifier.
  std::string occlusion = "occluders";

  // 4. The lookup table and the autonomous lifts (autonomous.*).
  int autonomous_trials = 5;
  std::string table_key = "first_touch";  // or "classifier"
  bool measured_replay = false;
  bool turn_replay = false;

  void bind(core::Keys& keys);

  // The trials' options: `trial` with the segmentation's min_confidence.
  TrialOptions trial_options() const;
  // The cross-validation's options, seeded by the run's seed.
  learning::scaffolding::CrossValidationOptions cross_validation() const;
  // Where each object stands: (objects.x, objects.y) on the table top.
  Eigen::Vector3d object_position() const;
};

}  // namespace ontogeny::experiments::scaffolding
