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
  core::SeriesTable t({"t", "wide", "trial", "true_error", "observed_error", "tip_seen", "goal_seen",
                       "goal_x", "goal_y", "goal_size", "tip_x", "tip_y", "tip_size", "tip_pred_x",
                       "tip_pred_y", "tip_pred_size", "true_tip_x", "true_tip_y", "true_tip_size"});
  const double nan = std::nan("");
  auto at = [&](const auto& v, int i) { return v ? (*v)[i] : nan; };
  for (const ReachStep& s : r.steps) {
    t.add_row({s.t, s.wide ? 1.0 : 0.0, static_cast<double>(s.trial), s.true_error,
               s.goal && s.tip ? (*s.goal - *s.tip).norm() : nan, s.tip ? 1.0 : 0.0,
               s.goal_seen ? 1.0 : 0.0, at(s.goal, 0), at(s.goal, 1), at(s.goal, 2), at(s.tip, 0),
               at(s.tip, 1), at(s.tip, 2), s.tip_predicted[0], s.tip_predicted[1],
               s.tip_predicted[2], at(s.true_tip, 0), at(s.true_tip, 1), at(s.true_tip, 2)});
  }
  return t;
}

core::SeriesTable trial_table(const PasArmResults& r) {
  core::SeriesTable t({"wide", "trial", "target_x", "target_y", "target_z", "target_distance",
                       "initial_error", "final_error", "success", "success_strict",
                       "tip_hidden_fraction"});
  for (const ReachTrial& trial : r.trials) {
    const Eigen::Vector3d& p = trial.target;
    t.add_row({trial.wide ? 1.0 : 0.0, static_cast<double>(trial.trial), p.x(), p.y(), p.z(),
               trial.target_distance, trial.initial_error, trial.final_error,
               trial.success ? 1.0 : 0.0, trial.success_strict ? 1.0 : 0.0,
               static_cast<double>(trial.hidden_steps) / r.steps_per_trial()});
  }
  return t;
}

int successes(const PasArmResults& r) {
  return static_cast<int>(
      std::count_if(r.trials.begin(), r.trials.end(), [](const auto& t) { return t.success; }));
}

// A success rate scored honestly: at `threshold`, over the reaches of the chosen sets that
// started at least twice the threshold away (a reach that starts nearer could succeed without
// moving); null when none did.
struct Score {
  bool near = true;
  bool wide = true;
  double threshold = 0.2;
};

nlohmann::json success_rate(const PasArmResults& r, const Score& score, const char* count_key,
                            nlohmann::json& j) {
  int scored = 0, succeeded = 0;
  for (const ReachTrial& t : r.trials) {
    if ((t.wide ? !score.wide : !score.near) || !(t.initial_error >= 2.0 * score.threshold)) {
      continue;
    }
    ++scored;
    if (std::isfinite(t.final_error) && t.final_error <= score.threshold) ++succeeded;
  }
  j[count_key] = scored;
  return scored ? nlohmann::json(static_cast<double>(succeeded) / scored) : nullptr;
}

// The median final error of one set's reaches.
nlohmann::json median_final_error(const PasArmResults& r, bool wide) {
  std::vector<double> errors;
  for (const ReachTrial& t : r.trials) {
    if (t.wide == wide && std::isfinite(t.final_error)) errors.push_back(t.final_error);
  }
  return number_or_null(core::median(errors));
}

