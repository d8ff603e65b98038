#pragma once
// The keys of `saccades`, each bound once to the field it sets (core/keys.h), and the values
// the protocol builds from them.

#include <cstdint>
#include <string>
#include <vector>

#include "core/keys.h"
#include "core/stage_controller.h"
#include "experiments/saccades/saccades_world.h"
#include "learning/saccades/saccade_learner.h"
#include "perception/developing_vision.h"
#include "perception/feature_detectors.h"
#include "sim/icub_platform.h"

namespace ontogeny::experiments::saccades {

// The detectors' settings in this experiment, where they differ from perception's defaults:
// Canny 20 / 60 and solidity 0.6 (chosen on a probe scene), edge shapes as the regions the edges
// enclose (prune 2 px, gaps 2 px); docs/experiments/saccades.md and docs/notes/saccades.md say
// why. The other fields keep perception's defaults.
perception::FeatureOptions experiment_detector_options();

struct SaccadesSettings {
  std::int64_t seed = 1;
  sim::IcubPlatformParams robot;            // camera_fovy, image_width, image_height are keys
  std::string vision_scaling = "relative";  // "relative" or "physical"
  // Per stage 1-10 as config strings (numbers); vision_table() parses and checks them.
  std::vector<std::string> field_deg;
  std::vector<std::string> acuity_cpd;
  int first_stage = 1;  // vision stages of the schedule, 1-10
  int last_stage = 10;
  int neck_free_stage = 1;  // the neck is locked before this stage; 11: throughout
  core::SaturationOptions saturation{.window = 100, .threshold = 0.25};  // px
  int max_fixations = 300;  // per stage, before LCAS is forced on
  // Maps and learning; progress_window, fovea_radius_px, max_saccades and neck_babble_share are
  // keys.
  learning::saccades::SaccadeOptions learner;
  std::vector<std::string> stimuli = {"colour", "bright", "edge", "motion"};
  WorldOptions world;
  perception::FeatureOptions detectors = experiment_detector_options();
  int look_around_every = 5;
  int stage_targets = 20;  // held-out targets per stage test
  int final_targets = 100;
  // Ground truth's check of a fixation: the toy must end within this many fovea radii of the
  // image centre. 1: the learner's own fovea; 2 was the old, undeclared check.
  double scoring_radius_foveas = 1.0;

  SaccadesSettings();
  void bind(core::Keys& keys);

  // The vision table of vision.field_deg and vision.acuity_cpd; throws core::ConfigError naming
  // the key and the stage.
  perception::VisionTable vision_table() const;
  // The stimuli shown in turn; throws core::ConfigError for an unknown name or none.
  std::vector<StimulusKind> stimulus_kinds() const;
  perception::DevelopingVisionOptions vision_options() const;
};

}  // namespace ontogeny::experiments::saccades
