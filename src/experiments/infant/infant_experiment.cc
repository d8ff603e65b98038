#include "experiments/infant/infant_experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <random>

#include "core/progress.h"
#include "core/rng_state.h"
#include "core/stage_controller.h"
#include "experiments/grasping/icub_hand.h"
#include "experiments/icub_toys.h"
#include "experiments/infant/experimenter.h"
#include "experiments/infant/infant_results.h"
#include "experiments/infant/saccade_phase.h"
#include "experiments/reaching/reaching_session.h"
#include "learning/reaching/reflexes.h"
#include "perception/developing_vision.h"
#include "perception/feature_detectors.h"
#include "sim/icub_platform.h"

namespace ontogeny::experiments {

namespace n = sim::icub_names;
namespace po = learning::proto_objects;
namespace rec = learning::recognition;
using infant::InfantResults;
using infant::InfantSettings;
using infant::Phase;
using reaching::to_torso;
using reaching::to_world;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr const char* kCheckpointVersion = "infant-checkpoint-2";  // 2: the saccade maps
constexpr std::uint64_t kWorldStream = 0x9e3779b97f4a7c15ULL;  // the experimenter's own RNG

// Calls `frame` every `period` control periods of the body it watches.
class FrameTap final : public sim::ControlObserver {
 public:
  FrameTap(int period, std::function<void()> frame) : period_(period), frame_(std::move(frame)) {}
  void after_control_period(sim::MujocoBody&) override {
    if (++count_ % period_ == 0) frame_();
  }

 private:
  int period_;
  int count_ = 0;
  std::function<void()> frame_;
};

// One stage's world: a fresh body at its home pose, the eyes that look with it, and the left eye
// of the proto-objects (its own detectors, whose motion is measured between its own frames).
struct StageWorld {
  explicit StageWorld(std::unique_ptr<sim::MujocoBody> b)
      : body(std::move(b)),
        vision(perception::VisionTable::infant(), body->camera_intrinsics(n::kLeftCamera),
               reaching::infant_vision_options()),
        home_left(body->joint_positions(n::kLeftArm)),
        home_right(body->joint_positions(n::kRightArm)) {}
  std::unique_ptr<sim::MujocoBody> body;
  std::unique_ptr<reaching::IcubEyes> eyes;
  perception::DevelopingVision vision;
  perception::FeatureDetectors detectors;
  Eigen::VectorXd home_left, home_right;
};

class Study {
 public:
  Study(const RunContext& ctx, InfantResults& out, std::vector<sim::ObjectModel> toys)
      : ctx_(ctx),
        out_(out),
        s_(out.settings),
        toys_(std::move(toys)),
        params_(reaching::icub_platform(s_.arms, toys_)),
        lcas_(core::paper000_stages()),
        rng_(static_cast<std::uint64_t>(s_.arms.seed)),
        world_rng_(static_cast<std::uint64_t>(s_.arms.seed) ^ kWorldStream),
        session_(s_.arms, params_, toys_, lcas_, rng_,
                 {out_.movements, out_.reaching_rows, out_.target}),
        maps_(s_.features),
        builder_(s_.po),
        postures_(8, s_.postures),
        saccades_(static_cast<std::uint64_t>(s_.arms.seed), s_.saccade_targets) {
    for (const auto& t : toys_) out_.toys.push_back(t.name);
    toy_at_.assign(toys_.size(), Eigen::Vector3d::Zero());
    shown_.assign(toys_.size(), false);
  }

  bool run() {
    int first = s_.arms.first_stage;
    while (lcas_.stage() < first) lcas_.force_advance("study.first_stage", 0.0, 0);
    if (ctx_.resume) {
      if (const int done = restore_checkpoint(); done > 0) first = done + 1;
    }
    const int last = s_.arms.last_stage;
    core::Progress progress("infant", last, ctx_.show_progress);
    for (int stage = first; stage <= last; ++stage) {
      if (!run_stage(stage)) return false;
      progress.update(stage, fmt::format("stage {}", stage));
      if (stage < last) advance(stage);
      out_.memory = learned_state();
      write_checkpoint(stage);
    }
    progress.finish("done");
    return true;
  }

