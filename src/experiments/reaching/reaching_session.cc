#include "experiments/reaching/reaching_session.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <variant>

#include "core/check.h"
#include "experiments/grasping/icub_hand.h"
#include "experiments/icub_toys.h"

namespace ontogeny::experiments::reaching {

namespace n = sim::icub_names;
using learning::reaching::MovementKind;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// An arm's kinematics to a point `hand_point` m from the wrist along the hand.
learning::reaching::ArmGeometry arm_geometry(const sim::IcubPlatformParams& p, bool left,
                                             double hand_point) {
  learning::reaching::ArmGeometry g;
  g.left = left;
  g.hand_offset = hand_point;
  g.upper_arm = p.upper_arm_length * p.arm_link_scale;
  g.forearm = p.forearm_length * p.arm_link_scale;
  return g;
}

int kind_index(MovementKind k) {
  return k == MovementKind::kReflex ? 0 : k == MovementKind::kElbowLocked ? 1 : 2;
}

// What every movement's row takes from its outcome.
void fill(MovementRecord& m, const learning::reaching::ReachMove& result) {
  m.steps = result.steps;
  m.new_k = result.new_k_field;
}

}  // namespace

sim::IcubPlatformParams icub_platform(const ReachingSettings& settings,
                                      std::vector<sim::ObjectModel> toys) {
  sim::IcubPlatformParams p = settings.robot;
  p.objects = std::move(toys);
  return p;
}

Eigen::Vector3d to_torso(const Eigen::Vector3d& p_W) {
  return p_W - Eigen::Vector3d(0.0, 0.0, sim::kIcubWaistHeight);
}

Eigen::Vector3d to_world(const Eigen::Vector3d& k) {
  return k + Eigen::Vector3d(0.0, 0.0, sim::kIcubWaistHeight);
}

ReachingSession::ReachingSession(const ReachingSettings& settings,
                                 const sim::IcubPlatformParams& platform,
                                 const std::vector<sim::ObjectModel>& toys,
                                 const core::StageController& lcas, std::mt19937_64& rng,
                                 SessionRecords records)
    : s_(settings), params_(platform), toys_(toys), lcas_(lcas), rng_(rng), out_(records) {
  for (const bool left : {true, false}) {
    const std::string group = left ? n::kLeftArm : n::kRightArm;
    arms_.push_back(
        Arm{left, group,
            learning::reaching::ReachLearner(
                learning::reaching::ArmKinematics(arm_geometry(params_, left, s_.hand_point)),
                group, s_.reach),
            learning::reaching::GazeReach(s_.gaze)});
  }
}

void ReachingSession::attach(sim::MujocoBody& body, IcubEyes& eyes) {
  body_ = &body;
  eyes_ = &eyes;
}

// Hand regard and reach requests each deal from their own deck, so that hand regard's shares
// hold to Table II whatever the requests draw.
MovementKind ReachingSession::draw_kind(learning::reaching::MovementDeck& deck) {
  return s_.movement_draw == "deck" ? deck.deal(lcas_.arm_movement(), rng_)
                                    : learning::reaching::draw_movement(lcas_.arm_movement(), rng_);
}

bool ReachingSession::saturated(const Arm& a) const {
  const bool k = a.reach.saturated() || a.moves_without_new_k >= s_.saturation_window;
  const bool v = s_.saturation_maps == "k" || a.moves_without_new_v >= s_.saturation_window;
  return k && v;
}

std::string ReachingSession::stage_end_reason() const {
  const bool saturation = s_.advance == "saturation";
  std::string reason = saturation && all_saturated() ? "both arms' maps saturated"
                       : saturation                  ? "hand regard cap (study.max_hand_regard_s)"
                                                     : "protocol complete (Table III)";
  for (const Arm& a : arms_) {
    reason +=
        fmt::format("; reach_{} K_pop {} V_pop {} ({})", a.left ? "left" : "right", a.reach.k_pop(),
                    a.gaze.v_pop(), saturated(a) ? "saturated" : "not saturated");
  }
  return reason;
}

