#include "experiments/pas/pas_arm_experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "body/motion.h"
#include "core/progress.h"
#include "experiments/pas/nao_world.h"
#include "experiments/pas/pas_arm_results.h"
#include "experiments/pas/pas_settings.h"
#include "experiments/pas/smp_open_loop.h"
#include "learning/pas/exploration.h"
#include "learning/pas/pas.h"
#include "perception/color_blobs.h"
#include "sim/nao_platform.h"
#include "sim/scripted_person.h"

namespace ontogeny::experiments {

namespace names = sim::nao_names;
using learning::pas::ExplorationData;
using learning::pas::PredictiveActionSelector;
using pas::PasArmResults;
using pas::PasArmSettings;
using pas::ReachStep;
using pas::ReachTrial;

core::ConfigSchema PasArmExperiment::schema() const { return core::declare_keys<PasArmSettings>(); }

void PasArmExperiment::validate(const core::Config& c) const {
  const PasArmSettings settings = core::read_keys<PasArmSettings>(c);
  core::require_valid(settings.robot, "robot.");
  nao_world::require_a_free_joint(settings.robot.locked_joints, names::kArmJoints, "arm", "pas-arm");
  require_model_builds([&] { sim::make_nao_platform(settings.robot); });
}

std::unique_ptr<Results> PasArmExperiment::make_results(const core::Config& c) const {
  return std::make_unique<PasArmResults>(core::read_keys<PasArmSettings>(c));
}

namespace {

constexpr int kWidth = 320, kHeight = 240;
constexpr double kDt = nao_world::kCycleSeconds;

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
  const double home_distance =
      (planner->world().site_position(names::kArmTipSite) - planner->world().site_position(names::kTopCameraSite))
          .norm();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> targets;
  // Postures are set, not moved to: only the tip's place matters, and a far set's places are
  // rare (about 1 in 100 postures for the wide set's defaults).
  for (int attempt = 0; static_cast<int>(targets.size()) < count && attempt < 1000 * count;
       ++attempt) {
    Eigen::VectorXd q = home;
    for (int j = 0; j < q.size(); ++j) {
      q[j] = std::clamp(home[j] + spread * u(rng), info.lower[j] + 0.05, info.upper[j] - 0.05);
    }
    planner->world().set_joint_positions(arm, q);
    const Eigen::Vector3d p = planner->world().site_position(names::kArmTipSite);
    const auto f = true_feature(*planner, p, sim::kNaoPersonMarkerRadius);
    const double d = (p - planner->world().site_position(names::kTopCameraSite)).norm();
    if (!f || !home_tip || d < kMinTargetDistance * home_distance || !whole_in_view(*f, 0.02) ||
        (*f - *home_tip).norm() < min_error) {
      continue;
    }
    // Seen whole, with the arm at rest?
    planner->world().set_joint_positions(arm, home);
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

// The near or wide set's places. Too few is reported, not fatal: the summary says how many
// there were (reach_targets_found, reach_wide_targets_found).
std::vector<Eigen::Vector3d> places(const PasArmSettings& s, bool wide, std::mt19937_64& rng) {
  const int count = wide ? s.wide_trials : s.trials;
  const double spread = wide ? s.wide_spread : s.target_spread;
  const double min_error = wide ? s.wide_min_initial_error : s.min_initial_error;
  if (count == 0) return {};
  std::vector<Eigen::Vector3d> found = reach_targets(s.robot, count, spread, min_error, rng);
  if (static_cast<int>(found.size()) < count) {
    fmt::print(stderr,
               "pas-arm: warning: the person found only {} of {} {} places within the arm's "
               "reach and in view (spread {} rad, least initial error {})\n",
               found.size(), count, wide ? "wide" : "near", spread, min_error);
  }
  return found;
}

// The person's script: the marker is at the first place from the start; then a move and a rest
// per place, a trial's time in all.
sim::ScriptedPerson person_script(const std::vector<Eigen::Vector3d>& targets,
                                  const PasArmSettings& settings,
                                  const Eigen::Vector3d& marker_away) {
  const double move_seconds = std::min(settings.move_seconds, settings.trial_seconds);
  std::vector<sim::Waypoint> legs;
  const Eigen::Vector3d marker_start = targets.empty() ? marker_away : targets.front();
  if (!targets.empty()) legs.push_back({marker_start, 0.0, settings.trial_seconds});
  for (std::size_t i = 1; i < targets.size(); ++i) {
    legs.push_back({targets[i], move_seconds, settings.trial_seconds - move_seconds});
  }
  return sim::ScriptedPerson(marker_start, legs);
}

// 2. Reaching: trial by trial, the PAS drives the arm-tip feature to the marker's, scored into
// `out`.
class ReachingPhase {
 public:
  ReachingPhase(sim::MujocoBody& body, const PredictiveActionSelector& pas,
                const ExplorationData& exploration, const Eigen::VectorXd& home,
                const std::vector<Eigen::Vector3d>& targets, bool wide,
                const sim::ScriptedPerson& person, PasArmResults& out)
      : body_(body),
        pas_(pas),
        exploration_(exploration),
        home_(home),
        targets_(targets),
        wide_(wide),
        person_(person),
        out_(out),
        // Before the tip was ever seen, the PAS starts from the feature recorded at home.
        v_f_(exploration.sequences.back().front().head(3)),
        first_step_(static_cast<int>(out.steps.size())) {}

  // The reach to targets[trial]; false if stopped before the trial's time was up.
  bool reach(int trial, const StopRequest& stop, core::Progress& progress);
  int trials() const { return static_cast<int>(targets_.size()); }

 private:
  // One PAS cycle of `trial`, recorded in out.steps; returns its true error.
  double cycle(int trial);
  // The true error of the tip where it is now against a marker at `place`; NaN if either is
  // behind the camera.
  double error_to(const Eigen::Vector3d& place) const;

  sim::MujocoBody& body_;
  const PredictiveActionSelector& pas_;
  const ExplorationData& exploration_;
  Eigen::VectorXd home_;
  const std::vector<Eigen::Vector3d>& targets_;
  bool wide_ = false;
  const sim::ScriptedPerson& person_;
  PasArmResults& out_;
  Eigen::VectorXd v_f_;                 // the tip the PAS acts on: seen, else its prediction
  std::optional<Eigen::VectorXd> v_g_;  // the goal: the last whole sighting of the marker
  int step_ = 0;                        // cycles since the set's reaching began
  int first_step_ = 0;                  // cycles of reaching before this set's
};

bool ReachingPhase::reach(int trial, const StopRequest& stop, core::Progress& progress) {
  const std::string arm = names::kRightArm;
  const int steps_per_trial = out_.steps_per_trial();
  if (out_.settings.rest_between && trial > 0) {
    // The robot lowers its arm to rest while the person moves the marker; the trial's clock
    // (and the person's) stand still meanwhile, so every reach gets its full time.
    body::move_joints(body_, arm, home_);
  }
  const Eigen::Vector3d& p = targets_[static_cast<std::size_t>(trial)];
  // The error the reach starts from: the resting tip against the marker's next place.
  ReachTrial record;
  record.trial = trial;
  record.wide = wide_;
  record.target = p;
  record.initial_error = error_to(p);
  std::vector<double> errors;
  const std::size_t first_step = out_.steps.size();
  for (int k = 0; k < steps_per_trial && !stop; ++k, ++step_) {
    const double e_true = cycle(trial);
    errors.push_back(e_true);
    progress.update(
        static_cast<int>(out_.steps.size()), fmt::format("{}trial {}/{} error {:.3f}", wide_ ? "wide " : "",
                                         trial + 1, targets_.size(), e_true));
  }
  if (static_cast<int>(errors.size()) < steps_per_trial) return false;  // stopped mid-trial
  // Final error: the mean over the trial's last 0.25 s (five PAS cycles).
  double final_error = 0.0;
  int n = 0;
  for (std::size_t i = errors.size() - 5; i < errors.size(); ++i) {
    if (std::isfinite(errors[i])) {
      final_error += errors[i];
      ++n;
    }
  }
  record.final_error = n ? final_error / n : std::nan("");
  record.success =
      std::isfinite(record.final_error) && record.final_error <= out_.settings.success_error;
  record.success_strict =
      std::isfinite(record.final_error) && record.final_error <= out_.settings.strict_error;
  for (std::size_t i = first_step; i < out_.steps.size(); ++i) {
    record.hidden_steps += out_.steps[i].tip ? 0 : 1;
  }
  record.target_distance = (p - body_.world().site_position(names::kTopCameraSite)).norm();
  out_.trials.push_back(record);
  return true;
}

double ReachingPhase::error_to(const Eigen::Vector3d& place) const {
  const auto tip =
      true_feature(body_, body_.world().site_position(names::kArmTipSite), sim::kNaoArmTipMarkerRadius);
  const auto goal = true_feature(body_, place, sim::kNaoPersonMarkerRadius);
  return tip && goal ? (*tip - *goal).norm() : std::nan("");
}

double ReachingPhase::cycle(int trial) {
  const std::string arm = names::kRightArm;
  ReachStep step;
  step.t = (first_step_ + step_) * kDt;
  step.trial = trial;
  step.wide = wide_;
  // Where the person holds the marker (scored against even when it is not shown).
  const Eigen::Vector3d marker_W = person_.position_at(step_ * kDt);
  if (out_.settings.show_person_marker)
    body_.world().set_mocap_position(names::kPersonMarkerBody, marker_W);
  const MarkerView view = observe(body_);
  if (view.goal) v_g_ = view.goal;
  step.goal = v_g_;
  step.goal_seen = view.goal_seen;
  step.tip = view.tip;
  // Out of view or hidden: act on the PAS's own prediction (eq. 9-10).
  if (view.tip) v_f_ = *view.tip;
  step.true_tip =
      true_feature(body_, body_.world().site_position(names::kArmTipSite), sim::kNaoArmTipMarkerRadius);
  const auto true_goal = true_feature(body_, marker_W, sim::kNaoPersonMarkerRadius);
  step.true_error = step.true_tip && true_goal ? (*step.true_tip - *true_goal).norm() : NAN;
  if (!view.tip && step.true_tip) step.hidden_prediction_error = (v_f_ - *step.true_tip).norm();
  Eigen::VectorXd p_out = exploration_.normaliser.normalise(body_.joint_positions(arm));
  step.tip_predicted = v_f_;
  if (v_g_) {
    const auto decision = pas_.select(*v_g_, v_f_, p_out);
    p_out = decision.p_out;
    step.tip_predicted = decision.v_f_predicted;
    for (int d = 0; d < out_.arm_dofs; ++d) {
      const int w = decision.winners[static_cast<std::size_t>(d)];
      step.moved = step.moved || (w >= 0 && exploration_.dof[static_cast<std::size_t>(w)] == d);
    }
  }
  if (!view.tip) v_f_ = step.tip_predicted;  // eq. (9)-(10): it stands in until seen again
  out_.steps.push_back(step);
  body_.command_positions(arm, exploration_.normaliser.joints(p_out)
                                   .cwiseMax(body_.joint_group(arm).lower)
                                   .cwiseMin(body_.joint_group(arm).upper));
  body_.advance(kDt);
  return step.true_error;
}

}  // namespace

bool PasArmExperiment::run(const RunContext& ctx, Results& results) const {
  auto& out = results_as<PasArmResults>(results);
  const PasArmSettings& settings = out.settings;
  std::mt19937_64 rng(static_cast<std::uint64_t>(settings.seed));
  auto body = sim::make_nao_platform(settings.robot);
  const SimTimeKeeper time(out.sim_seconds, *body);
  const std::string arm = names::kRightArm;
  const Eigen::Vector3d away_marker(3.0, -3.0, 0.3);
  body->world().set_mocap_position(names::kCupBody, Eigen::Vector3d(3.0, 3.0, 0.3));
  body->world().set_mocap_position(names::kOccluderBody, Eigen::Vector3d(3.0, 3.0, 0.6));
  body->world().set_mocap_position(names::kPersonMarkerBody, away_marker);
  const Eigen::VectorXd home = body->joint_positions(arm);
  out.arm_dofs = static_cast<int>(home.size());

  // 1. Constrained exploration of the arm, watching the arm tip; the SMP.
  const auto exploration = learning::pas::explore_constrained(
      *body, arm, home, [&] { return observe(*body).tip; },
      stoppable(settings.exploration, ctx.stop_requested));
  if (exploration.stopped) return false;
  // Table I, SMP arm: N_IO = 3 + N, 15, 5; tau 7, 20, 20.
  const auto smp_cfg = nao_world::table_one_network(3 + out.arm_dofs, 15, 5);
  const auto train_start = std::chrono::steady_clock::now();
  const PredictiveActionSelector pas(
      exploration, smp_cfg, stoppable(settings.smp, ctx.stop_requested), rng,
      settings.pas);
  if (pas.training().stopped) return false;
  out.smp = nao_world::smp_record(exploration, pas, train_start);
  body::move_joints(*body, arm, home);

  // 2. Reaching. The person's places, near then wide, then one trial per place.
  out.targets = places(settings, false, rng);
  out.wide_targets = places(settings, true, rng);
  const int trials = static_cast<int>(out.targets.size() + out.wide_targets.size());
  core::Progress progress("pas-arm", out.steps_per_trial() * trials, ctx.show_progress);
  bool stopped = false;
  for (const bool wide : {false, true}) {
    const auto& targets = wide ? out.wide_targets : out.targets;
    const sim::ScriptedPerson person = person_script(targets, settings, away_marker);
    ReachingPhase reaching(*body, pas, exploration, home, targets, wide, person, out);
    for (int trial = 0; trial < reaching.trials() && !stopped; ++trial) {
      stopped = !reaching.reach(trial, ctx.stop_requested, progress) || ctx.stop_requested;
    }
  }
  // 3. The SMP's m-step predictions, open loop, with the person's marker away.
  if (settings.open_loop_test && !stopped && !ctx.stop_requested) {
    body->world().set_mocap_position(names::kPersonMarkerBody, away_marker);
    out.open_loop_options.cycle_seconds = kDt;
    out.open_loop = pas::smp_open_loop(*body, arm, home, pas, exploration,
                                       [&] { return observe(*body).tip; }, out.open_loop_options);
  }
  // Without a single near place there was nothing to reach: the protocol could not run its
  // part 2.
  const bool complete = !stopped && !ctx.stop_requested && !out.targets.empty();
  progress.finish(complete ? "done" : "stopped");
  return complete;
}

}  // namespace ontogeny::experiments
