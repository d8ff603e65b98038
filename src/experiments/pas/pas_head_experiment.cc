#include "experiments/pas/pas_head_experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "body/motion.h"
#include "core/progress.h"
#include "experiments/pas/nao_world.h"
#include "experiments/pas/pas_head_results.h"
#include "experiments/pas/pas_settings.h"
#include "learning/pas/exploration.h"
#include "learning/pas/feature_predictor.h"
#include "learning/pas/motion_lead.h"
#include "learning/pas/pas.h"
#include "perception/color_blobs.h"
#include "sim/nao_platform.h"
#include "sim/scripted_person.h"

namespace ontogeny::experiments {

namespace names = sim::nao_names;
using learning::pas::FeaturePredictor;
using learning::pas::PredictiveActionSelector;
using pas::PasHeadResults;
using pas::PasHeadSettings;
using pas::TrackingStep;

core::ConfigSchema PasHeadExperiment::schema() const {
  return core::declare_keys<PasHeadSettings>();
}

void PasHeadExperiment::validate(const core::Config& c) const {
  const PasHeadSettings settings = core::read_keys<PasHeadSettings>(c);
  core::require_valid(settings.robot, "robot.");
  nao_world::require_a_free_joint(settings.robot.locked_joints, names::kHeadJoints, "head", "pas-head");
  require_model_builds([&] { sim::make_nao_platform(settings.robot); });
}

std::unique_ptr<Results> PasHeadExperiment::make_results(const core::Config& c) const {
  return std::make_unique<PasHeadResults>(core::read_keys<PasHeadSettings>(c));
}

namespace {

constexpr int kWidth = 320, kHeight = 240;  // the top camera's image, pixels
constexpr double kDt = nao_world::kCycleSeconds;
const Eigen::Vector2d kGoal(0.5, 0.5);  // tracking keeps the cup in the middle of the view

// v_f: the cup's centroid in the image, normalised to [0, 1] on both axes.
std::optional<Eigen::VectorXd> observe_cup(body::Body& body) {
  const body::ImageRGB img = body.capture_rgb(names::kTopCamera);
  const auto blobs = perception::find_color_blobs(img, nao_world::cup_colour(), 8);
  if (blobs.empty()) return std::nullopt;
  return nao_world::blob_feature(blobs.front(), img.width, img.height, /*with_size=*/false);
}

// Ground truth for scoring: where the cup's centre projects, normalised; nullopt if behind.
std::optional<Eigen::Vector2d> true_feature(const sim::MujocoBody& body) {
  const auto px = body.world().project_to_pixels(names::kTopCamera, body.world().body_position(names::kCupBody));
  if (!px) return std::nullopt;
  return Eigen::Vector2d(px->x() / kWidth, px->y() / kHeight);
}

// The point of `box` that projects nearest the image centre (the experimenter puts the cup where
// the robot looks).
Eigen::Vector3d point_in_view_centre(const sim::MujocoBody& body, const sim::PositionBox& box) {
  Eigen::Vector3d best = box.lo;
  double best_d = INFINITY;
  for (int i = 0; i <= 10; ++i) {
    for (int j = 0; j <= 10; ++j) {
      for (int k = 0; k <= 4; ++k) {
        const Eigen::Vector3d p =
            box.lo + (box.hi - box.lo).cwiseProduct(Eigen::Vector3d(i / 10.0, j / 10.0, k / 4.0));
        const auto px = body.world().project_to_pixels(names::kTopCamera, p);
        if (!px) continue;
        const double d = (*px - Eigen::Vector2d(kWidth / 2.0, kHeight / 2.0)).norm();
        if (d < best_d) {
          best_d = d;
          best = p;
        }
      }
    }
  }
  return best;
}

// The scene: the cup in front where the resting head looks; occluder and person marker out of
// the way for now. Returns the cup's home.
Eigen::Vector3d set_scene(sim::MujocoBody& body) {
  const sim::PositionBox front{{0.35, -0.35, 0.05}, {0.75, 0.25, 0.45}};
  const Eigen::Vector3d cup_home = point_in_view_centre(body, front);
  body.world().set_mocap_position(names::kCupBody, cup_home);
  body.world().set_mocap_position(names::kOccluderBody, Eigen::Vector3d(3.0, 3.0, 0.3));
  body.world().set_mocap_position(names::kPersonMarkerBody, Eigen::Vector3d(3.0, -3.0, 0.3));
  return cup_home;
}

// 2. The cup passes the person makes in front of the resting head, as the robot sees them: the
// TRFP's training trajectories.
std::vector<learning::mtrnn::Sequence> watch_cup_passes(sim::MujocoBody& body,
                                                        const Eigen::Vector3d& cup_home, int count,
                                                        std::mt19937_64& rng,
                                                        const StopRequest& stop) {
  std::vector<learning::mtrnn::Sequence> trajectories;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < count && !stop; ++k) {
    const Eigen::Vector3d a = cup_home + Eigen::Vector3d(0.0, 0.12 * u(rng), 0.08 * u(rng));
    const Eigen::Vector3d b = cup_home + Eigen::Vector3d(0.0, 0.12 * u(rng), 0.08 * u(rng));
    const sim::ScriptedPerson pass(a, {{b, 1.0, 0.0}}, sim::Interpolation::kLinear);
    learning::mtrnn::Sequence seq;
    for (double t = 0.0; t <= pass.total_duration() + 1e-9; t += kDt) {
      pass.apply(body, names::kCupBody, t);
      body.advance(kDt);
      if (const auto v = observe_cup(body)) seq.push_back(*v);
    }
    if (seq.size() >= 5) trajectories.push_back(std::move(seq));
  }
  return trajectories;
}

// 3 and 4. The person's script: random moves about the view, a pass behind the occluder, rests.
// The occluder stands to one side, between the robot and the cup's path there (`occluder` is
// where); the cup passes behind it and comes back to rest where the robot first saw it.
sim::ScriptedPerson person_script(const sim::MujocoBody& body, const Eigen::Vector3d& cup_home,
                                  std::mt19937_64& rng, Eigen::Vector3d& occluder) {
  sim::RandomScriptOptions script_options;
  // Random moves on the other side of the view from the occluder.
  const sim::PositionBox person_box{cup_home - Eigen::Vector3d(0.1, 0.02, 0.08),
                                    cup_home + Eigen::Vector3d(0.1, 0.15, 0.08)};
  sim::ScriptedPerson random =
      sim::ScriptedPerson::random_script(rng, person_box, 8, script_options);
  std::vector<sim::Waypoint> legs = random.waypoints();
  const Eigen::Vector3d camera = body.world().site_position(names::kTopCameraSite);
  const Eigen::Vector3d aside = cup_home + Eigen::Vector3d(0.0, -0.18, 0.0);
  occluder = camera + 0.8 * (aside - camera);
  const auto pass = sim::ScriptedPerson::occluder_pass(camera, occluder, 0.1, 0.25, 1.5, 3.0, 1.0);
  legs.insert(legs.end(), pass.begin(), pass.end());
  legs.push_back({cup_home, 1.5, 3.0});
  return sim::ScriptedPerson(random.start(), legs);
}

// 3 and 4. Tracking, then evading: one PAS cycle at a time, scored into `out`.
class TrackingPhase {
 public:
  TrackingPhase(sim::MujocoBody& body, PredictiveActionSelector& pas, const FeaturePredictor& trfp,
                const learning::pas::JointNormaliser& norm, const sim::ScriptedPerson& script,
                const Eigen::Vector3d& cup_home, PasHeadResults& out)
      : body_(body),
        pas_(pas),
        trfp_(trfp),
        norm_(norm),
        script_(script),
        cup_home_(cup_home),
        out_(out),
        lead_(out.settings.lead) {}

