#include "learning/handeye/hand_eye_learner.h"

#include <algorithm>
#include <cmath>

#include "body/motion.h"
#include "core/profile.h"

namespace ontogeny::learning::handeye {

HandEyeLearner::HandEyeLearner(body::Body& body, VisualSystem& vision, HandEyeOptions options)
    : body_(body),
      vision_(vision),
      options_(std::move(options)),
      // The VMM spans the eye's proprioceptive range; the HSM spans the arm's.
      vmm_(core::FieldMap::grid("VMM", vision.eye_group().lower, vision.eye_group().upper,
                                {options_.vmm_size, options_.vmm_size}, options_.vmm_radius_cells)),
      hsm_(core::FieldMap::grid(
          "HSM", body.joint_group(options_.arm_group).lower,
          body.joint_group(options_.arm_group).upper,
          std::vector<int>(static_cast<std::size_t>(body.joint_group(options_.arm_group).size()),
                           options_.hsm_size),
          options_.hsm_radius_cells)),
      links_(vmm_.capacity()),
      tour_(hsm_, body.joint_group(options_.arm_group).lower,
            body.joint_group(options_.arm_group).upper, options_.target_jitter) {
  // The HSM is learned before hand-eye coordination (Sec. 3.2); for a position-controlled arm,
  // the motor value that brings the hand to a field is the joint posture at its centre.
  for (int h = 0; h < hsm_.capacity(); ++h) {
    hsm_.set_motor(h, hsm_.to_raw_units(hsm_.field(h).centre));
  }
}

void HandEyeLearner::move_arm(const Eigen::VectorXd& joints) {
  body::MoveOptions move;
  move.tolerance = options_.arm_tolerance;
  move.timeout = options_.arm_timeout;
  body::move_joints(body_, options_.arm_group, joints, move);
}

MemoryEntry HandEyeLearner::remember(const Eigen::Vector2d& vmm_position,
                                     const Eigen::VectorXd& joints) const {
  return {vmm_position, vmm_.nearest(vmm_position), joints, hsm_.nearest(joints)};
}

std::vector<int> HandEyeLearner::pvs_area(const Eigen::Vector2d& eye,
                                          const Eigen::Vector2d& retina) const {
  const auto p = vision_.pvs(eye, retina);
  if (!p) return {};
  const double w = vision_.pvs_half_width(retina);
  const Eigen::Vector2d half(w, w);
  std::vector<int> area = vmm_.centres_in_box(*p - half, *p + half);
  // The fields that cover the PVS position itself (eq. 3-6) belong to the area too, so a narrow
  // square that falls between centres still selects fields.
  for (const core::Activation& a : vmm_.covering(*p)) {
    if (std::find(area.begin(), area.end(), a.field) == area.end()) area.push_back(a.field);
  }
  return area;
}

bool HandEyeLearner::explained(const Eigen::Vector2d& eye, const Eigen::Vector2d& retina,
                               const Eigen::VectorXd& joints) const {
  if (options_.ignore_test == IgnoreTest::kRadii) return predicted(pvs_area(eye, retina), joints);
  const auto p = vision_.pvs(eye, retina);
  if (!p) return false;
  const int hand = hsm_.nearest(joints);
  if (options_.ignore_test == IgnoreTest::kFieldPair) return links_.linked(vmm_.nearest(*p), hand);
  const std::vector<core::Activation> eye_fields = vmm_.covering(*p);
  return std::any_of(eye_fields.begin(), eye_fields.end(),
                     [&](const core::Activation& a) { return links_.linked(a.field, hand); });
}

bool HandEyeLearner::predicted(const std::vector<int>& vmm_fields,
                               const Eigen::VectorXd& joints) const {
  const std::vector<core::Activation> hand = hsm_.covering(joints);
  for (int v : vmm_fields) {
    for (int li : links_.links_from(v)) {
      const int h = links_.links()[static_cast<std::size_t>(li)].to;
      if (std::any_of(hand.begin(), hand.end(), [&](const auto& a) { return a.field == h; })) {
        return true;
      }
    }
  }
  return false;
}

std::optional<MemoryEntry> HandEyeLearner::move_and_follow(const Eigen::VectorXd& joints) {
  const std::vector<Stimulus> before = vision_.look();
  move_arm(joints);
  const std::vector<Stimulus> after = vision_.look();
  const std::vector<Stimulus> fresh = vision_.changes(before, after);
  if (fresh.empty()) return std::nullopt;
  const Fixation fix = vision_.fixate(fresh.front().retina, after);
  if (!fix.fixated) return std::nullopt;
  return remember(fix.vmm_position, body_.joint_positions(options_.arm_group));
}

MovementOutcome HandEyeLearner::learn_movement(std::mt19937_64& rng, int movement) {
  const core::ProfileScope scope(core::ProfileSection::kLearner);
  MovementOutcome out;
  const body::JointGroupInfo& arm = body_.joint_group(options_.arm_group);

  // The hand moves at random over the workspace (Sec. 4.2).
  if (options_.rest_eye_before_movement) vision_.rest();
  const std::vector<Stimulus> before = vision_.look();
  move_arm(next_target(rng));
  const std::vector<Stimulus> after = vision_.look();
  const std::vector<Stimulus> fresh = vision_.changes(before, after);
  out.joints = body_.joint_positions(options_.arm_group);
  if (fresh.empty()) {
    // Unseen, perhaps because the eye looks elsewhere: look at the whole workspace again.
    ++unseen_;
    vision_.rest();
    return out;
  }

  // Fig. 5: does a link between the eye field (via the PVS) and the hand field explain what moved?
  const Eigen::VectorXd q1 = body_.joint_positions(options_.arm_group);
  const Eigen::Vector2d x = fresh.front().retina;
  if (explained(vision_.eye_posture(), x, q1)) {
    ++ignored_;
    out.kind = MovementKind::kIgnored;
    return out;
  }

  // Not explained: the eye follows the hand, and the repeat movement checks it is the hand.
  ++repeated_;
  out.kind = MovementKind::kRepeated;
  memory_.clear();
  // Step 1: fixate the hand and remember P1 in both maps.
  const Fixation fix = vision_.fixate(x, after);
  out.fixated = fix.fixated;
  if (!fix.fixated) return out;
  memory_.push_back(remember(fix.vmm_position, q1));
  // Step 2: a random motor value drives the hand to P2; the eye follows.
  Eigen::VectorXd q2 = q1;
  for (int j = 0; j < arm.size(); ++j) {
    const double amp = options_.repeat_amplitude;
    q2[j] = std::clamp(q1[j] + std::uniform_real_distribution<double>(-amp, amp)(rng), arm.lower[j],
                       arm.upper[j]);
  }
  const auto p2 = move_and_follow(q2);
  if (!p2) return out;
  memory_.push_back(*p2);
  // Step 3: back to P1; the eye follows. If the eye is back where it was at step 1 while the hand
  // is back at P1, the changes of eye and hand proprioception agree: the stimulus is the hand.
  const auto p3 = move_and_follow(q1);
  if (!p3) return out;
  memory_.push_back(*p3);
  const MemoryEntry& m1 = memory_.front();
  const double eye_return =
      (vmm_.to_map_units(p3->vmm_position) - vmm_.to_map_units(m1.vmm_position)).norm();
  const double eye_moved =
      (vmm_.to_map_units(p2->vmm_position) - vmm_.to_map_units(m1.vmm_position)).norm();
  out.confirmed = eye_return < 0.5 && eye_moved > eye_return;
  if (!out.confirmed) return out;

  out.link_kind = add_link(m1, movement, 1);
  out.link_made = out.link_kind != core::LinkKind::kExisting;
  out.links_made = out.link_made ? 1 : 0;
  if (options_.link_second_position && add_link(*p2, movement, 2) != core::LinkKind::kExisting) {
    ++out.links_made;
  }
  return out;
}

Eigen::VectorXd HandEyeLearner::next_target(std::mt19937_64& rng) {
  if (options_.target_draw == TargetDraw::kFieldTour) return tour_.next(rng);
  const body::JointGroupInfo& arm = body_.joint_group(options_.arm_group);
  return uniform_joint_target(arm.lower, arm.upper, options_.target_margin, rng);
}

core::LinkKind HandEyeLearner::add_link(const MemoryEntry& m, int movement, int step) {
  const core::LinkKind kind = links_.add(m.vmm_field, m.hsm_field, m.joints);
  if (kind != core::LinkKind::kExisting) {
    records_.push_back({m.vmm_field, m.hsm_field, m.vmm_position, m.joints, movement, step});
  }
  return kind;
}

std::optional<Eigen::VectorXd> HandEyeLearner::linked_motor(
    const Eigen::Vector2d& vmm_position) const {
  if (options_.reach_merge == ReachMerge::kHsmFields) {
    return core::merge_linked_motor(vmm_.covering(vmm_position), links_, hsm_);
  }
  return merge_linked_readings(vmm_position);
}

std::optional<Eigen::VectorXd> HandEyeLearner::merge_linked_readings(
    const Eigen::Vector2d& vmm_position) const {
  const Eigen::VectorXd target = vmm_.to_map_units(vmm_position);
  std::vector<core::PlacedMotor> values;
  for (const core::Activation& a : vmm_.covering(vmm_position)) {
    for (int li : links_.links_from(a.field)) {
      const LinkRecord& rec = records_[static_cast<std::size_t>(li)];
      const Eigen::VectorXd at = vmm_.to_map_units(rec.vmm_position);
      const double proximity = 1.0 - (at - target).norm() / (2.0 * options_.vmm_radius_cells);
      if (proximity > 0.0) values.push_back({a.strength * proximity, at, rec.joints});
    }
  }
  if (values.empty()) return std::nullopt;
  return core::merge_motor_local_linear(values, target);
}

ReachOutcome HandEyeLearner::reach(const std::vector<Stimulus>& before) {
  const core::ProfileScope scope(core::ProfileSection::kLearner);
  ReachOutcome out;
  const std::vector<Stimulus> after = vision_.look();
  const std::vector<Stimulus> fresh = vision_.changes(before, after);
  if (fresh.empty()) return out;
  out.seen = true;
  // The eye fixates the new stimulus; its VMM position is where the object is in eye space.
  const Fixation fix = vision_.fixate(fresh.front().retina, after);
  out.fixated = fix.fixated;
  if (!fix.fixated) return out;  // without fixation the object's VMM position is unknown
  const auto motor = linked_motor(fix.vmm_position);
  if (!motor) return out;  // Fig. 7: no link, the eye fixates but the hand cannot reach
  out.linked = true;
  out.joint_target = *motor;
  body::MoveOptions move;
  move.tolerance = options_.arm_tolerance;
  move.timeout = options_.arm_timeout;
  body::move_joints(body_, options_.arm_group, *motor, move, [&] {
    if (body_.touch(options_.touch_sensor) > 0.0) out.touched = true;
    return out.touched;
  });
  return out;
}

}  // namespace ontogeny::learning::handeye
