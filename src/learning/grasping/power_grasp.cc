#include "learning/grasping/power_grasp.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/check.h"

namespace ontogeny::learning::grasping {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

bool any_above(const body::Body& body, const std::vector<std::string>& sensors, double threshold) {
  return std::any_of(sensors.begin(), sensors.end(),
                     [&](const std::string& s) { return body.touch(s) > threshold; });
}

void check_layout(const body::Body& body, const HandLayout& hand) {
  const int n = static_cast<int>(body.joint_group(hand.group).size());
  for (const std::vector<int>* list : {&hand.grasp_joints, &hand.held_open}) {
    for (int j : *list) {
      ONTOGENY_CHECK(j >= 0 && j < n, "power_grasp: joint index {} outside group '{}' of {}", j,
                     hand.group, n);
    }
  }
  ONTOGENY_CHECK(hand.digit_sensors.size() == hand.grasp_joints.size(),
                 "power_grasp: {} digit sensor lists for {} grasp joints",
                 hand.digit_sensors.size(), hand.grasp_joints.size());
}

}  // namespace

std::string PowerGraspOptions::validate() const {
  auto bad = [](const char* field, double v, const char* what) {
    return fmt::format("PowerGraspOptions: {} must be {}, got {}", field, what, v);
  };
  if (!(period > 0.0)) return bad("period", period, "> 0 s");
  if (!(touch_threshold >= 0.0)) return bad("touch_threshold", touch_threshold, ">= 0 N");
  if (!(j_thresh_deg >= 0.0)) return bad("j_thresh_deg", j_thresh_deg, ">= 0");
  if (grace_iterations < 1) return bad("grace_iterations", grace_iterations, ">= 1");
  if (!(done_tol_deg > 0.0)) return bad("done_tol_deg", done_tol_deg, "> 0");
  if (!(gain > 0.0)) return bad("gain", gain, "> 0");
  if (!(max_seconds > 0.0)) return bad("max_seconds", max_seconds, "> 0 s");
  return "";
}

double closure_percent(const Eigen::VectorXd& encoders, const Eigen::VectorXd& lower,
                       const Eigen::VectorXd& upper) {
  ONTOGENY_CHECK(
      encoders.size() == lower.size() && encoders.size() == upper.size() && encoders.size() > 0,
      "closure_percent: {} encoders for {} and {} limits", encoders.size(), lower.size(),
      upper.size());
  const Eigen::ArrayXd share = (encoders - lower).array() / (upper - lower).array().max(1e-12);
  return 100.0 * share.mean();
}

bool hand_touched(const body::Body& body, const HandLayout& hand, double threshold) {
  if (any_above(body, hand.palm_sensors, threshold)) return true;
  return std::any_of(hand.digit_sensors.begin(), hand.digit_sensors.end(),
                     [&](const auto& d) { return any_above(body, d, threshold); });
}

namespace {

// The grasp joints' entries of `v`, one of the hand group's vectors.
Eigen::VectorXd grasp_entries(const Eigen::VectorXd& v, const HandLayout& hand) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(hand.grasp_joints.size()));
  for (std::size_t k = 0; k < hand.grasp_joints.size(); ++k) {
    out[static_cast<Eigen::Index>(k)] = v[hand.grasp_joints[k]];
  }
  return out;
}

}  // namespace

Eigen::VectorXd grasp_encoders(const body::Body& body, const HandLayout& hand) {
  return grasp_entries(body.joint_positions(hand.group), hand);
}

double hand_closure_percent(const body::Body& body, const HandLayout& hand) {
  const body::JointGroupInfo& group = body.joint_group(hand.group);
  return closure_percent(grasp_encoders(body, hand), grasp_entries(group.lower, hand),
                         grasp_entries(group.upper, hand));
}

PowerGraspResult power_grasp(body::Body& body, const HandLayout& hand, const PowerGraspOptions& o,
                             const std::function<bool()>& stop_requested) {
  const std::string problem = o.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
  check_layout(body, hand);
  const body::JointGroupInfo& group = body.joint_group(hand.group);
  const auto J = hand.grasp_joints.size();
  PowerGraspResult out;
  out.digit_touched.assign(J, false);
  out.stalled.assign(J, false);
  std::vector<bool> active(J, true);
  std::size_t n = J;  // joints still closing
  Eigen::VectorXd previous = body.joint_positions(hand.group);
  const double start = body.time();
  while (n > 0 && body.time() - start < o.max_seconds - 1e-9) {
    if (stop_requested && stop_requested()) break;
    const Eigen::VectorXd enc = body.joint_positions(hand.group);
    Eigen::VectorXd vel = Eigen::VectorXd::Zero(group.size());
    for (int h : hand.held_open) vel[h] = (group.lower[h] - enc[h]) / o.period;
    ++out.iterations;
    for (std::size_t k = 0; k < J; ++k) {
      if (!active[k]) continue;
      const int j = hand.grasp_joints[k];
      const double w = std::abs(group.upper[j] - enc[j]) / kDeg;
      bool stop = false;
      if (any_above(body, hand.digit_sensors[k], o.touch_threshold)) {
        out.digit_touched[k] = stop = true;
      } else if (out.iterations >= o.grace_iterations &&
                 std::abs(enc[j] - previous[j]) / kDeg <= o.j_thresh_deg) {
        out.stalled[k] = stop = true;
      } else if (w <= o.done_tol_deg) {
        stop = true;
      } else {
        vel[j] = o.gain * w * kDeg;
      }
      if (stop) {
        active[k] = false;
        --n;  // each joint once
      }
    }
    previous = enc;
    body.command_velocities(hand.group, vel);
    body.advance(o.period);
  }
  body.command_velocities(hand.group, Eigen::VectorXd::Zero(group.size()));
  out.timed_out = n > 0 && !(stop_requested && stop_requested());
  out.seconds = body.time() - start;
  out.encoders = grasp_encoders(body, hand);
  out.closure_percent = hand_closure_percent(body, hand);
  out.palm_touched = any_above(body, hand.palm_sensors, o.touch_threshold);
  out.object_held = hand_touched(body, hand, o.touch_threshold);
  return out;
}

}  // namespace ontogeny::learning::grasping