  // The cycle at `t` s: the person moves the cup, the robot looks, the PAS moves the head.
  void cycle(double t);

 private:
  // The cup feature to act on: where its own motion puts the cup seen (learning/pas/
  // motion_lead.h), else the TRFP's prediction from the last sightings.
  Eigen::Vector2d feature_to_act_on(const std::optional<Eigen::VectorXd>& seen, double t);
  // The measures of the cycle, before the head moves.
  void score(TrackingStep& step, double t);

  sim::MujocoBody& body_;
  PredictiveActionSelector& pas_;
  const FeaturePredictor& trfp_;
  const learning::pas::JointNormaliser& norm_;
  const sim::ScriptedPerson& script_;
  Eigen::Vector3d cup_home_;
  PasHeadResults& out_;
  learning::pas::MotionLead lead_;
  learning::mtrnn::Sequence history_;  // the last sightings, oldest first
  int hidden_steps_ = 0;
  double rest_since_ = -1.0;    // when the cup came to rest; -1 while it moves
  double hidden_until_ = -1.0;  // when the cup was last seen again after hiding
  bool waiting_reacquire_ = false;
  bool reappeared_now_ = false;  // this cycle sees the cup again after it was hidden
  bool coasting_ = false;  // this cycle's hidden cup is the coasting estimate
};

void TrackingPhase::cycle(double t) {
  const std::string head = names::kHead;
  const double tracking_seconds = out_.tracking_seconds;
  TrackingStep step;
  step.t = t;
  step.evading = t >= tracking_seconds;
  if (step.evading) pas_.set_alteration(+1.0, +1.0);
  const double ts = step.evading ? tracking_seconds : t;  // the cup rests during evading
  script_.apply(body_, names::kCupBody, step.evading ? script_.total_duration() : t);
  if (step.evading) {
    // While evading, the person brings the cup back toward where the robot looks.
    body_.world().set_mocap_position(names::kCupBody, cup_home_);
  }
  const bool moving =
      (script_.position_at(ts) - script_.position_at(std::max(0.0, ts - kDt))).norm() > 1e-6;
  rest_since_ = moving ? -1.0 : (rest_since_ < 0 ? t : rest_since_);
  step.resting = !moving;
  const auto seen = observe_cup(body_);
  step.seen = seen.has_value();
  const Eigen::Vector2d v_f = feature_to_act_on(seen, t);
  step.observed_error = seen ? (*seen - kGoal).norm() : NAN;
  score(step, t);
  const Eigen::VectorXd q = body_.joint_positions(head);
  step.head_0 = q[0];
  step.head_1 = body_.joint_group(head).size() > 1 ? q[1] : NAN;
  out_.steps.push_back(step);

  const auto decision = pas_.select(kGoal, v_f, norm_.normalise(q));
  if (seen) {
    lead_.predicted(*seen, v_f, decision.v_f_predicted);
  } else if (coasting_) {
    lead_.predicted(v_f, v_f, decision.v_f_predicted);
  } else {
    lead_.lost();
  }
  body_.command_positions(head, norm_.joints(decision.p_out));
  body_.advance(kDt);
}

Eigen::Vector2d TrackingPhase::feature_to_act_on(const std::optional<Eigen::VectorXd>& seen,
                                                 double t) {
  if (seen) {
    history_.push_back(*seen);
    if (history_.size() > 10) history_.erase(history_.begin());
    reappeared_now_ = hidden_steps_ > 0;
    if (hidden_steps_ > 0) {
      waiting_reacquire_ = true;
      hidden_until_ = t;
    }
    hidden_steps_ = 0;
    return lead_.lead(*seen);
  }
  ++hidden_steps_;
  reappeared_now_ = false;
  Eigen::VectorXd estimate;
  coasting_ = out_.settings.hidden_estimate == "coast" && lead_.coast(estimate);
  if (coasting_) return estimate;
  if (history_.size() >= 2) return trfp_.predict(history_, hidden_steps_).back();
  return kGoal;  // nothing to go on: hold still
}

void TrackingPhase::score(TrackingStep& step, double t) {
  const auto truth = true_feature(body_);
  step.true_error = truth ? (*truth - kGoal).norm() : NAN;
  step.hidden_behind_occluder =
      !step.seen && truth && (truth->array() >= 0).all() && (truth->array() <= 1).all();
  if (!step.evading) {
    if (rest_since_ >= 0 && t - rest_since_ >= out_.settings.settle_seconds && step.seen) {
      out_.residual_errors.push_back(step.true_error);
    }
    if (step.hidden_behind_occluder) out_.occluded_errors.push_back(step.true_error);
    if (reappeared_now_ && truth) out_.reappearance_errors.push_back(step.true_error);
    if (step.hidden_behind_occluder && hidden_steps_ == 1 && !out_.steps.empty()) {
      out_.onset_errors.push_back(out_.steps.back().true_error);  // the cycle before
    }
    if (waiting_reacquire_ && step.seen && step.observed_error < 0.05) {
      out_.reacquire_seconds.push_back(t - hidden_until_);
      waiting_reacquire_ = false;
    }
  } else if (t - out_.tracking_seconds > 1.0 && truth) {
    out_.evading_min_distance = std::min(out_.evading_min_distance, step.true_error);
  }
}

}  // namespace

