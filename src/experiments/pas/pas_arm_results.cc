#include "experiments/pas/pas_arm_results.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/stats.h"
#include "report/report.h"

namespace ontogeny::experiments::pas {

namespace {

constexpr double kDt = nao_world::kCycleSeconds;
// How far ahead the tip prediction is compared: 1..8 cycles (50..400 ms) later.
constexpr int kMaxLag = 8;

core::SeriesTable series(const PasArmResults& r) {
  core::SeriesTable t({"t", "trial", "true_error", "observed_error", "tip_seen", "goal_seen",
                       "goal_x", "goal_y", "goal_size", "tip_x", "tip_y", "tip_size", "tip_pred_x",
                       "tip_pred_y", "tip_pred_size", "true_tip_x", "true_tip_y", "true_tip_size"});
  const double nan = std::nan("");
  auto at = [&](const auto& v, int i) { return v ? (*v)[i] : nan; };
  for (const ReachStep& s : r.steps) {
    t.add_row({s.t, static_cast<double>(s.trial), s.true_error,
               s.goal && s.tip ? (*s.goal - *s.tip).norm() : nan, s.tip ? 1.0 : 0.0,
               s.goal_seen ? 1.0 : 0.0, at(s.goal, 0), at(s.goal, 1), at(s.goal, 2), at(s.tip, 0),
               at(s.tip, 1), at(s.tip, 2), s.tip_predicted[0], s.tip_predicted[1],
               s.tip_predicted[2], at(s.true_tip, 0), at(s.true_tip, 1), at(s.true_tip, 2)});
  }
  return t;
}

core::SeriesTable trial_table(const PasArmResults& r) {
  core::SeriesTable t({"trial", "target_x", "target_y", "target_z", "target_distance",
                       "initial_error", "final_error", "success", "tip_hidden_fraction"});
  for (const ReachTrial& trial : r.trials) {
    const Eigen::Vector3d& p = trial.target;
    t.add_row({static_cast<double>(trial.trial), p.x(), p.y(), p.z(), trial.target_distance,
               trial.initial_error, trial.final_error, trial.success ? 1.0 : 0.0,
               static_cast<double>(trial.hidden_steps) / r.steps_per_trial()});
  }
  return t;
}

int successes(const PasArmResults& r) {
  return static_cast<int>(
      std::count_if(r.trials.begin(), r.trials.end(), [](const auto& t) { return t.success; }));
}

// The reach's headline measures: success, errors, how much the tip was hidden.
void summarise_reaches(const PasArmResults& r, nlohmann::json& j) {
  const int finished = static_cast<int>(r.trials.size());
  std::vector<double> final_errors, initial_errors;
  int hidden_steps = 0;
  for (const ReachTrial& t : r.trials) {
    if (std::isfinite(t.final_error)) final_errors.push_back(t.final_error);
    if (std::isfinite(t.initial_error)) initial_errors.push_back(t.initial_error);
    hidden_steps += t.hidden_steps;
  }
  j["reach_targets_found"] = r.targets.size();
  j["person_marker_ever_seen"] =
      std::any_of(r.steps.begin(), r.steps.end(), [](const auto& s) { return s.goal_seen; });
  j["reach_trials"] = finished;
  j["reach_successes"] = successes(r);
  j["reach_success_rate"] =
      finished ? nlohmann::json(static_cast<double>(successes(r)) / finished) : nullptr;
  j["reach_final_visual_error"] = number_or_null(core::median(final_errors));
  j["reach_initial_visual_error"] = number_or_null(core::median(initial_errors));
  j["tip_hidden_fraction"] =
      finished
          ? nlohmann::json(static_cast<double>(hidden_steps) / (finished * r.steps_per_trial()))
          : nullptr;
}

// How far ahead the PAS's tip prediction is best, and how good it is while the tip is unseen.
void summarise_predictions(const PasArmResults& r, nlohmann::json& j) {
  const nao_world::PredictionLags lags = r.prediction_lags();
  const int best_lag = lags.best_lag;
  nlohmann::json by_lag = nlohmann::json::array();
  for (const auto& e : lags.error) by_lag.push_back(number_or_null(e));
  j["tip_prediction_horizon_ms"] =
      best_lag > 0 ? nlohmann::json(std::lround(best_lag * kDt * 1000.0)) : nullptr;
  j["tip_prediction_error"] =
      best_lag > 0 ? number_or_null(lags.error[static_cast<std::size_t>(best_lag)]) : nullptr;
  j["tip_prediction_error_by_lag"] = by_lag;
  std::vector<double> hidden;
  for (const ReachStep& s : r.steps) {
    if (s.hidden_prediction_error) hidden.push_back(*s.hidden_prediction_error);
  }
  j["tip_prediction_error_hidden"] = number_or_null(core::mean(hidden));
}

std::string loss_text(std::optional<double> loss) {
  return loss ? fmt::format("{:.2g}", *loss) : "n/a";
}

}  // namespace

int PasArmResults::steps_per_trial() const {
  return static_cast<int>(std::lround(settings.trial_seconds / kDt));
}

nao_world::PredictionLags PasArmResults::prediction_lags() const {
  // Lag 0 is the tip seen when the move was chosen.
  std::vector<Eigen::VectorXd> predicted;
  std::vector<bool> moved;
  std::vector<std::optional<Eigen::VectorXd>> seen;
  for (const ReachStep& s : steps) {
    predicted.push_back(s.tip_predicted);
    moved.push_back(s.moved);
    seen.push_back(s.tip);
  }
  return nao_world::prediction_lags(predicted, moved, seen, kMaxLag);
}

nlohmann::json PasArmResults::summary() const {
  nlohmann::json j;
  j["exploration_samples"] = smp.samples;
  j["sequences"] = smp.sequences;
  j["arm_dofs"] = arm_dofs;
  j["exploration_feature_missing"] = smp.feature_missing;
  j["arm_tip_ever_seen"] = smp.feature_ever_seen;
  j["mtrnn_final_loss"] = number_or_null(smp.final_loss);
  j["mtrnn_train_wall_seconds"] = smp.train_wall_seconds;
  j["smp_recall_error"] = number_or_null(smp.recall_error);
  summarise_reaches(*this, j);
  summarise_predictions(*this, j);
  return j;
}

std::vector<TableFile> PasArmResults::tables() const {
  return {{"series.csv", series(*this)}, {"reach_trials.csv", trial_table(*this)}};
}

std::string PasArmResults::report_title() const { return "Ontogeny: PAS arm control (paper 002)"; }

void PasArmResults::draw_report(report::Report& r, const RunStatus& /*status*/) const {
  const core::SeriesTable s = series(*this);
  r.add_paragraph(fmt::format(
      "Seed {}. {} exploration samples in {} sequences ({} arm DOF); SMP loss {}. {} of {} "
      "reaches ended within a normalised visual error of {:.2f}.",
      settings.seed, smp.samples, smp.sequences, arm_dofs, loss_text(smp.final_loss),
      successes(*this), trials.size(), settings.success_error));
  const auto t = s.column("t");
  r.begin_row();
  r.add_line_chart(
      "Fig. 4 (left): goal (blue marker) and arm tip (green), image x", {.label = "time, s"},
      {.label = "normalised x", .min = 0.0, .max = 1.0},
      {{.label = "goal x", .x = t, .y = s.column("goal_x"), .color = "#0055cc"},
       {.label = "arm tip x (seen)", .x = t, .y = s.column("tip_x"), .color = "#009e3a"}},
      "The goal is the robot's last clean sighting of the marker.");
  r.add_line_chart(
      "Fig. 4 (left): image y", {.label = "time, s"},
      {.label = "normalised y", .min = 0.0, .max = 1.0},
      {{.label = "goal y", .x = t, .y = s.column("goal_y"), .color = "#0055cc"},
       {.label = "arm tip y (seen)", .x = t, .y = s.column("tip_y"), .color = "#009e3a"}});
  r.add_line_chart(
      "Fig. 4 (left): contour size (distance cue)", {.label = "time, s"},
      {.label = "sqrt(area) / image height", .min = 0.0},
      {{.label = "goal size", .x = t, .y = s.column("goal_size"), .color = "#0055cc"},
       {.label = "arm tip size (seen)", .x = t, .y = s.column("tip_size"), .color = "#009e3a"}});
  r.end_row();
  r.begin_row();
  r.add_line_chart(
      "Fig. 4 (right): arm tip x seen (green) and predicted (magenta)", {.label = "time, s"},
      {.label = "normalised x", .min = 0.0, .max = 1.0},
      {{.label = "seen", .x = t, .y = s.column("tip_x"), .color = "#009e3a"},
       {.label = "PAS prediction", .x = t, .y = s.column("tip_pred_x"), .color = "#cc00cc"}},
      "The prediction made at each step is drawn at the step it was made.");
  r.add_line_chart("Reaching: true normalised visual error", {.label = "time, s"},
                   {.label = "error (x, y, size)", .min = 0.0, .max = 1.0},
                   {{.label = "true error", .x = t, .y = s.column("true_error")},
                    {.label = "success threshold",
                     .x = {t.empty() ? 0.0 : t.front(), t.empty() ? 0.0 : t.back()},
                     .y = {settings.success_error, settings.success_error},
                     .dashed = true}},
                   fmt::format("A new place every {:.0f} s. Paper: about 0.2 when reached.",
                               settings.trial_seconds));
  const nao_world::PredictionLags lags = prediction_lags();
  std::vector<double> lag_ms, lag_values;
  for (std::size_t lag = 0; lag < lags.error.size(); ++lag) {
    if (!lags.error[lag]) continue;
    lag_ms.push_back(static_cast<double>(lag) * kDt * 1000.0);
    lag_values.push_back(*lags.error[lag]);
  }
  r.add_line_chart("Tip prediction against the tip seen later", {.label = "lag, ms"},
                   {.label = "mean error", .min = 0.0},
                   {{.label = "|predicted - seen|", .x = lag_ms, .y = lag_values}},
                   "Paper: the best prediction was 150 ms ahead.");
  r.end_row();
}

}  // namespace ontogeny::experiments::pas
