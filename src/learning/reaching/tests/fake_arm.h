#pragma once
// Test support for the reaching learners: a physics-free iCub left arm.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "body/body.h"

namespace ontogeny::learning::reaching::testing {

// A physics-free iCub left arm: each joint moves at exactly its commanded velocity (held until
// the next command), stopping at its limits (the iCub's, sim/icub_platform.h); a position
// command puts the joints there at once.
class FakeArm : public body::Body {
 public:
  static constexpr double kTick = 0.01;
  FakeArm() {
    constexpr double kDeg = std::numbers::pi / 180.0;
    info_.name = "left_arm";
    info_.joints = {"sp", "sr", "sy", "el", "wp", "wpi", "wy"};
    info_.lower = (Eigen::VectorXd(7) << -95.5, 0, -37, 5.5, -50, -65, -25).finished() * kDeg;
    info_.upper = (Eigen::VectorXd(7) << 5, 160.8, 100, 106, 50, 10, 25).finished() * kDeg;
    q_ = (Eigen::VectorXd(7) << -30, 15, 0, 60, 0, 0, 0).finished() * kDeg;  // home
    v_ = Eigen::VectorXd::Zero(7);
  }
  std::vector<std::string> joint_group_names() const override { return {"left_arm"}; }
  const body::JointGroupInfo& joint_group(std::string_view) const override { return info_; }
  Eigen::VectorXd joint_positions(std::string_view) const override { return q_; }
  Eigen::VectorXd joint_velocities(std::string_view) const override { return v_; }
  void command_positions(std::string_view, const Eigen::VectorXd& q) override {
    q_ = q.cwiseMax(info_.lower).cwiseMin(info_.upper);
    v_.setZero();
  }
  void command_velocities(std::string_view, const Eigen::VectorXd& qdot) override { v_ = qdot; }
  std::vector<std::string> camera_names() const override { return {}; }
  body::CameraIntrinsics camera_intrinsics(std::string_view) const override { return {}; }
  body::ImageRGB capture_rgb(std::string_view) override { return {}; }
  body::DepthImage capture_depth(std::string_view) override { return {}; }
  std::vector<std::string> touch_sensor_names() const override { return {}; }
  double touch(std::string_view) const override { return 0.0; }
  double time() const override { return time_; }
  double control_period() const override { return kTick; }
  void advance(double seconds) override {
    for (long s = 0; s < std::lround(seconds / kTick); ++s) {
      q_ = (q_ + v_ * kTick).cwiseMax(info_.lower).cwiseMin(info_.upper);
      time_ += kTick;
    }
  }

 private:
  body::JointGroupInfo info_;
  Eigen::VectorXd q_, v_;
  double time_ = 0.0;
};

}  // namespace ontogeny::learning::reaching::testing