// The reach's headline measures: success, errors, how much the tip was hidden.
void summarise_reaches(const PasArmResults& r, nlohmann::json& j) {
  const int finished = static_cast<int>(r.trials.size());
  std::vector<double> initial_errors;
  int hidden_steps = 0, near_finished = 0, near_successes = 0;
  for (const ReachTrial& t : r.trials) {
    if (std::isfinite(t.initial_error) && !t.wide) initial_errors.push_back(t.initial_error);
    hidden_steps += t.hidden_steps;
    near_finished += t.wide ? 0 : 1;
    near_successes += !t.wide && t.success ? 1 : 0;
  }
  const double paper = r.settings.success_error, strict = r.settings.strict_error;
  j["reach_targets_found"] = r.targets.size();
  j["reach_wide_targets_found"] = r.wide_targets.size();
  j["person_marker_ever_seen"] =
      std::any_of(r.steps.begin(), r.steps.end(), [](const auto& s) { return s.goal_seen; });
  j["reach_trials"] = finished;
  j["reach_successes"] = successes(r);
  j["reach_success_rate"] = success_rate(r, {.threshold = paper}, "reach_success_scored", j);
  j["reach_success_rate_strict"] =
      success_rate(r, {.wide = false, .threshold = strict}, "reach_success_strict_scored", j);
  j["reach_success_rate_wide"] =
      success_rate(r, {.near = false, .threshold = paper}, "reach_success_wide_scored", j);
  j["reach_success_rate_wide_strict"] = success_rate(
      r, {.near = false, .threshold = strict}, "reach_success_wide_strict_scored", j);
  // The old, lenient figure: every near reach at the paper's threshold, however near it began.
  j["reach_success_rate_near_any_start"] =
      near_finished ? nlohmann::json(static_cast<double>(near_successes) / near_finished)
                    : nullptr;
  j["reach_final_visual_error"] = median_final_error(r, false);
  j["reach_final_visual_error_wide"] = median_final_error(r, true);
  j["reach_initial_visual_error"] = number_or_null(core::median(initial_errors));
  j["tip_hidden_fraction"] =
      finished
          ? nlohmann::json(static_cast<double>(hidden_steps) / (finished * r.steps_per_trial()))
          : nullptr;
}

nlohmann::json lag_array(const std::vector<std::optional<double>>& values) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& e : values) a.push_back(number_or_null(e));
  return a;
}

nlohmann::json lag_ms(int lag) {
  return lag >= 0 ? nlohmann::json(std::lround(lag * kDt * 1000.0)) : nlohmann::json(nullptr);
}

// How far ahead the PAS's tip prediction is best, and how good it is while the tip is unseen.
// The headline is measured over the approach (the cycles before the tip first comes within
// reaching.strict_error of the goal): at the goal the seen tip jumps as the person's marker
// half-hides it, and the dwell there is most of a trial.
void summarise_predictions(const PasArmResults& r, nlohmann::json& j) {
  const nao_world::PredictionLags lags = r.prediction_lags(PasArmResults::Lags::kApproachMedian);
  j["tip_prediction_horizon_ms"] = lag_ms(lags.best_lag);
  j["tip_prediction_error"] =
      lags.best_lag >= 0
          ? number_or_null(lags.error[static_cast<std::size_t>(lags.best_lag)])
          : nullptr;
  j["tip_prediction_error_by_lag"] = lag_array(lags.error);
  j["tip_no_change_error_by_lag"] = lag_array(lags.no_change_error);
  j["tip_prediction_beats_no_change_to_ms"] = lag_ms(lags.beats_no_change_to);
  const auto approach = r.approach_steps();
  j["approach_cycles"] = std::count(approach.begin(), approach.end(), true);
  // The old metric, for comparison: mean over whole trials, lag 0 excluded.
  const nao_world::PredictionLags old = r.prediction_lags(PasArmResults::Lags::kWholeTrialMean);
  j["tip_prediction_horizon_ms_whole_trial_mean"] = lag_ms(old.best_lag);
  j["tip_prediction_error_by_lag_whole_trial_mean"] = lag_array(old.error);
  std::vector<double> hidden;
  for (const ReachStep& s : r.steps) {
    if (s.hidden_prediction_error) hidden.push_back(*s.hidden_prediction_error);
  }
  j["tip_prediction_error_hidden"] = number_or_null(core::mean(hidden));
}

// The SMP's m-step predictions, open loop: per m, the error once the arm has had max_lag
// cycles to get there, against no change, and the lag at which the prediction fits best.
void summarise_open_loop(const PasArmResults& r, nlohmann::json& j) {
  const OpenLoopOptions& o = r.open_loop_options;
  j["smp_open_loop_moves"] = r.open_loop.size();
  j["smp_open_loop_error_by_m"] = lag_array(median_by_m(r.open_loop, o.max_lag, false, o.max_m));
  j["smp_open_loop_no_change_error_by_m"] =
      lag_array(median_by_m(r.open_loop, o.max_lag, true, o.max_m));
  nlohmann::json best = nlohmann::json::array();
  for (const int lag : best_lag_by_m(r.open_loop, o.max_m, o.max_lag)) best.push_back(lag_ms(lag));
  j["smp_open_loop_best_lag_ms_by_m"] = best;
}

