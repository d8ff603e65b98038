#pragma once
// The keys of `pas-head` and `pas-arm`, each bound once to the field it sets (core/keys.h).

#include <cstdint>

#include "core/keys.h"
#include "learning/mtrnn/mtrnn.h"
#include "learning/pas/exploration.h"
#include "learning/pas/motion_lead.h"
#include "learning/pas/pas.h"
#include "sim/nao_platform.h"

namespace ontogeny::experiments::pas {

// The NAO platform's keys both experiments have: robot.arm_link_scale, robot.locked_joints.
void bind_platform(core::Keys& keys, sim::NaoPlatformParams& robot);
// The SMP's training keys both experiments have: smp.epochs, smp.learning_rate.
void bind_smp_training(core::Keys& keys, learning::mtrnn::TrainingOptions& smp);

struct PasHeadSettings {
  std::int64_t seed = 1;
  sim::NaoPlatformParams robot;
  learning::pas::ExplorationOptions exploration{.amplitude = 0.2, .steps = 9};
  learning::mtrnn::TrainingOptions smp{.epochs = 3000, .learning_rate = 0.02};
  int trfp_trajectories = 6;  // cup trajectories the TRFP learns from
  int trfp_epochs = 3000;     // the TRFP trains as the SMP does, for this many epochs
  learning::pas::PasOptions pas{.kappa = 15.0};
  double tracking_seconds = 30.0;
  double evading_seconds = 8.0;
  learning::pas::MotionLeadOptions lead{.lead_steps = 4.0};
  // While the cup is hidden: "trfp", the TRFP's prediction from the last sightings (the
  // paper's), or "coast", the cup where the SMP's predicted effect of the head's moves and its
  // own kept motion put it (eq. 9-10, issue 15; chosen on held-out seeds 11-15).
  std::string hidden_estimate = "coast";
  double settle_seconds = 0.5;  // a rest counts toward the residual error after this long

  void bind(core::Keys& keys);
  // The TRFP's training: the SMP's, for trfp_epochs.
  learning::mtrnn::TrainingOptions trfp_training() const;
};

struct PasArmSettings {
  std::int64_t seed = 1;
  // world.arm_tip_marker sets robot.arm_tip_marker_visible.
  sim::NaoPlatformParams robot;
  // The feature is the arm-tip marker's x, y and contour size.
  learning::pas::ExplorationOptions exploration{.amplitude = 0.15, .steps = 10, .feature_dims = 3};
  learning::mtrnn::TrainingOptions smp{.epochs = 4000, .learning_rate = 0.02};
  learning::pas::PasOptions pas{.kappa = 8.0};
  int trials = 12;              // places the person holds the marker at
  double trial_seconds = 6.0;   // per place, the marker's move included
  double move_seconds = 1.0;    // the person's move to the next place
  double target_spread = 0.35;  // rad about home on each free joint
  // Twice strict_error: every near reach has to move to succeed by the strict threshold.
  double min_initial_error = 0.2;
  // The wide set, reached after the near one: postures further from home (where the SMP,
  // explored about home only, was never trained), starting twice success_error away.
  int wide_trials = 12;
  double wide_spread = 0.7;
  double wide_min_initial_error = 0.4;
  bool rest_between = true;        // the arm goes back home before each reach
  bool show_person_marker = true;  // world.person_marker
  double success_error = 0.2;
  double strict_error = 0.1;
  bool open_loop_test = true;  // after reaching: the SMP's m-step predictions, open loop

  void bind(core::Keys& keys);
};

}  // namespace ontogeny::experiments::pas