 private:
  // --- the stage --------------------------------------------------------------------------------
  bool run_stage(int stage) {
    const int vision = lcas_.constraints().vision_stage;
    infant::StageRecord record;
    record.stage = stage;
    if (s_.saccade_phase && !saccade_phase(stage, record)) return false;
    world_ = make_world(vision);
    const SimTimeKeeper time(out_.sim_seconds, *world_->body);
    record_ = &record;
    stage_ = stage;
    bool whole = hand_regard(record);
    for (int t = 0; whole && t < static_cast<int>(toys_.size()); ++t) whole = object_session(t);
    if (whole) whole = tests();
    learning_ = false;
    const auto& arms = session_.arms();
    record.k_left = arms[0].reach.k_pop(), record.k_right = arms[1].reach.k_pop();
    record.v_left = arms[0].gaze.v_pop(), record.v_right = arms[1].gaze.v_pop();
    record.seconds = world_->body->time();
    record_ = nullptr;
    study_time_ += world_->body->time();
    if (whole) out_.stages.push_back(record);
    return whole;
  }

  // Spec §4.14 step 1, in its own world; false when stopped.
  bool saccade_phase(int stage, infant::StageRecord& record) {
    const infant::SaccadePhaseResult r =
        saccades_.run(stage, lcas_.constraints(), ctx_.stop_requested.as_callback());
    if (ctx_.stop_requested) return false;
    out_.sim_seconds += r.sim_seconds;
    record.saccade_fixations = r.fixations;
    record.saccade_saturated = r.saturated ? 1 : 0;
    record.saccade_targets = r.targets;
    record.saccade_within_two = r.fixated_within_two;
    return true;
  }

  std::unique_ptr<StageWorld> make_world(int vision) {
    auto w = std::make_unique<StageWorld>(sim::make_icub_platform(params_));
    if (s_.arms.platform_toys == "away") clear_platform_toys(*w->body);
    w->eyes =
        std::make_unique<reaching::IcubEyes>(*w->body, perception::FeatureOptions{}, s_.arms.eyes);
    w->eyes->set_stage(vision);
    if (out_.keep_views) w->eyes->keep_views(&out_.views);
    vision_stage_ = vision;
    const int period =
        std::max(1, static_cast<int>(std::lround(s_.frame_period_s / w->body->control_period())));
    w->body->add_observer(std::make_unique<FrameTap>(period, [this] { frame(); }));
    session_.attach(*w->body, *w->eyes);
    // A stage starts afresh: nothing on the retina, no request or trigger pending.
    builder_.invalid_frame();
    last_head_.reset();
    wanted_.clear();
    last_trigger_.clear();
    last_request_ = -std::numeric_limits<double>::infinity();
    return w;
  }

  // LCAS lifts to the next stage and says why (Table III's protocol, or saturation).
  void advance(int stage) {
    const std::string reason = session_.stage_end_reason();
    lcas_.force_advance(reason, study_time_, 0);
    out_.transitions.push_back(
        {{"from", stage}, {"to", stage + 1}, {"time", study_time_}, {"reason", reason}});
  }

  // --- 1. hand regard ---------------------------------------------------------------------------
  bool hand_regard(infant::StageRecord& record) {
    phase_ = Phase::kHandRegard;
    session_toy_ = -1;
    learning_ = true;
    const std::optional<double> seconds = session_.hand_regard_phase(stage_, ctx_.stop_requested);
    if (!seconds) return false;
    record.hand_regard_s = *seconds;
    rest_arms();
    return true;
  }

  // Both arms back to their home pose and the hands open: "the arms rest at home otherwise".
  void rest_arms() {
    sim::MujocoBody& body = *world_->body;
    for (const bool left : {true, false}) {
      const auto& hand = body.joint_group(left ? n::kLeftHand : n::kRightHand);
      body.command_positions(left ? n::kLeftHand : n::kRightHand, hand.lower);
    }
    learning::reaching::minimum_jerk_move(body, n::kLeftArm, world_->home_left, 1.0);
    learning::reaching::minimum_jerk_move(body, n::kRightArm, world_->home_right, 1.0);
  }