core::SeriesTable open_loop_table(const PasArmResults& r) {
  core::SeriesTable t({"sequence", "dof", "m", "lag", "error", "no_change_error"});
  const double nan = std::nan("");
  for (const OpenLoopMove& move : r.open_loop) {
    for (std::size_t lag = 0; lag < move.error.size(); ++lag) {
      t.add_row({static_cast<double>(move.sequence), static_cast<double>(move.dof),
                 static_cast<double>(move.m), static_cast<double>(lag),
                 move.error[lag].value_or(nan), move.no_change_error[lag].value_or(nan)});
    }
  }
  return t;
}

std::string loss_text(std::optional<double> loss) {
  return loss ? fmt::format("{:.2g}", *loss) : "n/a";
}

}  // namespace

int PasArmResults::steps_per_trial() const {
  return static_cast<int>(std::lround(settings.trial_seconds / kDt));
}

std::vector<bool> PasArmResults::approach_steps() const {
  std::vector<bool> approach(steps.size(), false);
  bool arrived = false;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const bool new_trial =
        i == 0 || steps[i].trial != steps[i - 1].trial || steps[i].wide != steps[i - 1].wide;
    if (new_trial) arrived = false;
    arrived = arrived || steps[i].true_error <= settings.strict_error;
    approach[i] = !arrived;
  }
  return approach;
}

nao_world::PredictionLags PasArmResults::prediction_lags(Lags which) const {
  const std::vector<bool> approach = approach_steps();
  std::vector<Eigen::VectorXd> predicted;
  std::vector<bool> counted;
  std::vector<std::optional<Eigen::VectorXd>> seen;
  std::vector<int> segment;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const ReachStep& s = steps[i];
    predicted.push_back(s.tip_predicted);
    counted.push_back(s.moved && (which == Lags::kWholeTrialMean || approach[i]));
    seen.push_back(s.tip);
    segment.push_back(which == Lags::kWholeTrialMean ? 0 : 2 * s.trial + (s.wide ? 1 : 0));
  }
  if (which == Lags::kWholeTrialMean) {
    return nao_world::prediction_lags(predicted, counted, seen, segment,
                                      {.max_lag = kMaxLag, .median = false, .lag_zero_counts = false});
  }
  return nao_world::prediction_lags(predicted, counted, seen, segment, {.max_lag = kMaxLag});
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
  summarise_open_loop(*this, j);
  return j;
}

std::vector<TableFile> PasArmResults::tables() const {
  return {{"series.csv", series(*this)},
          {"reach_trials.csv", trial_table(*this)},
          {"smp_open_loop.csv", open_loop_table(*this)}};
}

std::string PasArmResults::report_title() const { return "Ontogeny: PAS arm control (paper 002)"; }

void PasArmResults::draw_report(report::Report& r, const RunStatus& /*status*/) const {
  const core::SeriesTable s = series(*this);
  r.add_paragraph(fmt::format(
      "Seed {}. {} exploration samples in {} sequences ({} arm DOF); SMP loss {}. {} of {} "
      "reaches ({} near home, then {} of the wide set) ended within a normalised visual error "
      "of {:.2f}; the summary scores each threshold only over reaches that started at least "
      "twice as far.",
      settings.seed, smp.samples, smp.sequences, arm_dofs, loss_text(smp.final_loss),
      successes(*this), trials.size(), targets.size(), wide_targets.size(),
      settings.success_error));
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
  const nao_world::PredictionLags lags = prediction_lags(Lags::kApproachMedian);
  std::vector<double> ms, predicted, unchanged;
  for (std::size_t lag = 0; lag < lags.error.size(); ++lag) {
    if (!lags.error[lag] || !lags.no_change_error[lag]) continue;
    ms.push_back(static_cast<double>(lag) * kDt * 1000.0);
    predicted.push_back(*lags.error[lag]);
    unchanged.push_back(*lags.no_change_error[lag]);
  }
  r.add_line_chart("Tip prediction against the tip seen later (approach)", {.label = "lag, ms"},
                   {.label = "median error", .min = 0.0},
                   {{.label = "|PAS prediction - seen|", .x = ms, .y = predicted},
                    {.label = "no change (the tip stays)", .x = ms, .y = unchanged,
                     .dashed = true}},
                   "Paper: the best prediction was 150 ms ahead.");
  r.end_row();
}

std::string PasArmResults::caption() const {
  if (steps.empty()) return "learning the SMP, then the reaches";
  const ReachStep& s = steps.back();
  return fmt::format("{} reach {}: visual error {:.3f}{}", s.wide ? "wide" : "near", s.trial + 1,
                     s.true_error, s.goal_seen ? "" : ", marker not seen");
}

}  // namespace ontogeny::experiments::pas
