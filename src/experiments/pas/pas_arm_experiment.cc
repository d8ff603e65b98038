#include "experiments/pas/pas_arm_experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "body/motion.h"
#include "core/progress.h"
#include "experiments/pas/nao_world.h"
#include "learning/pas/exploration.h"
#include "learning/pas/pas.h"
#include "perception/color_blobs.h"
#include "report/report.h"
#include "sim/nao_platform.h"
#include "sim/scripted_person.h"

namespace ontogeny::experiments {

namespace names = sim::nao_names;
using learning::pas::PredictiveActionSelector;

core::ConfigSchema PasArmExperiment::schema() const {
  core::ConfigSchema s = common_schema();
  nao_world::add_platform_keys(s);
  s.add_double("exploration.amplitude", 0.15, 0.01, 0.5, "l: excursion of each DOF, radians")
      .add_int("exploration.steps", 10, 2, 100, "samples per excursion after home (20 Hz)")
      .add_int("smp.epochs", 4000, 10, 100000, "SMP training epochs (Adam, full batch)")
      .add_double("smp.learning_rate", 0.02, 1e-5, 1.0, "SMP Adam learning rate")
      .add_double("pas.kappa", 8.0, 0.5, 100.0, "prediction length factor (paper: 8 for the arm)")
      .add_int("reaching.trials", 12, 1, 1000, "places the person holds the marker at")
      .add_double("reaching.trial_seconds", 6.0, 1.0, 120.0,
                  "time the arm has to reach each place, s (the first is the marker's move)")
      .add_double("reaching.move_seconds", 1.0, 0.0, 10.0,
                  "how long the person takes to move the marker to the next place, s")
      .add_double("reaching.target_spread", 0.35, 0.0, 1.5,
                  "the person's places are arm-tip positions of postures within this many "
                  "radians of home on each free joint (within reach, at varied distances)")
      .add_double("reaching.min_initial_error", 0.1, 0.0, 1.0,
                  "a place is used only if the marker there is at least this far (normalised "
                  "visual error) from the resting arm tip")
      .add_bool("reaching.rest_between", true,
                "the arm goes back to its resting (home) posture before each reach")
      .add_bool("world.arm_tip_marker", true,
                "false paints the green arm-tip marker over: the tip is never seen, and the PAS "
                "acts on its predictions alone")
      .add_bool("world.person_marker", true,
                "false: the person never shows the blue marker (no goal is ever seen)")
      .add_double("reaching.success_error", 0.2, 0.01, 1.0,
                  "a trial succeeds when its final normalised visual error is at most this "
                  "(paper: about 0.2 when the markers are next to each other)");
  return s;
}

void PasArmExperiment::validate(const core::Config& c) const {
  if (const std::string problem = nao_world::platform_params(c).validate(); !problem.empty()) {
    throw core::ConfigError("robot." + problem);
  }
  const auto locked = c.get_string_list("robot.locked_joints");
  const bool every_arm_joint_locked = std::all_of(
      std::begin(names::kArmJoints), std::end(names::kArmJoints),
      [&](const char* j) { return std::find(locked.begin(), locked.end(), j) != locked.end(); });
  if (every_arm_joint_locked) {
    throw core::ConfigError("robot.locked_joints: every arm joint is locked; pas-arm needs one");
  }
}

namespace {

constexpr int kWidth = 320, kHeight = 240;
constexpr double kDt = 0.05;  // 20 Hz: the paper's sampling and PAS update rate

// What one camera frame shows of the two markers.
struct MarkerView {
  std::optional<Eigen::VectorXd> tip;   // green arm-tip marker: x, y, size
  std::optional<Eigen::VectorXd> goal;  // blue person marker, when seen whole
  bool goal_seen = false;               // blue blob present at all
};

MarkerView observe(body::Body& body) {
  const body::ImageRGB img = body.capture_rgb(names::kTopCamera);
  MarkerView v;
  if (img.width == 0) return v;  // a dropped frame: nothing seen
  const auto green = perception::find_color_blobs(img, nao_world::arm_tip_colour(), 8);
  const auto blue = perception::find_color_blobs(img, nao_world::person_marker_colour(), 8);
  if (!green.empty()) v.tip = nao_world::blob_feature(green.front(), img.width, img.height, true);
  if (!blue.empty()) {
    v.goal_seen = true;
    // Where the arm passes in front of the marker, the blue blob is cut: its centroid and size
    // are no longer the marker's. The robot keeps its last whole sighting instead.
    if (nao_world::looks_whole(blue.front())) {
      v.goal = nao_world::blob_feature(blue.front(), img.width, img.height, true);
    }
  }
  return v;
}

// Ground truth for scoring: the feature a marker of `radius` at p_W would give, from the model.
std::optional<Eigen::Vector3d> true_feature(const sim::MujocoBody& body, const Eigen::Vector3d& p_W,
                                            double radius) {
  const auto px = body.world().project_to_pixels(names::kTopCamera, p_W);
  if (!px) return std::nullopt;
  const double d = (p_W - body.world().site_position(names::kTopCameraSite)).norm();
  const double fy = body.camera_intrinsics(names::kTopCamera).fy;
  return Eigen::Vector3d(px->x() / kWidth, px->y() / kHeight, 2.0 * fy * radius / d / kHeight);
}

// True if the whole marker (centre +- half its extent) is inside the image, `margin` clear.
bool whole_in_view(const Eigen::Vector3d& f, double margin) {
  const double half_x = 0.5 * f.z() * kHeight / kWidth, half_y = 0.5 * f.z();
  return f.x() - half_x >= margin && f.x() + half_x <= 1.0 - margin && f.y() - half_y >= margin &&
         f.y() + half_y <= 1.0 - margin;
}

// The person's places: the arm-tip positions of random postures near home, found on a second
// copy of the robot (the experimenter knows the robot's reach; the learner never sees this).
// A place counts if the marker there is no nearer the camera than kMinTargetDistance times the
// resting arm tip's distance (not in the robot's face; relative, so it scales with the arm),
// wholly in the resting view and not hidden by the resting arm, and at least `min_error`
// (normalised visual error) from the resting arm tip, so every reach has work to do.
constexpr double kMinTargetDistance = 0.7;
std::vector<Eigen::Vector3d> reach_targets(const sim::NaoPlatformParams& params, int count,
                                           double spread, double min_error, std::mt19937_64& rng) {
  auto planner = sim::make_nao_platform(params);
  const std::string arm = names::kRightArm;
  const auto& info = planner->joint_group(arm);
  const Eigen::VectorXd home = planner->joint_positions(arm);
  planner->world().set_mocap_position(names::kCupBody, Eigen::Vector3d(3.0, 3.0, 0.3));
  planner->world().set_mocap_position(names::kOccluderBody, Eigen::Vector3d(3.0, 3.0, 0.6));
  const auto home_tip = true_feature(*planner, planner->world().site_position(names::kArmTipSite),
                                     sim::kNaoArmTipMarkerRadius);
  const double home_distance = (planner->world().site_position(names::kArmTipSite) -
                                planner->world().site_position(names::kTopCameraSite))
                                   .norm();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> targets;
  for (int attempt = 0; static_cast<int>(targets.size()) < count && attempt < 100 * count;
       ++attempt) {
    Eigen::VectorXd q = home;
    for (int j = 0; j < q.size(); ++j) {
      q[j] = std::clamp(home[j] + spread * u(rng), info.lower[j] + 0.05, info.upper[j] - 0.05);
    }
    body::move_joints(*planner, arm, q);
    const Eigen::Vector3d p = planner->world().site_position(names::kArmTipSite);
    const auto f = true_feature(*planner, p, sim::kNaoPersonMarkerRadius);
    const double d = (p - planner->world().site_position(names::kTopCameraSite)).norm();
    if (!f || !home_tip || d < kMinTargetDistance * home_distance || !whole_in_view(*f, 0.02) ||
        (*f - *home_tip).norm() < min_error) {
      continue;
    }
    // Seen whole, with the arm at rest?
    body::move_joints(*planner, arm, home);
    planner->world().set_mocap_position(names::kPersonMarkerBody, p);
    planner->advance(planner->control_period());
    const auto img = planner->capture_rgb(names::kTopCamera);
    const auto blue = perception::find_color_blobs(img, nao_world::person_marker_colour(), 8);
    planner->world().set_mocap_position(names::kPersonMarkerBody, Eigen::Vector3d(3.0, -3.0, 0.3));
    if (blue.empty() || !nao_world::looks_whole(blue.front())) continue;
    targets.push_back(p);
  }
  return targets;
}

}  // namespace

bool PasArmExperiment::run(const LegacyRunContext& ctx) {
  const core::Config& c = ctx.config;
  const RunClock clock;
  require_plotting_library();  // fail before simulating, not after
  ctx.folder.remove_stale({"summary.json", "series.csv", "reach_trials.csv", "report.html"});
  std::mt19937_64 rng(static_cast<std::uint64_t>(c.get_int("seed")));
  sim::NaoPlatformParams params = nao_world::platform_params(c);
  params.arm_tip_marker_visible = c.get_bool("world.arm_tip_marker");
  const bool show_goal = c.get_bool("world.person_marker");
  auto body = sim::make_nao_platform(params);
  const std::string arm = names::kRightArm;
  const std::string head = names::kHead;
  const Eigen::Vector3d away_cup(3.0, 3.0, 0.3), away_marker(3.0, -3.0, 0.3);
  body->world().set_mocap_position(names::kCupBody, away_cup);
  body->world().set_mocap_position(names::kOccluderBody, Eigen::Vector3d(3.0, 3.0, 0.6));
  body->world().set_mocap_position(names::kPersonMarkerBody, away_marker);
  const Eigen::VectorXd home = body->joint_positions(arm);
  const int dofs = static_cast<int>(home.size());
  nlohmann::json summary;

  // 1. Constrained exploration of the arm, watching the arm tip; the SMP.
  learning::pas::ExplorationOptions explore;
  explore.amplitude = c.get_double("exploration.amplitude");
  explore.steps = static_cast<int>(c.get_int("exploration.steps"));
  explore.feature_dims = 3;
  const auto exploration = learning::pas::explore_constrained(
      *body, arm, home, [&] { return observe(*body).tip; }, explore);
  // Table I, SMP arm: N_IO = 3 + N, 15, 5; tau 7, 20, 20.
  const auto smp_cfg = nao_world::table_one_network(3 + dofs, 15, 5);
  const auto smp_train = nao_world::training_options(c, "smp");
  learning::pas::PasOptions pas_options;
  pas_options.kappa = c.get_double("pas.kappa");
  const auto t_smp = std::chrono::steady_clock::now();
  PredictiveActionSelector pas(exploration, smp_cfg, smp_train, rng, pas_options);
  summary["exploration_samples"] = exploration.samples;
  summary["sequences"] = exploration.sequences.size();
  summary["arm_dofs"] = dofs;
  summary["exploration_feature_missing"] = exploration.feature_missing;
  summary["arm_tip_ever_seen"] = exploration.feature_ever_seen;
  summary["mtrnn_train_seconds"] = nao_world::seconds_since(t_smp);
  summary["mtrnn_final_loss"] = pas.training().loss_per_epoch.back();
  summary["smp_recall_error"] = pas.recall_error();
  body::move_joints(*body, arm, home);

  // 2. Reaching. The person's places, then one trial per place.
  const int trials = static_cast<int>(c.get_int("reaching.trials"));
  const double trial_seconds = c.get_double("reaching.trial_seconds");
  const double move_seconds = std::min(c.get_double("reaching.move_seconds"), trial_seconds);
  const double success_error = c.get_double("reaching.success_error");
  const bool rest_between = c.get_bool("reaching.rest_between");
  const auto targets = reach_targets(params, trials, c.get_double("reaching.target_spread"),
                                     c.get_double("reaching.min_initial_error"), rng);
  if (static_cast<int>(targets.size()) < trials) {
    // Reported, not fatal: the summary says how many places there were (reach_targets_found).
    fmt::print(stderr,
               "pas-arm: warning: the person found only {} of {} places within the arm's reach "
               "and in view (reaching.target_spread {}, reaching.min_initial_error {})\n",
               targets.size(), trials, c.get_double("reaching.target_spread"),
               c.get_double("reaching.min_initial_error"));
  }
  std::vector<sim::Waypoint> legs;
  // The first place: the marker is there from the start; then a move and a rest per trial.
  const Eigen::Vector3d marker_start = targets.empty() ? away_marker : targets.front();
  if (!targets.empty()) legs.push_back({marker_start, 0.0, trial_seconds});
  for (std::size_t i = 1; i < targets.size(); ++i) {
    legs.push_back({targets[i], move_seconds, trial_seconds - move_seconds});
  }
  const sim::ScriptedPerson person(marker_start, legs);

  core::SeriesTable series({"t", "trial", "true_error", "observed_error", "tip_seen", "goal_seen",
                            "goal_x", "goal_y", "goal_size", "tip_x", "tip_y", "tip_size",
                            "tip_pred_x", "tip_pred_y", "tip_pred_size", "true_tip_x", "true_tip_y",
                            "true_tip_size"});
  core::SeriesTable trial_table({"trial", "target_x", "target_y", "target_z", "target_distance",
                                 "initial_error", "final_error", "success", "tip_hidden_fraction"});
  const int steps_per_trial = static_cast<int>(std::lround(trial_seconds / kDt));
  core::Progress progress("pas-arm", steps_per_trial * static_cast<int>(targets.size()),
                          ctx.show_progress);
  const auto& norm = exploration.normaliser;
  // Before the tip was ever seen, the PAS starts from the feature recorded at home.
  Eigen::VectorXd v_f = exploration.sequences.back().front().head(3);
  std::optional<Eigen::VectorXd> v_g;
  // Per step: the PAS's predicted tip after its move, whether it moved, and what was seen.
  std::vector<Eigen::VectorXd> predicted;
  std::vector<bool> moved;
  std::vector<std::optional<Eigen::VectorXd>> seen_tip;
  std::vector<double> final_errors, initial_errors;
  bool goal_ever_seen = false;
  std::vector<double> hidden_prediction_errors;  // |predicted - true tip| while the tip is unseen
  int successes = 0, hidden_steps_total = 0, step = 0;
  const double nan = std::nan("");
  for (std::size_t trial = 0; trial < targets.size() && !ctx.stop_requested; ++trial) {
    std::vector<double> errors;
    int hidden = 0;
    if (rest_between && trial > 0) {
      // The robot lowers its arm to rest while the person moves the marker; the trial's clock
      // (and the person's) stand still meanwhile, so every reach gets its full time.
      body::move_joints(*body, arm, home);
    }
    // The error the reach starts from: the resting tip against the marker's next place.
    double start_error = nan;
    {
      const auto tip = true_feature(*body, body->world().site_position(names::kArmTipSite),
                                    sim::kNaoArmTipMarkerRadius);
      const auto place = true_feature(*body, targets[trial], sim::kNaoPersonMarkerRadius);
      if (tip && place) start_error = (*tip - *place).norm();
    }
    for (int k = 0; k < steps_per_trial && !ctx.stop_requested; ++k, ++step) {
      const double t = step * kDt;
      // Where the person holds the marker (scored against even when it is not shown).
      const Eigen::Vector3d marker_W = person.position_at(t);
      if (show_goal) body->world().set_mocap_position(names::kPersonMarkerBody, marker_W);
      const MarkerView view = observe(*body);
      if (view.goal) v_g = view.goal;
      goal_ever_seen = goal_ever_seen || view.goal_seen;
      if (view.tip) {
        v_f = *view.tip;
      } else {
        ++hidden;  // out of view or hidden: act on the PAS's own prediction (eq. 9-10)
      }
      seen_tip.push_back(view.tip);
      const auto true_tip = true_feature(*body, body->world().site_position(names::kArmTipSite),
                                         sim::kNaoArmTipMarkerRadius);
      const auto true_goal = true_feature(*body, marker_W, sim::kNaoPersonMarkerRadius);
      const double e_true = true_tip && true_goal ? (*true_tip - *true_goal).norm() : nan;
      if (!view.tip && true_tip) hidden_prediction_errors.push_back((v_f - *true_tip).norm());
      errors.push_back(e_true);
      Eigen::VectorXd p_out = norm.normalise(body->joint_positions(arm));
      Eigen::VectorXd v_pred = v_f;
      bool any_move = false;
      if (v_g) {
        const auto decision = pas.select(*v_g, v_f, p_out);
        p_out = decision.p_out;
        v_pred = decision.v_f_predicted;
        for (int d = 0; d < dofs; ++d) {
          const int w = decision.winners[static_cast<std::size_t>(d)];
          any_move = any_move || (w >= 0 && exploration.dof[static_cast<std::size_t>(w)] == d);
        }
      }
      predicted.push_back(v_pred);
      moved.push_back(any_move);
      series.add_row({t, static_cast<double>(trial), e_true,
                      v_g && view.tip ? (*v_g - *view.tip).norm() : nan, view.tip ? 1.0 : 0.0,
                      view.goal_seen ? 1.0 : 0.0, v_g ? (*v_g)[0] : nan, v_g ? (*v_g)[1] : nan,
                      v_g ? (*v_g)[2] : nan, view.tip ? (*view.tip)[0] : nan,
                      view.tip ? (*view.tip)[1] : nan, view.tip ? (*view.tip)[2] : nan, v_pred[0],
                      v_pred[1], v_pred[2], true_tip ? (*true_tip)[0] : nan,
                      true_tip ? (*true_tip)[1] : nan, true_tip ? (*true_tip)[2] : nan});
      if (!view.tip) v_f = v_pred;  // eq. (9)-(10): the prediction stands in until seen again
      body->command_positions(arm, norm.joints(p_out)
                                       .cwiseMax(body->joint_group(arm).lower)
                                       .cwiseMin(body->joint_group(arm).upper));
      body->advance(kDt);
      progress.update(step,
                      fmt::format("trial {}/{} error {:.3f}", trial + 1, targets.size(), e_true));
    }
    if (static_cast<int>(errors.size()) < steps_per_trial) break;  // stopped mid-trial
    // Final error: the mean over the trial's last 0.25 s (five PAS cycles).
    double final_error = 0.0;
    int n = 0;
    for (std::size_t i = errors.size() - 5; i < errors.size(); ++i) {
      if (std::isfinite(errors[i])) {
        final_error += errors[i];
        ++n;
      }
    }
    final_error = n ? final_error / n : nan;
    if (std::isfinite(start_error)) initial_errors.push_back(start_error);
    const bool success = std::isfinite(final_error) && final_error <= success_error;
    successes += success ? 1 : 0;
    hidden_steps_total += hidden;
    if (std::isfinite(final_error)) final_errors.push_back(final_error);
    const Eigen::Vector3d& p = targets[trial];
    trial_table.add_row({static_cast<double>(trial), p.x(), p.y(), p.z(),
                         (p - body->world().site_position(names::kTopCameraSite)).norm(),
                         start_error, final_error, success ? 1.0 : 0.0,
                         static_cast<double>(hidden) / steps_per_trial});
  }
  const bool complete = !ctx.stop_requested && !targets.empty();
  progress.finish(complete ? "done" : "stopped");
  const int finished_trials = static_cast<int>(trial_table.rows().size());

  // How far ahead the PAS's tip prediction is best: its predicted tip after a move, against the
  // tip seen 1..8 cycles (50..400 ms) later; lag 0 is the tip seen when the move was chosen.
  constexpr int kMaxLag = 8;
  const nao_world::PredictionLags lags =
      nao_world::prediction_lags(predicted, moved, seen_tip, kMaxLag);
  const int best_lag = lags.best_lag;
  nlohmann::json by_lag = nlohmann::json::array();
  for (const auto& e : lags.error)
    by_lag.push_back(e ? nlohmann::json(*e) : nlohmann::json(nullptr));

  nlohmann::json out = clock.summary_header("pas-arm", c.get_int("seed"), complete, body->time());
  out.update(summary);
  out["reach_targets_found"] = targets.size();
  out["person_marker_ever_seen"] = goal_ever_seen;
  out["reach_trials"] = finished_trials;
  out["reach_successes"] = successes;
  out["reach_success_rate"] =
      finished_trials ? nlohmann::json(static_cast<double>(successes) / finished_trials) : nullptr;
  out["reach_final_visual_error"] = nao_world::median_or_null(final_errors);
  out["reach_initial_visual_error"] = nao_world::median_or_null(initial_errors);
  out["tip_hidden_fraction"] = finished_trials
                                   ? nlohmann::json(static_cast<double>(hidden_steps_total) /
                                                    (finished_trials * steps_per_trial))
                                   : nullptr;
  out["tip_prediction_horizon_ms"] =
      best_lag > 0 ? nlohmann::json(std::lround(best_lag * kDt * 1000.0)) : nullptr;
  out["tip_prediction_error"] =
      best_lag > 0 ? nlohmann::json(*lags.error[static_cast<std::size_t>(best_lag)]) : nullptr;
  out["tip_prediction_error_by_lag"] = by_lag;
  out["tip_prediction_error_hidden"] = nao_world::mean_or_null(hidden_prediction_errors);
  ctx.folder.write_json("summary.json", out);
  ctx.folder.write_text("series.csv", series.to_csv());
  ctx.folder.write_text("reach_trials.csv", trial_table.to_csv());

  report::Report r("Ontogeny: PAS arm control (paper 002)");
  r.add_paragraph(fmt::format(
      "Seed {}. {} exploration samples in {} sequences ({} arm DOF); SMP loss {:.2g}. {} of {} "
      "reaches ended within a normalised visual error of {:.2f}.",
      c.get_int("seed"), exploration.samples, exploration.sequences.size(), dofs,
      pas.training().loss_per_epoch.back(), successes, finished_trials, success_error));
  const auto t = series.column("t");
  r.begin_row();
  r.add_line_chart(
      "Fig. 4 (left): goal (blue marker) and arm tip (green), image x", {.label = "time, s"},
      {.label = "normalised x", .min = 0.0, .max = 1.0},
      {{.label = "goal x", .x = t, .y = series.column("goal_x"), .color = "#0055cc"},
       {.label = "arm tip x (seen)", .x = t, .y = series.column("tip_x"), .color = "#009e3a"}},
      "The goal is the robot's last clean sighting of the marker.");
  r.add_line_chart(
      "Fig. 4 (left): image y", {.label = "time, s"},
      {.label = "normalised y", .min = 0.0, .max = 1.0},
      {{.label = "goal y", .x = t, .y = series.column("goal_y"), .color = "#0055cc"},
       {.label = "arm tip y (seen)", .x = t, .y = series.column("tip_y"), .color = "#009e3a"}});
  r.add_line_chart(
      "Fig. 4 (left): contour size (distance cue)", {.label = "time, s"},
      {.label = "sqrt(area) / image height", .min = 0.0},
      {{.label = "goal size", .x = t, .y = series.column("goal_size"), .color = "#0055cc"},
       {.label = "arm tip size (seen)",
        .x = t,
        .y = series.column("tip_size"),
        .color = "#009e3a"}});
  r.end_row();
  r.begin_row();
  r.add_line_chart(
      "Fig. 4 (right): arm tip x seen (green) and predicted (magenta)", {.label = "time, s"},
      {.label = "normalised x", .min = 0.0, .max = 1.0},
      {{.label = "seen", .x = t, .y = series.column("tip_x"), .color = "#009e3a"},
       {.label = "PAS prediction", .x = t, .y = series.column("tip_pred_x"), .color = "#cc00cc"}},
      "The prediction made at each step is drawn at the step it was made.");
  r.add_line_chart(
      "Reaching: true normalised visual error", {.label = "time, s"},
      {.label = "error (x, y, size)", .min = 0.0, .max = 1.0},
      {{.label = "true error", .x = t, .y = series.column("true_error")},
       {.label = "success threshold",
        .x = {t.empty() ? 0.0 : t.front(), t.empty() ? 0.0 : t.back()},
        .y = {success_error, success_error},
        .dashed = true}},
      fmt::format("A new place every {:.0f} s. Paper: about 0.2 when reached.", trial_seconds));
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
  r.write(ctx.folder.file("report.html"));
  return complete;
}

}  // namespace ontogeny::experiments