// One movement of `arm` of kind `kind` towards a random target; learns its end point.
MovementRecord ReachingSession::move(int stage, Arm& arm, MovementKind kind) {
  MovementRecord m;
  m.stage = stage;
  m.left = arm.left;
  m.kind = kind_index(kind);
  learning::reaching::ReachMove result;
  if (kind == MovementKind::kReflex) {
    out_.target.reset();  // a reflex has no target
    m.fist_percent = reflex(arm, fists(kind));
    result = arm.reach.learn_here(*body_);
    m.target_error_m = std::nan("");
  } else {
    const auto type = kind == MovementKind::kVisual
                          ? learning::reaching::MovementType::kVisual
                          : learning::reaching::MovementType::kElbowLocked;
    const Eigen::Vector3d target = arm.reach.random_target(rng_);
    out_.target = to_world(target);
    const auto fist = fists(kind) ? fist_cycle(arm, uniform_reflex_seconds()) : std::nullopt;
    std::function<void(double)> hand;
    if (fist) hand = [&](double t) { body_->command_positions(fist->group(), fist->posture(t)); };
    result = arm.reach.move(*body_, target, type, rng_, hand);
    if (fist) {
      finish_cycle(*fist, result.steps * s_.reach.step);
      m.fist_percent = 100.0 * fist->closure();
    }
    m.target_error_m = result.error;
  }
  fill(m, result);
  arm.moves_without_new_k = m.new_k ? 0 : arm.moves_without_new_k + 1;
  return m;
}

// A reflex movement; with `fist`, the hand's cycle lasts as long. Returns the fist's closure, %
// (NaN without one).
double ReachingSession::reflex(Arm& arm, bool fist) {
  const Eigen::VectorXd q = body_->joint_positions(arm.group);
  const auto& info = body_->joint_group(arm.group);
  const double neck_yaw = body_->joint_positions(n::kNeck)[2];
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd target;
  if (std::abs(neck_yaw) > 10.0 * kDeg && u(rng_) < s_.atnr_probability) {
    const bool face_side = (neck_yaw > 0.0) == arm.left;  // the face turned to this arm's side
    target = learning::reaching::atnr_target(info, q, face_side, s_.reflexes, rng_);
  } else {
    target = learning::reaching::extension_reflex_target(info, q, s_.reflexes, rng_);
  }
  const double seconds = uniform_reflex_seconds();
  const auto cycle = fist ? fist_cycle(arm, seconds) : std::nullopt;
  learning::reaching::minimum_jerk_move(*body_, arm.group, target, seconds,
                                        cycle ? &*cycle : nullptr);
  if (!cycle) return std::nan("");
  finish_cycle(*cycle, seconds);
  return 100.0 * cycle->closure();
}

double ReachingSession::uniform_reflex_seconds() {
  return std::uniform_real_distribution<double>(s_.reflexes.min_seconds,
                                                s_.reflexes.max_seconds)(rng_);
}

bool ReachingSession::fists(MovementKind kind) const {
  return s_.hand_posture == "table" && kind != MovementKind::kVisual &&
         lcas_.arm_movement().hand_posture == "open/closed/open";
}

std::optional<learning::reaching::HandCycle> ReachingSession::fist_cycle(const Arm& arm,
                                                                         double seconds) {
  const learning::grasping::HandLayout hand = grasping::icub_hand_layout(!arm.left);
  const double closure =
      std::uniform_real_distribution<double>(s_.reflexes.fist_lo, s_.reflexes.fist_hi)(rng_);
  return learning::reaching::HandCycle(body_->joint_group(hand.group), hand.grasp_joints, closure,
                                       seconds);
}

void ReachingSession::finish_cycle(const learning::reaching::HandCycle& cycle, double t) {
  const double dt = body_->control_period();
  for (; t < cycle.seconds(); t += dt) {
    body_->command_positions(cycle.group(), cycle.posture(t));
    body_->advance(dt);
  }
  body_->command_positions(cycle.group(), cycle.posture(cycle.seconds()));  // open
}

