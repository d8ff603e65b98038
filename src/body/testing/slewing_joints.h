#pragma once
// Test support: a Body whose joints have no physics. Each joint slews toward its set-point at its
// group's speed, in 0.01 s ticks; a velocity command moves the set-point at that rate (clamped
// to the limits) until the next command, as Body promises. Fakes for learner tests derive from it and add what they see
// (cameras, touch, features); it has no cameras or touch sensors of its own.

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "body/body.h"

namespace ontogeny::body::testing {

class SlewingJointsBody : public Body {
 public:
  static constexpr double kTick = 0.01;  // s

  // A group that starts at `start` (zeros if empty) and slews at `speed` rad/s.
  void add_group(JointGroupInfo info, double speed, Eigen::VectorXd start = {}) {
    const std::string name = info.name;
    if (start.size() == 0) start = Eigen::VectorXd::Zero(info.size());
    q_[name] = target_[name] = start;
    rate_[name] = held_rate_[name] = Eigen::VectorXd::Zero(info.size());
    speed_[name] = speed;
    groups_[name] = std::move(info);
  }

  std::vector<std::string> joint_group_names() const override {
    std::vector<std::string> names;
    for (const auto& [name, g] : groups_) names.push_back(name);
    return names;
  }
  const JointGroupInfo& joint_group(std::string_view g) const override {
    const auto it = groups_.find(std::string(g));
    if (it == groups_.end()) throw UnknownNameError("no group " + std::string(g));
    return it->second;
  }
  Eigen::VectorXd joint_positions(std::string_view g) const override {
    return q_.at(std::string(g));
  }
  Eigen::VectorXd joint_velocities(std::string_view g) const override {
    return rate_.at(std::string(g));
  }
  void command_positions(std::string_view g, const Eigen::VectorXd& q) override {
    const auto& info = joint_group(g);
    target_[std::string(g)] = q.cwiseMax(info.lower).cwiseMin(info.upper);
    held_rate_[std::string(g)].setZero();
  }
  void command_velocities(std::string_view g, const Eigen::VectorXd& qdot) override {
    joint_group(g);  // throws for an unknown group
    target_[std::string(g)] = q_.at(std::string(g));
    held_rate_[std::string(g)] = qdot;
  }

  std::vector<std::string> camera_names() const override { return {}; }
  CameraIntrinsics camera_intrinsics(std::string_view) const override { return {}; }
  ImageRGB capture_rgb(std::string_view) override { return {}; }
  DepthImage capture_depth(std::string_view) override { return {}; }
  std::vector<std::string> touch_sensor_names() const override { return {}; }
  double touch(std::string_view) const override { return 0.0; }

  double time() const override { return time_; }
  double control_period() const override { return kTick; }
  void advance(double seconds) override {
    const long ticks = std::max(1L, std::lround(seconds / kTick));
    for (long s = 0; s < ticks; ++s) {
      for (auto& [name, q] : q_) {
        const JointGroupInfo& info = groups_[name];
        target_[name] =
            (target_[name] + held_rate_[name] * kTick).cwiseMax(info.lower).cwiseMin(info.upper);
        const double max_step = speed_[name] * kTick;
        const Eigen::VectorXd step = (target_[name] - q).cwiseMax(-max_step).cwiseMin(max_step);
        rate_[name] = step / kTick;
        q += step;
      }
      time_ += kTick;
    }
  }

 private:
  std::map<std::string, JointGroupInfo> groups_;
  std::map<std::string, Eigen::VectorXd> q_, target_, rate_, held_rate_;
  std::map<std::string, double> speed_;
  double time_ = 0.0;
};

}  // namespace ontogeny::body::testing