  // --- proto-object frames ----------------------------------------------------------------------
  // One frame of the left eye while learning: valid when the head has been still since the last.
  void frame() {
    if (!learning_ || record_ == nullptr) return;
    sim::MujocoBody& body = *world_->body;
    Eigen::VectorXd head(6);
    head << body.joint_positions(n::kNeck), body.joint_positions(n::kEyes);
    const bool valid =
        last_head_ && (head - *last_head_).cwiseAbs().maxCoeff() <= s_.still_deg * kDeg;
    last_head_ = head;
    ++record_->learning_frames;
    if (phase_ == Phase::kHandRegard && hand_in_view()) ++record_->hand_in_view_frames;
    const perception::DevelopedImage image =
        world_->vision.apply(vision_stage_, body.capture_rgb(n::kLeftCamera));
    if (out_.keep_views) out_.views[n::kLeftCamera] = image.image;
    if (!valid) {
      world_->detectors.reset();
      world_->detectors.detect(image);  // the next frame's motion is measured from this one
      builder_.invalid_frame();
      return;
    }
    ++record_->valid_frames;
    const perception::Features features = world_->detectors.detect(image);
    const auto detections = maps_.learn_all(
        po::to_observations(features, image.image.width, image.image.height, s_.features));
    po::LearnContext context;
    context.stage = stage_;
    context.session =
        phase_ == Phase::kHandRegard ? po::Session::kHandRegard : po::Session::kObject;
    context.time_s = now();
    const auto predicted = predicted_hand_gazes();
    const learning::reaching::Gaze fixation = world_->eyes->gaze();
    const body::CameraIntrinsics camera = body.camera_intrinsics(n::kLeftCamera);
    context.hand_at = [&](const Eigen::Vector2d& px) {
      return rec::is_hand(rec::gaze_of_pixel(fixation, px, camera), predicted, s_.hand);
    };
    note_outcomes(builder_.learn(detections, context));
  }

  // What the frame's graphs did: PO events, Fig. 7's and Fig. 10's counts, reach candidates.
  void note_outcomes(const po::FrameResult& r) {
    bool hand_recognised = false;
    for (std::size_t i = 0; i < r.outcomes.size(); ++i) {
      const po::GraphOutcome& o = r.outcomes[i];
      if (o.po < 0 || !(o.created || o.triggered || o.grown)) continue;  // grown: seen too
      const po::ObservedGraph& g = r.graphs[i];
      const std::string label = truth_label(g.centroid_px);
      if (o.created) builder_.memory().set_label(o.po, label);
      const po::ProtoObject& p = builder_.memory().at(o.po);
      infant::PoEvent e;
      e.stage = stage_, e.phase = static_cast<int>(phase_), e.time_s = now();
      e.session_toy = session_toy_, e.po = o.po, e.created = o.created;
      e.features = static_cast<int>(g.features.size());
      e.label = label, e.hand_associated = p.hand_associated();
      out_.po_events.push_back(e);
      record_->features_sum += e.features;
      ++record_->features_graphs;
      hand_recognised |= label == "hand" && p.hand_associated();
      if (phase_ == Phase::kObjects && !p.hand_associated()) wanted_.push_back(o.po);
    }
    if (hand_recognised && phase_ == Phase::kHandRegard) ++record_->hand_recognised_frames;
  }

  // Where each arm's hand is expected to be seen now (proprioception and the V links).
  std::vector<std::optional<learning::reaching::Gaze>> predicted_hand_gazes() const {
    std::vector<std::optional<learning::reaching::Gaze>> out;
    for (const reaching::Arm& a : session_.arms()) {
      out.push_back(rec::predicted_hand_gaze(a.gaze, a.reach.hand(*world_->body), s_.hand));
    }
    return out;
  }

  // Scoring only: what a graph centred at `px` is: the nearest projected hand or toy centre
  // within label_px, else the background.
  std::string truth_label(const Eigen::Vector2d& px) const {
    const sim::WorldProbe& w = world_->body->world();
    std::string best = "background";
    double nearest = s_.label_px;
    auto consider = [&](const Eigen::Vector3d& p_W, const std::string& name) {
      const auto q = w.project_to_pixels(n::kLeftCamera, p_W);
      if (q && (*q - px).norm() <= nearest) nearest = (*q - px).norm(), best = name;
    };
    consider(w.site_position(n::kLeftHandSite), "hand");
    consider(w.site_position(n::kRightHandSite), "hand");
    for (std::size_t t = 0; t < toys_.size(); ++t) {
      if (shown_[t]) consider(to_world(toy_at_[t]), toys_[t].name);
    }
    return best;
  }