// Hand regard: a movement of Table II's kind, then a look at the hand; the fixated hand teaches a
// V field linked to where it is.
void ReachingSession::hand_regard(int stage, Arm& arm) {
  MovementRecord m = move(stage, arm, draw_kind(regard_deck_));
  const Look look = look_at_hand(arm);
  m.hand_fixated = look.fixated && look.converged;
  if (m.hand_fixated) {
    const learning::reaching::FixatedHandPoint seen = fixated_hand_point(arm);
    m.sight_miss_m = seen.miss_m;
    const Eigen::Vector3d k = s_.link_point == "hand_centre" ? arm.reach.hand(*body_) : seen.point;
    if (seen.miss_m <= s_.sight_miss_m) m.new_v = arm.gaze.learn(look.gaze, k, look.head);
  }
  arm.moves_without_new_v = m.new_v ? 0 : arm.moves_without_new_v + 1;
  m.fixation_truth_px = m.hand_fixated ? truth_px(arm) : std::nan("");
  m.k_pop = arm.reach.k_pop();
  m.v_pop = arm.gaze.v_pop();
  out_.movements.push_back(m);
}

std::optional<double> ReachingSession::hand_regard_phase(int stage, const StopRequest& stop) {
  const bool saturation = s_.advance == "saturation";
  const double budget = saturation ? s_.max_hand_regard_s : s_.hand_regard_s;
  const double start = body_->time();
  for (int turn = 0; body_->time() - start < budget; ++turn) {
    if (stop) return std::nullopt;
    if (saturation && all_saturated()) break;
    hand_regard(stage, arms_[static_cast<std::size_t>((turn / s_.arm_turns) % 2)]);
  }
  return body_->time() - start;
}

// The part of its hand the left eye's line of sight meets, from the arm's and the head's
// kinematics.
learning::reaching::FixatedHandPoint ReachingSession::fixated_hand_point(const Arm& arm) const {
  const Eigen::Isometry3d eye_W = body_->frame_pose(n::kLeftEyeSite);
  return arm.reach.kinematics().fixated_hand_point(
      body_->joint_positions(arm.group), to_torso(eye_W.translation()), eye_W.linear().col(0));
}

// The toy where the eyes are, else a search on the arm's side (the experimenter holds it within
// reach of that arm, in view of the eyes as they were).
Look ReachingSession::look_at_toy(const Arm& arm) {
  return search_and_fixate([&](const char* camera) { return eyes_->find_toy(camera); }, arm.left,
                           [](const Look& l) { return l.fixated && l.converged; });
}

// Scoring only: how far the hand's centre projects from the left image's centre, px.
double ReachingSession::truth_px(const Arm& arm) const {
  const char* site = arm.left ? n::kLeftHandSite : n::kRightHandSite;
  const auto p =
      body_->world().project_to_pixels(n::kLeftCamera, body_->world().site_position(site));
  if (!p) return std::numeric_limits<double>::infinity();
  const body::CameraIntrinsics c = body_->camera_intrinsics(n::kLeftCamera);
  return (*p - Eigen::Vector2d(c.cx, c.cy)).norm();
}

// Where the hand was seen near here before, if anywhere (v' linked to h), then a search around
// the arm's side: the fixation of the first view in which the wiggle shows the hand.
Look ReachingSession::look_at_hand(const Arm& arm) {
  if (const auto head = arm.gaze.head_near(arm.reach.hand(*body_), s_.reach.k_radius)) {
    eyes_->look_to(*head);
  }
  return search_and_fixate([&](const char* camera) { return eyes_->find_hand(camera, arm.group); },
                           arm.left, [](const Look& l) { return l.fixated; });
}

// A fixation where the eyes are, then at each search posture on that side in turn until `done`
// says the look is good enough.
Look ReachingSession::search_and_fixate(const Finder& find, bool left_side,
                                        const std::function<bool(const Look&)>& done) {
  Look look = eyes_->fixate(find);
  for (const Eigen::VectorXd& posture : eyes_->search_postures(left_side)) {
    if (done(look)) break;
    eyes_->look_to(posture);
    look = eyes_->fixate(find);
  }
  return look;
}

