#pragma once
// What one `scaffolding` run measured, kept for summary.json, series.csv (the gravity samples),
// trials.csv (one row per trial) and report.html (drawn in scaffolding_report.cc).

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "body/image.h"
#include "core/run_folder.h"
#include "experiments/experiment.h"
#include "experiments/scaffolding/scaffolding_settings.h"
#include "learning/scaffolding/gravity_compensation.h"
#include "learning/scaffolding/handle_classifier.h"

namespace ontogeny::experiments::scaffolding {

// A trial's trials.csv condition.
enum TrialCondition : int { kUnguided = 0, kGuided = 1, kAutonomous = 2 };

// A range image of a trial for Fig. 3, with its caption.
struct TrialImage {
  std::string caption;
  body::ImageRGB image;
};

// One perceived object, classified and scored against the handle geoms (Fig. 6).
struct ScoredObject {
  std::string name;
  bool training = false;  // a training mug's guided lift, else a novel object
  bool has_handle = false;
  learning::scaffolding::LabelScore score;  // over its voxels
  // For the figure: the range image before the reach, and per perceived point its pixel and
  // its voxel's labels, 2 * (true handle) + (called handle).
  body::ImageRGB view;
  std::vector<Eigen::Vector2i> pixels;
  std::vector<int> labels;
  // Voxels with a point whose neighbourhood a nearer surface hides (TrialResult::occluded), of
  // all and of the true handle's, whatever classifier.occlusion.
  int occluded_voxels = 0, occluded_handle_voxels = 0;
};

class ScaffoldingResults final : public Results {
 public:
  explicit ScaffoldingResults(ScaffoldingSettings s) : settings(std::move(s)) {}

  ScaffoldingSettings settings;

  // 1. The gravity scan's samples (noise added) and Table I (two samples at least).
  std::vector<learning::scaffolding::GravitySample> samples;
  std::optional<learning::scaffolding::GravityCrossValidation> table_one;

  // 2. The trials: one row each, and the counts over them.
  core::SeriesTable trials{{"trial", "condition", "object", "yaw_deg", "seen", "touched", "lifted",
                            "aborted", "table_seen", "load_gain", "rise_true",
                            "touch_points", "touch_on_handle"}};
  int guided_done = 0, guided_lifts = 0;  // trials in which the object was seen
  int unguided_done = 0, unguided_lifts = 0;
  int aborted = 0;  // over every trial
  // First-touch points of the successful guided lifts, and those on a handle geom.
  int touch_total = 0, touch_on_handle = 0;
  std::vector<TrialImage> trial_images;
  std::vector<std::string> skipped;  // objects outside the range camera's view, once per trial

  // 3. The classifier and the objects it scored.
  int classifier_interactions = 0;
  bool classifier_trained = false;
  std::vector<double> p_handle, p_body;  // eq. 2's histograms, normalised
  std::vector<ScoredObject> scored;

  // 4. The lookup table and the autonomous lifts.
  int lookup_entries = 0;
  int autonomous_done = 0, autonomous_lifts = 0;

  // The flat summary: Table I's means, the trials' rates, the classifier's scores pooled over
  // the training lifts, the novel objects with a handle and those without, per novel object its
  // scores, and the autonomous lifts.
  nlohmann::json summary() const override;
  // series.csv: the gravity samples (R_BS row-major, force, moment); trials.csv.
  std::vector<TableFile> tables() const override;
  std::string report_title() const override;
  std::string caption() const override;
  // Table I and Fig. 2, the trials' range images (Fig. 3), p_H and p_B (Fig. 4-5), the scores
  // and labelled views (Fig. 6) and the autonomous lifts (Fig. 7).
  void draw_report(report::Report& report, const RunStatus& status) const override;
};

}  // namespace ontogeny::experiments::scaffolding