  // Ground truth for Fig. 7: a hand's centre inside the left eye's developed field.
  bool hand_in_view() const {
    const sim::WorldProbe& w = world_->body->world();
    const body::CameraIntrinsics c = world_->body->camera_intrinsics(n::kLeftCamera);
    const double r = world_->eyes->field_radius_px();
    for (const char* site : {n::kLeftHandSite, n::kRightHandSite}) {
      const auto q = w.project_to_pixels(n::kLeftCamera, w.site_position(site));
      if (q && (*q - Eigen::Vector2d(c.cx, c.cy)).norm() <= r && q->x() >= 0 && q->y() >= 0 &&
          q->x() < c.width && q->y() < c.height) {
        return true;
      }
    }
    return false;
  }

  double now() const { return study_time_ + world_->body->time(); }

  // --- 2. object sessions -----------------------------------------------------------------------
  bool object_session(int t) {
    phase_ = Phase::kObjects;
    session_toy_ = t;
    sim::MujocoBody& body = *world_->body;
    const auto& arms = session_.arms();
    infant::ToyPose pose;
    pose.centre = to_world(waypoint(arms[world_side()], true));
    show(t, pose);
    learning_ = false;
    session_.look_at_toy(arms[world_side()]);  // she shows it; the infant looks
    learning_ = true;
    wanted_.clear();
    const double end = body.time() + s_.object_s;
    while (body.time() < end) {
      const bool reachable = uniform01() < s_.experimenter.reach_share;
      const infant::Leg leg(pose, to_world(waypoint(arms[world_side()], reachable)),
                            s_.experimenter, world_rng_);
      for (double t0 = body.time(); body.time() - t0 < leg.seconds() && body.time() < end;) {
        if (ctx_.stop_requested) return false;
        pose = leg.at(body.time() - t0);
        show(t, pose);
        body.advance(body.control_period());
        if (maybe_request(t)) break;  // she held it still for the reach; a new leg from here
      }
    }
    learning_ = false;
    park(t);
    return true;
  }

  // Which arm the experimenter holds the toy for: a fair coin, her own.
  std::size_t world_side() {
    return static_cast<std::size_t>(std::uniform_int_distribution<int>(0, 1)(world_rng_));
  }

  // The first wanted proto-object that may be reached for now becomes a reach request.
  bool maybe_request(int t) {
    std::vector<int> wanted;
    wanted.swap(wanted_);
    for (const int p : wanted) {
      const double when = now();
      const auto last = last_trigger_.find(p);
      const bool fresh = last == last_trigger_.end() || when - last->second >= s_.retrigger_s;
      last_trigger_[p] = when;
      if (!fresh || postures_.habituated(p) || when - last_request_ < s_.request_refractory_s) {
        continue;
      }
      last_request_ = when;
      reach_request(t, p, Phase::kObjects);
      last_request_ = now();
      return true;
    }
    return false;
  }

  // A reach request for toy `t` (where the experimenter holds it) on behalf of PO `p`: the arm on
  // the side the eyes look to; a visually elicited reach sets off Alg. 2 (grasp.after).
  infant::StudyRequest reach_request(int t, int p, Phase phase) {
    const bool was_learning = learning_;
    reaching::Arm& arm = session_.arms()[world_->eyes->gaze().yaw_deg >= 0.0 ? 0 : 1];
    infant::StudyRequest q;
    q.phase = static_cast<int>(phase);
    q.po = p;
    q.reach = session_.request_at(stage_, t, arm, toy_at_[static_cast<std::size_t>(t)]);
    q.closure_percent = std::nan("");
    if (s_.grasps_after(q.reach.carried_out, session_.feels_touch(arm))) {
      learning_ = false;  // the grasp's frames would show a hand closing on the toy
      const auto hand = grasping::icub_hand_layout(!arm.left);
      const auto g = learning::grasping::power_grasp(*world_->body, hand, s_.grasp,
                                                     ctx_.stop_requested.as_callback());
      q.grasped = true;
      q.held = g.object_held;
      q.closure_percent = g.closure_percent;
      if (g.object_held && p >= 0 && phase != Phase::kTests) postures_.add(p, g);
      out_.grasps.push_back(
          {stage_, static_cast<int>(phase), t, p, g.object_held, g.closure_percent});
    }
    rest_arms();
    learning_ = was_learning;
    if (phase != Phase::kTests) out_.requests.push_back(q);
    return q;
  }

