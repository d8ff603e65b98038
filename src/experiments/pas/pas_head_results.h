#pragma once
// What one `pas-head` run measured, kept for summary.json, series.csv and the report.

#include <cmath>
#include <string>
#include <vector>

#include "experiments/experiment.h"
#include "experiments/pas/nao_world.h"
#include "experiments/pas/pas_settings.h"

namespace ontogeny::experiments::pas {

// One PAS cycle of tracking or evading. Errors are normalised image distances from the view's
// centre.
struct TrackingStep {
  double t = 0.0;  // s since tracking began
  bool evading = false;
  double true_error = NAN;      // of the cup's true centre; NaN when it projects behind the camera
  double observed_error = NAN;  // of the cup seen; NaN when not seen
  bool seen = false;
  bool resting = false;                 // the person holds the cup still
  bool hidden_behind_occluder = false;  // in the view's bounds but not seen
  double head_0 = 0.0, head_1 = NAN;    // head joints, rad; head_1 NaN for a one-DOF head
};

class PasHeadResults final : public Results {
 public:
  explicit PasHeadResults(PasHeadSettings s)
      : settings(std::move(s)), tracking_seconds(settings.tracking_seconds) {}

  PasHeadSettings settings;
  // 1. Constrained exploration and the SMP.
  nao_world::SmpRecord smp;
  // 2. The TRFP: the cup trajectories it learned from, and its training loss.
  int trfp_trajectories = 0;
  std::optional<double> trfp_final_loss;
  // 3 and 4. Tracking lasts tracking.seconds, or the person's script where that is shorter.
  double tracking_seconds;
  std::vector<TrackingStep> steps;
  std::vector<double> residual_errors;     // true error, seen, once the cup rested settle_seconds
  std::vector<double> occluded_errors;     // true error while the cup was behind the occluder
  std::vector<double> reacquire_seconds;   // from the cup's reappearance to error < 0.05
  // The true error on the first cycle the cup is seen again (why reacquisition takes as long as
  // it does: the gap left by the occlusion, closed at the pursuit's rate).
  std::vector<double> reappearance_errors;
  std::vector<double> onset_errors;  // the true error on the last cycle seen before hiding
  double evading_min_distance = INFINITY;  // after the first second of evading; infinite: none

  nlohmann::json summary() const override;
  // series.csv: one row per PAS cycle.
  std::vector<TableFile> tables() const override;
  std::string report_title() const override;
  std::string caption() const override;
  void draw_report(report::Report& report, const RunStatus& status) const override;
};

}  // namespace ontogeny::experiments::pas
