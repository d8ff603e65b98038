#include "learning/grasping/power_grasp.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "core/check.h"

namespace ontogeny::learning::grasping {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A physics-free hand: joint 0 is an abduction joint, joints 1-4 close from 0 to 90 deg, each
// at exactly its commanded velocity (held until the next command), until it reaches its block
// angle, where it stops (a surface); a digit's sensor reads 1 N once its joint reaches its touch
// angle.
class FakeHand : public body::Body {
 public:
  static constexpr double kTick = 0.01;
  FakeHand() {
    info_.name = "hand";
    info_.joints = {"abduct", "thumb", "index", "middle", "pinky"};
    info_.lower = Eigen::VectorXd::Zero(5);
    info_.upper = Eigen::VectorXd::Constant(5, 90.0 * kDeg);
    q_ = Eigen::VectorXd::Zero(5);
    q_[0] = 10.0 * kDeg;
    v_ = Eigen::VectorXd::Zero(5);
  }
  std::map<int, double> block_deg, touch_deg;  // per joint

  std::vector<std::string> joint_group_names() const override { return {"hand"}; }
  const body::JointGroupInfo& joint_group(std::string_view) const override { return info_; }
  Eigen::VectorXd joint_positions(std::string_view) const override { return q_; }
  Eigen::VectorXd joint_velocities(std::string_view) const override { return v_; }
  void command_positions(std::string_view, const Eigen::VectorXd& q) override { q_ = q; }
  void command_velocities(std::string_view, const Eigen::VectorXd& qdot) override { v_ = qdot; }
  std::vector<std::string> camera_names() const override { return {}; }
  body::CameraIntrinsics camera_intrinsics(std::string_view) const override { return {}; }
  body::ImageRGB capture_rgb(std::string_view) override { return {}; }
  body::DepthImage capture_depth(std::string_view) override { return {}; }
  std::vector<std::string> touch_sensor_names() const override {
    return {"thumb", "index", "middle", "pinky", "palm"};
  }
  double touch(std::string_view sensor) const override {
    for (int j = 1; j < 5; ++j) {
      if (sensor == info_.joints[j] && touch_deg.count(j) && q_[j] >= touch_deg.at(j) * kDeg) {
        return 1.0;
      }
    }
    return sensor == "palm" ? palm : 0.0;
  }
  double time() const override { return time_; }
  double control_period() const override { return kTick; }
  void advance(double seconds) override {
    for (long s = 0; s < std::lround(seconds / kTick); ++s) {
      for (int j = 0; j < 5; ++j) {
        double next = std::clamp(q_[j] + v_[j] * kTick, info_.lower[j], info_.upper[j]);
        if (block_deg.count(j)) next = std::min(next, block_deg.at(j) * kDeg);
        q_[j] = next;
      }
      time_ += kTick;
    }
  }
  double palm = 0.0;

 private:
  body::JointGroupInfo info_;
  Eigen::VectorXd q_, v_;
  double time_ = 0.0;
};

HandLayout fake_layout() {
  return {"hand", {1, 2, 3, 4}, {{"thumb"}, {"index"}, {"middle"}, {"pinky"}}, {"palm"}, {0}};
}

// Nothing in the hand: each joint approaches its closed limit as w_k = w_0 (1 - g T)^k (vel =
// g w, held for a period T), until its last move, g T w, falls to j_thresh_deg: the paper's
// stall test stops a free joint there, about 2 deg short of its limit (the spec's choice of
// j_thresh). So the loop ends at the first iteration i >= 3 with g T w_0 (1 - g T)^(i-2) <=
// j_thresh, with every joint at w_0 (1 - g T)^(i-1).
TEST(PowerGrasp, AFreeCloseApproachesTheLimitsExponentiallyAndEnds) {
  PowerGraspOptions o;
  o.max_seconds = 30.0;
  FakeHand probe;
  PowerGraspOptions ten = o;
  ten.max_seconds = 10 * o.period;
  const PowerGraspResult partial = power_grasp(probe, fake_layout(), ten);
  EXPECT_EQ(partial.iterations, 10);
  EXPECT_TRUE(partial.timed_out);
  const double gT = o.gain * o.period, w0 = 90.0;
  EXPECT_NEAR(partial.encoders[1] / kDeg, 90.0 - w0 * std::pow(1.0 - gT, 10), 1e-6);
  EXPECT_NEAR(probe.joint_positions("hand")[0], 0.0, 1e-9);  // abduction held open

  FakeHand hand;
  const PowerGraspResult r = power_grasp(hand, fake_layout(), o);
  EXPECT_FALSE(r.timed_out);
  const int i =
      2 + static_cast<int>(std::ceil(std::log(o.j_thresh_deg / (gT * w0)) / std::log(1.0 - gT)));
  EXPECT_EQ(r.iterations, i);
  const double w_end = w0 * std::pow(1.0 - gT, i - 1);
  EXPECT_LT(w_end, 2.0);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(90.0 - r.encoders[k] / kDeg, w_end, 1e-6) << "joint " << k;
    EXPECT_FALSE(r.digit_touched[k]);
  }
  EXPECT_NEAR(r.closure_percent, 100.0 * (1.0 - w_end / 90.0), 1e-6);
  EXPECT_FALSE(r.object_held);
}