  void show(int t, const infant::ToyPose& pose) {
    const sim::ObjectModel& toy = toys_[static_cast<std::size_t>(t)];
    const Eigen::Vector3d centre_T = 0.5 * (toy.bounds_lo + toy.bounds_hi);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = pose.turn.toRotationMatrix();
    X.translation() = pose.centre - X.linear() * centre_T;
    world_->body->world().set_mocap_pose(toy.name, X);
    toy_at_[static_cast<std::size_t>(t)] = to_torso(pose.centre);
    shown_[static_cast<std::size_t>(t)] = true;
  }

  void park(int t) {
    park_toy(*world_->body, toys_, t);
    shown_[static_cast<std::size_t>(t)] = false;
  }

  // --- 3. recognition trials --------------------------------------------------------------------
  bool tests() {
    phase_ = Phase::kTests;
    learning_ = false;
    for (int i = 0; i < s_.trials_per_object; ++i) {
      for (int t = 0; t < static_cast<int>(toys_.size()); ++t) {
        if (ctx_.stop_requested) return false;
        trial(t, i);
      }
    }
    return true;
  }

  // One trial: the toy held still near a hand (trials 1, 3, 5) or far, looked at, recognised.
  void trial(int t, int i) {
    infant::TrialRecord r;
    r.stage = stage_, r.toy = t, r.trial = i + 1;
    r.close = i % 2 == 0;
    r.certainty = r.closure_percent = std::nan("");
    r.how = "none";
    const std::size_t side = world_side();
    infant::ToyPose pose;
    pose.turn = infant::random_turn(world_rng_);
    pose.centre = to_world(r.close ? close_place(session_.arms()[side]) : far_place());
    r.hand_distance_m = std::min(
        (pose.centre - world_->body->world().site_position(n::kLeftGraspSite)).norm(),
        (pose.centre - world_->body->world().site_position(n::kRightGraspSite)).norm());
    show(t, pose);
    world_->body->advance(world_->body->control_period());
    const reaching::Look look = session_.look_at_toy(session_.arms()[side]);
    r.fixated = look.fixated;
    const std::optional<po::ObservedGraph> graph = seen_graph(r);
    std::optional<rec::VisualGuess> guess;
    if (graph) {
      const auto candidates =
          rec::recognition_candidates(builder_.memory(), graph->features, false);
      r.candidates = static_cast<int>(candidates.size());
      guess = rec::visual_guess(candidates, s_.recognition);
    }
    if (guess) answer(t, *guess, r);
    r.success = r.answer >= 0 && r.answer_label == toys_[static_cast<std::size_t>(t)].name;
    out_.trials.push_back(r);
    park(t);
  }

  // The observed graph nearest the left image's centre after the microsaccades, if any.
  std::optional<po::ObservedGraph> seen_graph(infant::TrialRecord& r) {
    sim::MujocoBody& body = *world_->body;
    world_->detectors.reset();
    const perception::DevelopedImage image =
        world_->vision.apply(vision_stage_, body.capture_rgb(n::kLeftCamera));
    const perception::Features features = world_->detectors.detect(image);
    const auto detections = maps_.recognise_all(
        po::to_observations(features, image.image.width, image.image.height, s_.features));
    r.features_seen = static_cast<int>(features.motion.size() + features.bright.size() +
                                       features.colour.size() + features.edges.size());
    r.features_known = static_cast<int>(detections.size());
    r.strongest_pair = strongest_pair(detections);
    const auto graphs = builder_.observe_still(detections, rng_);
    r.graphs = static_cast<int>(graphs.size());
    const body::CameraIntrinsics c = body.camera_intrinsics(n::kLeftCamera);
    const Eigen::Vector2d centre(c.cx, c.cy);
    std::optional<po::ObservedGraph> best;
    for (const auto& g : graphs) {
      if (!best || (g.centroid_px - centre).norm() < (best->centroid_px - centre).norm()) best = g;
    }
    return best;
  }

  // The largest S^p among pairs of two different features of `detections` (0 for none).
  double strongest_pair(const std::vector<po::DetectedFeature>& detections) const {
    double best = 0.0;
    for (std::size_t i = 0; i < detections.size(); ++i) {
      for (std::size_t j = i + 1; j < detections.size(); ++j) {
        if (detections[i].feature == detections[j].feature) continue;
        best = std::max(best, builder_.pair_memory().strength(
                                  po::pair_key(detections[i].feature, detections[j].feature)));
      }
    }
    return best;
  }

