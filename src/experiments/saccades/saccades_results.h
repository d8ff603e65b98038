#pragma once
// What the `saccades` experiment measured: per vision stage and in the final test, kept for
// summary.json, series.csv and report.html (drawn in saccades_report.cc).

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/run_folder.h"
#include "core/stage_controller.h"
#include "experiments/experiment.h"
#include "experiments/saccades/saccades_settings.h"
#include "experiments/saccades/saccades_world.h"

namespace ontogeny::experiments::saccades {

// A test of the learned saccades with learning frozen, on held-out targets: from a random
// posture one learned saccade (its error, by ground truth), then from the same posture a full
// fixation.
struct SaccadeTest {
  int planned = 0;    // targets the test meant to show
  int presented = 0;  // targets the experimenter could place
  int seen = 0;       // ... that the detectors found before the first saccade
  int fixated = 0;    // fixated within max_saccades (learner's fovea, and ground truth)
  int fixated_within_two = 0;
  int fixated_within_two_at_two_foveas = 0;  // the same, ground truth within 2 fovea radii
  std::vector<double> one_saccade_error_px;  // ground truth, 320x240 px, one per seen target
  std::vector<int> saccades_to_fixate;       // one per fixated target

  // Fixated within two saccades, of the targets the detectors saw (a saccade needs a target);
  // nullopt if none was seen.
  std::optional<double> success_rate_within_two() const;
  // The same, scored by ground truth within twice the fovea radius (the old check).
  std::optional<double> success_rate_within_two_at_two_foveas() const;
  // The same of every target placed in the field (a target the detectors miss is a failure).
  std::optional<double> success_rate_of_presented() const;
  std::optional<double> detection_rate() const;  // seen / presented
  std::optional<double> median_error_px() const;
  std::optional<double> mean_saccades_to_fixate() const;
};

// A circle of a map for the report: centre and radius in the map's raw units.
struct MapField {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;
  bool eye = false;   // retina map: has an eye value
  bool neck = false;  // retina map: has a neck value
};

struct StageResult {
  int vision_stage = 0;
  double age_weeks = 0.0;
  double field_deg = 0.0;  // the table's
  double acuity_cpd = 0.0;
  double effective_field_deg = 0.0;  // on this camera, after scaling
  double effective_acuity_cpd = 0.0;
  double field_radius_px = 0.0;  // image px; infinite = whole image
  double blur_sigma_px = 0.0;
  Eigen::Vector2d field_of_view_px = Eigen::Vector2d::Zero();  // the learner's (retina px)
  int fixations = 0;                            // learning fixations made in the stage
  int presentations_failed = 0;                 // places the experimenter could not find
  int fixated = 0;                              // ... of the learning fixations
  double learning_median_first_error_px = 0.0;  // the learner's own measure, detector px
  double learning_mean_saccades_to_fixate = 0.0;
  int retina_fields = 0;  // learned retina fields at the end of the stage
  int retina_fields_in_view = 0;
  int eye_fields = 0;
  int neck_fields = 0;
  int links = 0;
  bool saturated = false;  // the stage ended by LCAS saturation (else by the cap or a stop)
  bool complete = false;   // the stage ran to its end (and its test ran)
  SaccadeTest test;
  std::vector<MapField> retina_map;  // learned retina fields at the end of the stage
};

class SaccadesResults final : public Results {
 public:
  explicit SaccadesResults(SaccadesSettings s) : settings(std::move(s)) {}

  SaccadesSettings settings;
  std::vector<StageResult> stages;
  SaccadeTest final_test;
  bool final_test_run = false;
  std::vector<core::StageTransition> transitions;
  std::vector<bool> transition_forced;  // per transition: by the per-stage cap, not saturation
  bool lcas_finished = false;           // the last stage saturated
  // Developed images of one scene (all toys in view), PNG, one per stage of the schedule.
  std::vector<std::vector<std::uint8_t>> developed_png;
  std::vector<int> developed_stage;
  std::vector<MapField> eye_motor_map, neck_motor_map;  // activated fields, rad
  WorldCounters camera;
  core::SeriesTable series{{"phase", "stage", "trial", "stimulus", "seen", "saccades", "fixated",
                            "within_two", "first_error_px", "true_error_px", "retina_fields",
                            "eye_fields", "neck_fields", "links", "progress_measure", "sim_time"}};

  // The flat summary: per-stage arrays (one entry per stage run, in schedule order; `stages`
  // names their vision stages), the final test, the stage transitions and the camera counters.
  nlohmann::json summary() const override;
  // series.csv: one row per fixation and test trial.
  std::vector<TableFile> tables() const override;
  std::string report_title() const override;
  std::string caption() const override;
  // Developed images per stage side by side, the Fig. 2 counterpart (field and acuity per
  // stage), error, fixation and fields per stage, the retina and motor maps, the transitions.
  void draw_report(report::Report& report, const RunStatus& status) const override;
};

}  // namespace ontogeny::experiments::saccades