// Joints blocked at set angles stall there and stop; the closure is the mean of their shares of
// the range.
TEST(PowerGrasp, JointsBlockedBySurfacesStallAndClosureIsTheMeanShare) {
  FakeHand hand;
  hand.block_deg = {{1, 45.0}, {2, 60.0}, {3, 30.0}, {4, 75.0}};
  const PowerGraspResult r = power_grasp(hand, fake_layout(), {});
  EXPECT_FALSE(r.timed_out);
  const double expected = 100.0 * (45.0 + 60.0 + 30.0 + 75.0) / (4 * 90.0);
  EXPECT_NEAR(r.closure_percent, expected, 1e-9);
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(r.stalled[k]) << "joint " << k;
}

// A digit that touches stops at once (within the iteration it was touched in); the others go on.
TEST(PowerGrasp, TouchedDigitsStopAtOnceAndTheHandHoldsTheObject) {
  FakeHand hand;
  hand.touch_deg = {{2, 40.0}, {3, 50.0}};
  hand.block_deg = {{2, 41.0}, {3, 51.0}};  // the object the digits touched
  PowerGraspOptions o;
  const PowerGraspResult r = power_grasp(hand, fake_layout(), o);
  EXPECT_TRUE(r.digit_touched[1]);
  EXPECT_TRUE(r.digit_touched[2]);
  EXPECT_FALSE(r.digit_touched[0]);
  EXPECT_FALSE(r.stalled[1]);
  EXPECT_LT(r.encoders[1] / kDeg, 41.0 + 1e-9);
  EXPECT_GE(r.encoders[1] / kDeg, 40.0);
  EXPECT_GT(r.encoders[0] / kDeg, 88.0);  // the thumb closed freely, to its stall near the limit
  EXPECT_TRUE(r.object_held);
}

TEST(PowerGrasp, PalmTouchIsTheReflexTriggerAndOptionsAreChecked) {
  FakeHand hand;
  EXPECT_FALSE(hand_touched(hand, fake_layout(), 0.05));
  hand.palm = 0.2;
  EXPECT_TRUE(hand_touched(hand, fake_layout(), 0.05));
  PowerGraspOptions o;
  o.gain = 0.0;
  EXPECT_EQ(o.validate(), "PowerGraspOptions: gain must be > 0, got 0");
  EXPECT_THROW(power_grasp(hand, fake_layout(), o), core::InternalError);
  HandLayout bad = fake_layout();
  bad.grasp_joints.push_back(7);
  bad.digit_sensors.push_back({"x"});
  EXPECT_THROW(power_grasp(hand, bad, {}), core::InternalError);
  bad = fake_layout();
  bad.digit_sensors.pop_back();
  EXPECT_THROW(power_grasp(hand, bad, {}), core::InternalError);
}

TEST(PowerGrasp, ClosureOfLimitsIsZeroAndHundred) {
  const Eigen::VectorXd lo = Eigen::Vector2d(0.0, 0.2), hi = Eigen::Vector2d(1.0, 1.2);
  EXPECT_DOUBLE_EQ(closure_percent(lo, lo, hi), 0.0);
  EXPECT_DOUBLE_EQ(closure_percent(hi, lo, hi), 100.0);
  EXPECT_DOUBLE_EQ(closure_percent(Eigen::Vector2d(0.5, 0.2), lo, hi), 25.0);
}

}  // namespace
}  // namespace ontogeny::learning::grasping