  // Eq. 5's guess, and under ambiguity a reach and grasp to resolve it (Alg. 3).
  void answer(int t, const rec::VisualGuess& guess, infant::TrialRecord& r) {
    r.guess = guess.po;
    r.runner_up = guess.runner_up;
    if (guess.runner_up >= 0) r.runner_up_label = builder_.memory().at(guess.runner_up).label;
    r.ambiguous = guess.ambiguous;
    r.certainty = guess.certainty;
    rec::Recognition answer = rec::recognise_by_sight(guess);
    if (guess.ambiguous) {
      const infant::StudyRequest q = reach_request(t, -1, Phase::kTests);
      r.reached = q.reach.carried_out;
      r.held = q.held;
      if (q.held) {
        r.closure_percent = q.closure_percent;
        answer = rec::recognise_with_grasp(guess, q.closure_percent, postures_, builder_.memory(),
                                           s_.recognition);
      }
    }
    r.answer = answer.po;
    r.answer_label = builder_.memory().at(answer.po).label;
    r.how = rec::resolution_name(answer.how);
  }

  double uniform01() { return std::uniform_real_distribution<double>(0.0, 1.0)(world_rng_); }

  // A point the experimenter might hold a toy at: off the left eye's line of sight by up to
  // `spread` (a tangent) along each of the eye's other axes, depth_lo..depth_hi m out (world).
  Eigen::Vector3d near_line_of_sight(const Eigen::Isometry3d& eye, double spread, double depth_lo,
                                     double depth_hi) {
    std::uniform_real_distribution<double> off(-spread, spread), depth(depth_lo, depth_hi);
    const double up = off(world_rng_);  // drawn before `across`, as the studies so far drew them
    const double across = off(world_rng_);
    const Eigen::Vector3d dir =
        (eye.linear().col(0) + across * eye.linear().col(1) + up * eye.linear().col(2))
            .normalized();
    return eye.translation() + depth(world_rng_) * dir;
  }

  // The experimenter's places lie within this of the left image's centre, px (spec §4.13).
  double placement_radius_px() const {
    const infant::ExperimenterOptions& o = s_.experimenter;
    return o.field_share * std::min(world_->eyes->field_radius_px(), o.max_px);
  }

  // Where the experimenter takes the toy next (spec §4.13): in the left eye's developed field as
  // the eyes are now, at a depth she picks, clear of both hands, and with `reachable` where
  // `arm` can reach; the best of 300 tries (the nearest the image's centre) if none is all that.
  Eigen::Vector3d waypoint(const reaching::Arm& arm, bool reachable) {
    sim::MujocoBody& body = *world_->body;
    const infant::ExperimenterOptions& o = s_.experimenter;
    const Eigen::Isometry3d eye = body.frame_pose(n::kLeftEyeSite);
    const body::CameraIntrinsics c = body.camera_intrinsics(n::kLeftCamera);
    const double radius = placement_radius_px();
    const Eigen::Vector3d hands[2] = {body.world().site_position(n::kLeftHandSite),
                                      body.world().site_position(n::kRightHandSite)};
    Eigen::Vector3d best = eye.translation() + 0.3 * eye.linear().col(0);
    double best_px = std::numeric_limits<double>::infinity();
    for (int tries = 0; tries < 300; ++tries) {
      const Eigen::Vector3d p = near_line_of_sight(eye, 0.5, o.depth_min_m, o.depth_max_m);
      const auto px = body.world().project_to_pixels(n::kLeftCamera, p);
      if (!px) continue;
      const double from_centre = (*px - Eigen::Vector2d(c.cx, c.cy)).norm();
      const bool clear = (p - hands[0]).norm() >= o.hand_clearance_m &&
                         (p - hands[1]).norm() >= o.hand_clearance_m;
      const bool ok = clear && (!reachable || session_.in_target_box(arm, to_torso(p)));
      if (ok && from_centre <= radius) return to_torso(p);
      if (ok && from_centre < best_px) best_px = from_centre, best = p;
    }
    return to_torso(best);
  }