// A random posture's hand point in the arm's target box (the experimenter knows the robot's
// reach; the robot does not), in view if one of 500 tries is.
Eigen::Vector3d ReachingSession::reachable_place(const Arm& arm, std::mt19937_64& rng) const {
  const auto& info = body_->joint_group(arm.group);
  // The experimenter's own idea of the arm's reach: where its hand's centre can go.
  const learning::reaching::ArmKinematics fk(
      arm_geometry(params_, arm.left, learning::reaching::ArmGeometry{}.hand_offset));
  Eigen::Vector3d k = Eigen::Vector3d::Zero(), best = k;
  double best_off_axis = std::numeric_limits<double>::infinity();
  for (int tries = 0; tries < 500; ++tries) {
    Eigen::VectorXd q = body_->joint_positions(arm.group);
    for (int j = 0; j < 4; ++j) {
      q[j] = std::uniform_real_distribution<double>(info.lower[j], info.upper[j])(rng);
    }
    k = fk.hand_point(q);
    if (!in_target_box(arm, k)) continue;
    if (in_view(k)) {  // "keeps them in view" (spec 4.13)
      best = k;
      break;
    }
    const double off = off_axis_deg(k);  // else as near the line of sight as the arm allows
    if (off < best_off_axis) best_off_axis = off, best = k;
  }
  return best;
}

bool ReachingSession::in_target_box(const Arm& arm, const Eigen::Vector3d& k) const {
  const auto& o = s_.reach;
  const double side = arm.left ? k.y() : -k.y();
  return k.x() >= o.target_lo.x() && k.x() <= o.target_hi.x() && side >= o.target_lo.y() &&
         side <= o.target_hi.y() && k.z() >= o.target_lo.z() && k.z() <= o.target_hi.z();
}

// Scoring only: the distance from `toy` (K) to the nearest of the hand's centre, palm and five
// fingertips.
double ReachingSession::nearest_hand_part(const Arm& arm, const Eigen::Vector3d& toy) const {
  const std::string side = arm.left ? "left_" : "right_";
  double nearest =
      (to_torso(body_->world().site_position(arm.left ? n::kLeftHandSite : n::kRightHandSite)) -
       toy)
          .norm();
  for (const char* part :
       {"palm", "thumb_tip", "index_tip", "middle_tip", "ring_tip", "little_tip"}) {
    const Eigen::Vector3d p = to_torso(body_->world().site_position(side + part));
    nearest = std::min(nearest, (p - toy).norm());
  }
  return nearest;
}

// A contact between one of the arm's links, named l_* or r_*, and the toy's body.
bool ReachingSession::touches(const Arm& arm, const std::string& toy) const {
  const std::string side = arm.left ? "l_" : "r_";
  for (const auto& c : body_->world().contacts()) {
    const bool a = c.body1 == toy && c.body2.rfind(side, 0) == 0;
    const bool b = c.body2 == toy && c.body1.rfind(side, 0) == 0;
    if (a || b) return true;
  }
  return false;
}

// Where the experimenter holds a toy so that the infant can see it.
bool ReachingSession::in_view(const Eigen::Vector3d& k) const {
  const Eigen::Vector3d p_W = to_world(k);
  for (const char* camera : {n::kLeftCamera, n::kRightCamera}) {
    const auto px = body_->world().project_to_pixels(camera, p_W);
    const body::CameraIntrinsics c = body_->camera_intrinsics(camera);
    if (!px || px->x() < 0 || px->y() < 0 || px->x() >= c.width || px->y() >= c.height) {
      return false;
    }
    const double r = eyes_->field_radius_px();
    if ((*px - Eigen::Vector2d(c.cx, c.cy)).norm() > 0.8 * r) return false;
  }
  return true;
}

// The angle between the left camera's line of sight and the direction to a point (K), deg.
double ReachingSession::off_axis_deg(const Eigen::Vector3d& k) const {
  const auto px = body_->world().project_to_pixels(n::kLeftCamera, to_world(k));
  if (!px) return 180.0;
  const body::CameraIntrinsics c = body_->camera_intrinsics(n::kLeftCamera);
  return std::atan((*px - Eigen::Vector2d(c.cx, c.cy)).norm() / c.fx) / kDeg;
}

