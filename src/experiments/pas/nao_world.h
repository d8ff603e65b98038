#pragma once
// What the two PAS experiments (pas-head, pas-arm) share: the marker colours and the feature a
// colour marker gives, paper 002's networks, and how far ahead a prediction holds. (Their shared
// keys are bound in pas_settings.h.)

#include <Eigen/Core>
#include <chrono>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "learning/mtrnn/mtrnn.h"
#include "learning/pas/exploration.h"
#include "learning/pas/pas.h"
#include "perception/color_blobs.h"

namespace ontogeny::experiments::nao_world {

// One PAS cycle, s: paper 002's 20 Hz sampling and PAS update rate.
constexpr double kCycleSeconds = 0.05;

// The colours as the robot sees them (models/nao/nao_platform.xml): the orange-red cup (H ~18),
// the green arm-tip marker (H ~120), the blue person marker (H ~226).
perception::HsvRange cup_colour();
perception::HsvRange arm_tip_colour();
perception::HsvRange person_marker_colour();

// The feature a marker gives (paper 002 Sec. III-A): its centroid normalised to [0, 1] per image
// axis and, when `with_size`, its contour size as the distance cue: the contour's extent,
// max(width, height) / image height (larger = nearer; 1 fills the image height). The extent, not
// the area, because the arm's links cross the arm-tip marker and cut strips out of its area
// while its outline keeps the marker's diameter.
Eigen::VectorXd blob_feature(const perception::Blob& blob, int width, int height, bool with_size);

// True if `blob` looks like a whole disc (a spherical marker not cut by anything in front of
// it): its area is at least `fill` of the disc its extent spans.
bool looks_whole(const perception::Blob& blob, double fill = 0.8);

// An MTRNN of paper 002's Table I: io / fast / slow context neurons; every network there has
// time constants 7 (io), 20 (fast) and 20 (slow).
learning::mtrnn::MtrnnConfig table_one_network(int io, int fast_context, int slow_context);

// For validate(): a core::ConfigError naming robot.locked_joints when it locks every one of
// `joints`, the `part` (head, arm) that `experiment` learns to move.
void require_a_free_joint(const std::vector<std::string>& locked,
                          std::span<const char* const> joints, const char* part,
                          const char* experiment);

// What the constrained exploration gave and how the SMP learned it, for the summaries.
struct SmpRecord {
  int samples = 0;  // exploration patterns recorded
  int sequences = 0;
  int feature_missing = 0;  // samples where the feature was not seen
  bool feature_ever_seen = false;
  std::optional<double> final_loss;    // the last epoch's training loss
  std::optional<double> recall_error;  // the SMP's recall against the recorded sequences
  double train_wall_seconds = 0.0;     // wall-clock time of the SMP's training (not reproducible)
};
// What the exploration and the just-trained SMP give; `training_started` is when the PAS (and so
// the SMP's training) began, for train_wall_seconds.
SmpRecord smp_record(const learning::pas::ExplorationData& exploration,
                     const learning::pas::PredictiveActionSelector& pas,
                     std::chrono::steady_clock::time_point training_started);

// How far ahead a prediction holds: predicted[i] (made at step i) against seen[i + lag] for lag
// 0..max_lag, over the steps where counted[i], the later frame saw the feature and lies in the
// same segment (a reach's trial: a lag never crosses into the next). error[lag] is the median
// distance (the mean if !median: the old metric); no_change_error[lag] the same of a predictor
// that says the feature stays where it was seen at i (counted steps that saw it). best_lag is the
// lag of smallest error, lag 0 included unless !lag_zero_counts (-1 if none); beats_no_change_to
// the largest lag >= 1 at which the prediction's error is below no change's (0 if none).
struct LagOptions {
  int max_lag = 8;
  bool median = true;
  bool lag_zero_counts = true;
};
struct PredictionLags {
  std::vector<std::optional<double>> error;
  std::vector<std::optional<double>> no_change_error;
  int best_lag = -1;
  int beats_no_change_to = 0;
};
PredictionLags prediction_lags(const std::vector<Eigen::VectorXd>& predicted,
                               const std::vector<bool>& counted,
                               const std::vector<std::optional<Eigen::VectorXd>>& seen,
                               const std::vector<int>& segment, const LagOptions& options);

}  // namespace ontogeny::experiments::nao_world