  // A close test place: with experimenter.close_to = hand (spec §4.13) the toy's centre
  // close_min_m..close_max_m from the grasp point of `arm`'s resting hand, where that arm can
  // reach, clear of the other hand, in the developed field (the nearest the image's centre of
  // 300 tries if none is in it); an in-reach waypoint where no try qualifies, or with "reach".
  Eigen::Vector3d close_place(const reaching::Arm& arm) {
    const infant::ExperimenterOptions& o = s_.experimenter;
    if (o.close_to == "reach") return waypoint(arm, true);
    sim::MujocoBody& body = *world_->body;
    const body::CameraIntrinsics c = body.camera_intrinsics(n::kLeftCamera);
    const double radius = placement_radius_px();
    const Eigen::Vector3d grasp =
        body.world().site_position(arm.left ? n::kLeftGraspSite : n::kRightGraspSite);
    const Eigen::Vector3d other =
        body.world().site_position(arm.left ? n::kRightHandSite : n::kLeftHandSite);
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> distance(o.close_min_m, o.close_max_m);
    std::optional<Eigen::Vector3d> best;
    double best_px = std::numeric_limits<double>::infinity();
    for (int tries = 0; tries < 300; ++tries) {
      const double x = normal(world_rng_), y = normal(world_rng_), z = normal(world_rng_);
      const Eigen::Vector3d p =
          grasp + distance(world_rng_) * Eigen::Vector3d(x, y, z).normalized();
      const auto px = body.world().project_to_pixels(n::kLeftCamera, p);
      if (!px || !session_.in_target_box(arm, to_torso(p))) continue;
      if ((p - other).norm() < o.hand_clearance_m) continue;
      const double from_centre = (*px - Eigen::Vector2d(c.cx, c.cy)).norm();
      if (from_centre <= radius) return to_torso(p);
      if (from_centre < best_px) best_px = from_centre, best = p;
    }
    return best ? to_torso(*best) : waypoint(arm, true);
  }

  // A test place far from both hands, in view: along the left eye's line of sight, turned a
  // little, 0.35-0.55 m out (the best of 200 tries if none is both in view and far enough).
  Eigen::Vector3d far_place() {
    sim::MujocoBody& body = *world_->body;
    const Eigen::Isometry3d eye = body.frame_pose(n::kLeftEyeSite);
    const Eigen::Vector3d hands[2] = {to_torso(body.world().site_position(n::kLeftHandSite)),
                                      to_torso(body.world().site_position(n::kRightHandSite))};
    Eigen::Vector3d best = to_torso(eye.translation() + 0.45 * eye.linear().col(0));
    double best_gap = -1.0;
    for (int tries = 0; tries < 200; ++tries) {
      const Eigen::Vector3d k = to_torso(near_line_of_sight(eye, 0.25, 0.35, 0.55));
      const double gap = std::min((k - hands[0]).norm(), (k - hands[1]).norm());
      if (!session_.in_view(k)) continue;
      if (gap >= s_.experimenter.far_m) return k;
      if (gap > best_gap) best_gap = gap, best = k;
    }
    return best;
  }

  // --- checkpoints ------------------------------------------------------------------------------
  nlohmann::json learned_state() const {
    return {{"arms", session_.state_json()},
            {"feature_maps", maps_.state_json()},
            {"proto_objects", builder_.state_json()},
            {"postures", postures_.to_json()},
            {"saccades", saccades_.maps()}};
  }

  void write_checkpoint(int stage) const {
    if (ctx_.folder == nullptr) return;  // a bare protocol (tests) keeps no checkpoints
    nlohmann::json j;
    j["version"] = kCheckpointVersion;
    j["stage"] = stage;
    j["study_time"] = study_time_;
    j["sim_seconds"] = out_.sim_seconds;
    j["rng"] = core::rng_state(rng_);
    j["world_rng"] = core::rng_state(world_rng_);
    j["learned"] = out_.memory;
    j["results"] = out_.to_json();
    const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(j);
    ctx_.folder->write_text(kCheckpointFile, std::string(bytes.begin(), bytes.end()));
  }