// A visually elicited reach to `target` (K), then up to reaching.corrections corrective reaches
// while the hand feels no touch: the robot looks at its hand and at the toy again, and moves its
// hand by the difference of the V links' estimates at the two gazes (their common bias cancels)
// from the fixated part of its hand. With reaching.score_at=reach_end each movement's end scores
// the reach, so the last one's stands.
void ReachingSession::reach_for(int stage, Arm& arm, Eigen::Vector3d target,
                                const Eigen::Vector3d& toy, RequestRecord& q) {
  if (s_.first_move == "remembered_posture") move_to_remembered_posture(arm, target);
  for (int c = 0;; ++c) {
    out_.target = to_world(target);
    const auto r = arm.reach.move(*body_, target, learning::reaching::MovementType::kVisual, rng_);
    MovementRecord m;
    m.stage = stage, m.left = arm.left, m.kind = kind_index(MovementKind::kVisual);
    m.request = true;
    m.target_error_m = r.error;
    fill(m, r);
    m.k_pop = arm.reach.k_pop(), m.v_pop = arm.gaze.v_pop();
    out_.movements.push_back(m);
    if (s_.score_at == "reach_end") score_reach(arm, toy, q);
    if (feels_touch(arm)) {
      q.correction_stop = CorrectionStop::kTouch;
      return;
    }
    if (c >= s_.corrections) {
      q.correction_stop = CorrectionStop::kLimit;
      return;
    }
    const auto next = corrected_target(arm);
    if (const auto* why = std::get_if<CorrectionStop>(&next)) {
      q.correction_stop = *why;
      return;
    }
    target = std::get<Eigen::Vector3d>(next);
    ++q.corrections;
  }
}

// The spec's first move of a reach: to the learned posture whose hand point lies nearest the
// target (the wrist as it is), over a minimum-jerk second and a half (ours).
void ReachingSession::move_to_remembered_posture(Arm& arm, const Eigen::Vector3d& target) {
  Eigen::VectorXd q = body_->joint_positions(arm.group);
  const auto posture = arm.reach.nearest_posture(target, q.segment<3>(4));
  if (!posture) return;
  q.head<4>() = posture->q;
  learning::reaching::minimum_jerk_move(*body_, arm.group, q, 1.5);
}

// Where the toy is, from a look at the hand and one at the toy; where either look fails or the
// links give no estimate at one of the gazes, why.
std::variant<Eigen::Vector3d, CorrectionStop> ReachingSession::corrected_target(Arm& arm) {
  const Look hand = look_at_hand(arm);
  if (!hand.fixated || !hand.converged) return CorrectionStop::kHandNotFixated;
  const learning::reaching::FixatedHandPoint seen = fixated_hand_point(arm);
  if (seen.miss_m > s_.sight_miss_m) return CorrectionStop::kSightMiss;
  const auto at_hand = arm.gaze.estimate(hand.gaze);
  const Look toy = look_at_toy(arm);  // the eyes go back to the toy either way
  if (!at_hand) return CorrectionStop::kNoEstimateAtHand;
  if (!toy.fixated || !toy.converged) return CorrectionStop::kToyNotFixated;
  const auto at_toy = arm.gaze.estimate(toy.gaze);
  if (!at_toy) return CorrectionStop::kNoEstimateAtToy;
  return Eigen::Vector3d(seen.point + (at_toy->k - at_hand->k));
}

bool ReachingSession::feels_touch(const Arm& arm) const {
  const std::string side = arm.left ? "left_" : "right_";
  for (const char* sensor : n::kTouchSensors) {
    if (std::string_view(sensor).starts_with(side) && body_->touch(sensor) > 0.0) return true;
  }
  return false;
}

void ReachingSession::request(int stage, int t, Arm& arm) {
  const Eigen::Vector3d toy = reachable_place(arm, rng_);
  const sim::ObjectModel& model = toys_[static_cast<std::size_t>(t)];
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = to_world(toy) - 0.5 * (model.bounds_lo + model.bounds_hi);
  body_->world().set_mocap_pose(model.name, X);
  body_->advance(body_->control_period());
  out_.requests.push_back(request_at(stage, t, arm, toy));
  park_toy(*body_, toys_, t);
}

