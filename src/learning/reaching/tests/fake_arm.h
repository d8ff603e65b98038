#pragma once
// Test support for the reaching learners: a physics-free iCub left arm.

#include <numbers>

#include "body/testing/slewing_joints.h"

namespace ontogeny::learning::reaching::testing {

// A physics-free iCub left arm (body::testing::SlewingJointsBody, so fast that every joint is
// where it was told at each tick): each joint moves at exactly its commanded velocity, held until
// the next command, stopping at its limits (the iCub's, sim/icub_platform.h), and reaches a
// position command within a tick.
class FakeArm : public body::testing::SlewingJointsBody {
 public:
  FakeArm() {
    constexpr double kDeg = std::numbers::pi / 180.0;
    body::JointGroupInfo info;
    info.name = "left_arm";
    info.joints = {"sp", "sr", "sy", "el", "wp", "wpi", "wy"};
    info.lower = (Eigen::VectorXd(7) << -95.5, 0, -37, 5.5, -50, -65, -25).finished() * kDeg;
    info.upper = (Eigen::VectorXd(7) << 5, 160.8, 100, 106, 50, 10, 25).finished() * kDeg;
    const Eigen::VectorXd home =
        (Eigen::VectorXd(7) << -30, 15, 0, 60, 0, 0, 0).finished() * kDeg;
    add_group(std::move(info), 1e9, home);
  }
};

}  // namespace ontogeny::learning::reaching::testing