  // The stage the checkpoint completed (0 with none: the study starts from the beginning).
  int restore_checkpoint() {
    if (ctx_.folder == nullptr) return 0;
    std::ifstream in(ctx_.folder->file(kCheckpointFile), std::ios::binary);
    if (!in) return 0;
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    const nlohmann::json j = nlohmann::json::from_cbor(bytes);
    if (j.value("version", "") != kCheckpointVersion) {
      throw std::runtime_error(fmt::format("{} is not an infant checkpoint of this version ({})",
                                           ctx_.folder->file(kCheckpointFile).string(),
                                           kCheckpointVersion));
    }
    study_time_ = j.at("study_time").get<double>();
    out_.sim_seconds = j.at("sim_seconds").get<double>();
    core::restore_rng(rng_, j.at("rng").get<std::string>());
    core::restore_rng(world_rng_, j.at("world_rng").get<std::string>());
    const nlohmann::json& learned = j.at("learned");
    session_.restore_state(learned.at("arms"));
    maps_.restore_state(learned.at("feature_maps"));
    builder_.restore_state(learned.at("proto_objects"));
    postures_ = rec::PostureMemory::from_json(learned.at("postures"));
    saccades_.restore(learned.at("saccades"));
    out_.restore(j.at("results"));
    out_.memory = learned;
    lcas_ = core::StageController(core::paper000_stages());
    while (lcas_.stage() < s_.arms.first_stage) lcas_.force_advance("study.first_stage", 0.0, 0);
    for (const nlohmann::json& t : out_.transitions) {
      lcas_.force_advance(t.at("reason").get<std::string>(), t.at("time").get<double>(), 0);
    }
    return j.at("stage").get<int>();
  }

  const RunContext& ctx_;
  InfantResults& out_;
  const InfantSettings& s_;
  std::vector<sim::ObjectModel> toys_;
  sim::IcubPlatformParams params_;
  core::StageController lcas_;
  std::mt19937_64 rng_;        // the learner's
  std::mt19937_64 world_rng_;  // the experimenter's
  reaching::ReachingSession session_;
  po::FeatureMaps maps_;
  po::ProtoObjectBuilder builder_;
  rec::PostureMemory postures_;
  infant::SaccadePhase saccades_;

  std::unique_ptr<StageWorld> world_;
  infant::StageRecord* record_ = nullptr;
  int stage_ = 1;
  int vision_stage_ = 1;
  double study_time_ = 0.0;  // body time of the stages before this one
  Phase phase_ = Phase::kHandRegard;
  int session_toy_ = -1;
  bool learning_ = false;
  std::optional<Eigen::VectorXd> last_head_;
  std::vector<int> wanted_;  // POs of this frame that might be reached for
  std::map<int, double> last_trigger_;
  double last_request_ = -std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector3d> toy_at_;  // where each toy's centre is (K), while shown
  std::vector<bool> shown_;
};

}  // namespace

core::ConfigSchema InfantExperiment::schema() const { return core::declare_keys<InfantSettings>(); }

void InfantExperiment::validate(const core::Config& c) const {
  const InfantSettings s = core::read_keys<InfantSettings>(c);
  core::require_valid(s.arms.robot, "robot.");
  core::require_valid(s.arms.reach, "reach.");
  core::require_valid(s.arms.gaze, "gaze.");
  core::require_valid(s.arms.reflexes, "reflexes.");
  core::require_valid(s.po, "po.");
  core::require_valid(s.recognition, "recognition.");
  core::require_valid(s.grasp, "grasp.");
  core::require_valid(s.features, "po.");
  core::require_valid(s.hand, "recognition.");
  core::require_valid(s.experimenter, "experimenter.");
  if (s.arms.first_stage > s.arms.last_stage) {
    throw core::ConfigError(fmt::format(
        "config keys 'study.first_stage' and 'study.last_stage': the first stage ({}) is after "
        "the last ({})",
        s.arms.first_stage, s.arms.last_stage));
  }
  const std::vector<sim::ObjectModel> toys = load_icub_toys(s.arms.objects_dir);
  require_model_builds([&] { sim::make_icub_platform(reaching::icub_platform(s.arms, toys)); });
}

std::unique_ptr<Results> InfantExperiment::make_results(const core::Config& c) const {
  return std::make_unique<InfantResults>(core::read_keys<InfantSettings>(c));
}

bool InfantExperiment::run(const RunContext& ctx, Results& results) const {
  auto& out = results_as<InfantResults>(results);
  Study study(ctx, out, load_icub_toys(out.settings.arms.objects_dir));
  return study.run();
}

}  // namespace ontogeny::experiments
