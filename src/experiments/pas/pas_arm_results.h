#pragma once
// What one `pas-arm` run measured, kept for summary.json, series.csv, reach_trials.csv and the
// report.

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "experiments/experiment.h"
#include "experiments/pas/nao_world.h"
#include "experiments/pas/pas_settings.h"
#include "experiments/pas/smp_open_loop.h"

namespace ontogeny::experiments::pas {

// One PAS cycle of reaching. Features are (x, y, contour size), normalised (nao_world.h).
struct ReachStep {
  double t = 0.0;  // s since reaching began (near set, then wide), rests between trials not counted
  int trial = 0;
  bool wide = false;  // a reach of the wide set
  double true_error = NAN;  // |true tip - true marker| feature distance; NaN if either is behind
  std::optional<Eigen::VectorXd> goal;  // v_g: the robot's last whole sighting of the marker
  bool goal_seen = false;               // some of the blue marker in view this cycle
  std::optional<Eigen::VectorXd> tip;   // the arm-tip marker seen this cycle
  Eigen::VectorXd tip_predicted;        // the PAS's tip after its move (v_f if it did not act)
  bool moved = false;                   // the PAS moved some DOF this cycle
  std::optional<Eigen::Vector3d> true_tip;
  // While the tip is not seen: |the prediction that stands in for it - the true tip|.
  std::optional<double> hidden_prediction_error;
};

// One reach to one place, recorded once its time is up.
struct ReachTrial {
  int trial = 0;     // within its set
  bool wide = false;  // of the wide set (postures further from home)
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // the marker's place, m, world
  double target_distance = 0.0;                      // from the camera, m
  double initial_error = NAN;  // resting tip against the place; NaN if either is behind
  double final_error = NAN;    // mean true error over the last five cycles; NaN if none finite
  bool success = false;        // final_error <= reaching.success_error
  bool success_strict = false;  // final_error <= reaching.strict_error
  int hidden_steps = 0;        // cycles in which the tip was not seen
};

class PasArmResults final : public Results {
 public:
  explicit PasArmResults(PasArmSettings s) : settings(std::move(s)) {}

  PasArmSettings settings;
  // 1. Constrained exploration of the arm and the SMP.
  nao_world::SmpRecord smp;
  int arm_dofs = 0;
  // 2. Reaching: the person's places, each cycle, each finished trial.
  std::vector<Eigen::Vector3d> targets;       // the near set
  std::vector<Eigen::Vector3d> wide_targets;  // the wide set, reached after the near one
  std::vector<ReachStep> steps;
  std::vector<ReachTrial> trials;
  // 3. The open-loop test of the SMP's m-step predictions.
  std::vector<OpenLoopMove> open_loop;
  OpenLoopOptions open_loop_options;  // the test's m and lag range, as run

  // PAS cycles in one trial.
  int steps_per_trial() const;
  // The cycles of each reach before the tip first comes within reaching.strict_error of the
  // goal (by ground truth), one flag per step.
  std::vector<bool> approach_steps() const;
  // The PAS's predicted tip after a move against the tip seen 0..8 cycles later: over the
  // approach by medians within each trial (the headline), or the old metric, means over whole
  // trials with lag 0 excluded.
  enum class Lags { kApproachMedian, kWholeTrialMean };
  nao_world::PredictionLags prediction_lags(Lags which) const;

  nlohmann::json summary() const override;
  // series.csv (one row per PAS cycle) and reach_trials.csv (one row per finished trial).
  std::vector<TableFile> tables() const override;
  std::string report_title() const override;
  std::string caption() const override;
  void draw_report(report::Report& report, const RunStatus& status) const override;
};

}  // namespace ontogeny::experiments::pas