bool PasHeadExperiment::run(const RunContext& ctx, Results& results) const {
  auto& out = results_as<PasHeadResults>(results);
  const PasHeadSettings& settings = out.settings;
  std::mt19937_64 rng(static_cast<std::uint64_t>(settings.seed));
  auto body = sim::make_nao_platform(settings.robot);
  const SimTimeKeeper time(out.sim_seconds, *body);
  const std::string head = names::kHead;
  const Eigen::Vector3d cup_home = set_scene(*body);
  const Eigen::VectorXd home = body->joint_positions(head);

  // 1. Constrained exploration and the SMP (each polls the stop request as it goes).
  const auto exploration = learning::pas::explore_constrained(
      *body, head, home, [&] { return observe_cup(*body); },
      stoppable(settings.exploration, ctx.stop_requested));
  if (exploration.stopped) return false;
  // Table I, SMP head: N_IO = 2 + N, 5, 5; tau 7, 20, 20.
  const auto smp_cfg = nao_world::table_one_network(2 + body->joint_group(head).size(), 5, 5);
  const auto train_start = std::chrono::steady_clock::now();
  PredictiveActionSelector pas(exploration, smp_cfg,
                               stoppable(settings.smp, ctx.stop_requested), rng,
                               settings.pas);
  if (pas.training().stopped) return false;
  out.smp = nao_world::smp_record(exploration, pas, train_start);
  body::move_joints(*body, head, home);

  // 2. The TRFP learns how the cup moves, from passes watched with the head at rest.
  const auto trajectories =
      watch_cup_passes(*body, cup_home, settings.trfp_trajectories, rng, ctx.stop_requested);
  if (ctx.stop_requested.was_requested()) return false;
  learning::mtrnn::MtrnnConfig trfp_cfg = smp_cfg;  // Table I, TRFP head: 2, 5, 5; tau 7, 20, 20
  trfp_cfg.io = 2;
  const FeaturePredictor trfp(trajectories, trfp_cfg,
                              stoppable(settings.trfp_training(), ctx.stop_requested),
                              rng);
  if (trfp.training().stopped) return false;
  out.trfp_trajectories = static_cast<int>(trajectories.size());
  out.trfp_final_loss = trfp.training().loss_per_epoch.back();

  // 3 and 4. Tracking while the person moves the cup, then evading.
  Eigen::Vector3d occluder;
  const sim::ScriptedPerson script = person_script(*body, cup_home, rng, occluder);
  out.tracking_seconds = std::min(settings.tracking_seconds, script.total_duration());
  const double total_seconds = out.tracking_seconds + settings.evading_seconds;
  core::Progress progress("pas-head", static_cast<int>(total_seconds / kDt), ctx.show_progress);
  TrackingPhase tracking(*body, pas, trfp, exploration.normaliser, script, cup_home, out);
  body->world().set_mocap_position(names::kOccluderBody, occluder);
  int step = 0;
  for (double t = 0.0; t < total_seconds && !ctx.stop_requested; t += kDt, ++step) {
    tracking.cycle(t);
    progress.update(step, fmt::format("t {:.1f}s error {:.3f}", t, out.steps.back().true_error));
  }
  const bool finished = !ctx.stop_requested;
  progress.finish(finished ? "done" : "stopped");
  return finished;
}

}  // namespace ontogeny::experiments