RequestRecord ReachingSession::request_at(int stage, int t, Arm& arm, const Eigen::Vector3d& toy) {
  RequestRecord q;
  q.stage = stage;
  q.toy = t;
  q.left = arm.left;
  q.error_m = q.hand_error_m = q.estimate_error_m = std::nan("");
  q.toy_x_m = toy.x(), q.toy_y_m = toy.y(), q.toy_z_m = toy.z();
  const Look look = look_at_toy(arm);
  q.toy_centred = look.fixated;
  q.toy_fixated = look.fixated && look.converged;
  const MovementKind kind = draw_kind(request_deck_);
  q.kind = kind_index(kind);
  std::optional<learning::reaching::GazeEstimate> estimate;
  q.nearest_link_deg = std::nan("");
  if (q.toy_fixated) {
    estimate = arm.gaze.estimate(look.gaze);
    q.links_near = estimate ? estimate->samples : arm.gaze.links_near(look.gaze);
    q.nearest_link_deg = arm.gaze.nearest_link_deg(look.gaze);
  }
  if (estimate) {
    const auto& k_map = arm.reach.k_map();
    for (int f = 0; f < k_map.size() && !q.within_reach; ++f) {
      q.within_reach =
          k_map.distance(estimate->k, k_map.field(f).centre) <= 2.0 * s_.reach.k_radius;
    }
    q.estimate_error_m = (estimate->k - toy).norm();
  }
  if (kind != MovementKind::kVisual) {
    MovementRecord m = move(stage, arm, kind);  // the reflexes take the arm over
    m.request = true;
    m.k_pop = arm.reach.k_pop(), m.v_pop = arm.gaze.v_pop();
    out_.movements.push_back(m);
  } else if (q.within_reach) {
    reach_for(stage, arm, estimate->k, toy, q);
    q.carried_out = true;
    if (s_.score_at == "after_looks") score_reach(arm, toy, q);
    q.success = q.touched || q.error_m <= s_.success_m;
  }
  return q;
}

// The reach's end state, by the simulator's poses: the hand's distance from the toy and whether
// the arm touches it.
void ReachingSession::score_reach(const Arm& arm, const Eigen::Vector3d& toy,
                                  RequestRecord& q) const {
  const char* site = arm.left ? n::kLeftHandSite : n::kRightHandSite;
  q.error_m = (to_torso(body_->world().site_position(site)) - toy).norm();
  q.hand_error_m = nearest_hand_part(arm, toy);
  q.touched = touches(arm, toys_[static_cast<std::size_t>(q.toy)].name);
}

}  // namespace ontogeny::experiments::reaching
namespace ontogeny::experiments::reaching {

nlohmann::json ReachingSession::state_json() const {
  nlohmann::json arms = nlohmann::json::array();
  for (const Arm& a : arms_) {
    arms.push_back({{"left", a.left},
                    {"reach", a.reach.state_json()},
                    {"gaze", a.gaze.state_json()},
                    {"moves_without_new_k", a.moves_without_new_k},
                    {"moves_without_new_v", a.moves_without_new_v}});
  }
  return {{"arms", arms},
          {"regard_deck", regard_deck_.to_json()},
          {"request_deck", request_deck_.to_json()}};
}

void ReachingSession::restore_state(const nlohmann::json& j) {
  const nlohmann::json& arms = j.at("arms");
  ONTOGENY_CHECK(arms.is_array() && arms.size() == arms_.size(),
                 "a reaching session's state has {} arms, expected {}", arms.size(), arms_.size());
  for (std::size_t i = 0; i < arms_.size(); ++i) {
    Arm& a = arms_[i];
    ONTOGENY_CHECK(arms[i].at("left").get<bool>() == a.left, "arm {}: the other side's state", i);
    a.reach.restore_state(arms[i].at("reach"));
    a.gaze.restore_state(arms[i].at("gaze"));
    a.moves_without_new_k = arms[i].at("moves_without_new_k").get<int>();
    a.moves_without_new_v = arms[i].at("moves_without_new_v").get<int>();
  }
  regard_deck_ = learning::reaching::MovementDeck::from_json(j.at("regard_deck"));
  request_deck_ = learning::reaching::MovementDeck::from_json(j.at("request_deck"));
}

}  // namespace ontogeny::experiments::reaching
