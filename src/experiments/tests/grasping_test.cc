// Paper 000's power grasp (Alg. 2) on the iCub platform's hand.
#include <gtest/gtest.h>

#include <iostream>
#include <memory>
#include <numbers>

#include "experiments/grasping/icub_hand.h"
#include "learning/grasping/power_grasp.h"
#include "learning/reaching/reflexes.h"
#include "sim/icub_platform.h"
#include "sim/model_template.h"
#include "sim/object_file.h"

namespace ontogeny::experiments::grasping {
namespace {

namespace n = sim::icub_names;
using learning::grasping::power_grasp;
using learning::grasping::PowerGraspResult;

// Nothing in the hand: every grasp joint closes to within the stall test's ~2 deg of its limit,
// untouched (the hand's own geoms do not collide with each other), and the hand is closed.
TEST(IcubPowerGrasp, AFreeCloseClosesTheHand) {
  for (const bool right : {true, false}) {
    auto body = sim::make_icub_platform();
    const PowerGraspResult r = power_grasp(*body, icub_hand_layout(right), {});
    EXPECT_FALSE(r.timed_out);
    EXPECT_FALSE(r.object_held);
    EXPECT_GE(r.closure_percent, 95.0) << (right ? "right" : "left");
    for (bool t : r.digit_touched) EXPECT_FALSE(t);
  }
}

// The ball held in the right palm, its centre 23 mm out from the palm face (radius 25 mm: 2 mm
// into it) and 2 cm towards the fingers, on a platform stepped at `timestep`; its body frame is
// at its base, 25 mm below the centre.
std::unique_ptr<sim::MujocoBody> platform_with_ball_in_palm(double timestep) {
  sim::IcubPlatformParams p;
  p.timestep = timestep;
  p.objects = {sim::load_object_file(sim::models_dir() / "icub" / "toys" / "ball.xml")};
  auto body = sim::make_icub_platform(p);
  const Eigen::Matrix3d R_WH = body->world().site_rotation(n::kRightPalmSite);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d centre =
      body->world().site_position(n::kRightPalmSite) + R_WH * Eigen::Vector3d(0.0, 0.023, -0.02);
  X.translation() = centre - Eigen::Vector3d(0.0, 0.0, 0.025);
  body->world().set_mocap_pose("ball", X);
  return body;
}

// A toy held in the palm: the palm feels it (the reflex's trigger), the digits stop on it, and
// the closure is well short of a free close. (Whether a sensor still reads the toy at the end,
// `object_held`, is left to the experiment's held fraction: the squeezing fingers push the
// compliant arm, and the palm, off a toy the experimenter holds still.)
TEST(IcubPowerGrasp, ABallInThePalmSetsOffTheReflexAndStopsTheFingers) {
  sim::IcubPlatformParams defaults;
  auto body = platform_with_ball_in_palm(defaults.timestep);
  const auto hand = icub_hand_layout(true);
  body->advance(0.05);
  EXPECT_TRUE(learning::grasping::hand_touched(*body, hand, 0.05));
  const PowerGraspResult r = power_grasp(*body, hand, {});
  int touched = 0;
  for (bool t : r.digit_touched) touched += t ? 1 : 0;
  EXPECT_GE(touched, 2);
  EXPECT_LT(r.closure_percent, 85.0);
  EXPECT_GT(r.closure_percent, 30.0);
}

// The physics step against a 1 ms reference, with contacts: the same grasp of the ball ends in
// the same posture at 2 ms and 5 ms (the check behind the study's 5 ms step,
// docs/performance.md): every joint within 3 deg and the closure within a point (measured:
// 0.02 and 0.07 deg).
TEST(IcubPowerGrasp, TheGraspOfABallConvergesInTheTimestep) {
  auto grasp_at = [](double timestep) {
    auto body = platform_with_ball_in_palm(timestep);
    body->advance(0.05);
    return power_grasp(*body, icub_hand_layout(true), {});
  };
  const PowerGraspResult reference = grasp_at(0.001);
  for (const double timestep : {0.002, 0.005}) {
    const PowerGraspResult r = grasp_at(timestep);
    const double gap_deg =
        (r.encoders - reference.encoders).cwiseAbs().maxCoeff() * 180 / std::numbers::pi;
    std::cout << timestep << " s: closure " << r.closure_percent << " % against "
              << reference.closure_percent << " %, largest joint gap " << gap_deg << " deg\n";
    EXPECT_NEAR(r.closure_percent, reference.closure_percent, 1.0) << timestep;
    EXPECT_LT(gap_deg, 3.0) << timestep;
    EXPECT_EQ(r.digit_touched, reference.digit_touched) << timestep;
  }
}

// Table II's fisting hand on the platform's right hand: half a 2 s cycle to 80 % closes the grasp
// joints to within 5 points of it (the servos lag their set-points), and a whole cycle leaves
// the hand open (after half a second for the servos to catch up).
TEST(IcubHandCycle, TheHandClosesToTheFistAndOpensAgain) {
  const learning::grasping::HandLayout hand = icub_hand_layout(true);
  for (const double seconds : {1.0, 2.0}) {
    auto body = sim::make_icub_platform();
    const body::JointGroupInfo& info = body->joint_group(hand.group);
    const learning::reaching::HandCycle cycle(info, hand.grasp_joints, 0.8, 2.0);
    const Eigen::VectorXd arm = body->joint_positions(n::kRightArm);
    learning::reaching::minimum_jerk_move(*body, n::kRightArm, arm, seconds, &cycle);
    if (seconds == 2.0) learning::reaching::minimum_jerk_move(*body, n::kRightArm, arm, 0.5);
    const double closure = learning::grasping::hand_closure_percent(*body, hand);
    if (seconds == 1.0) {
      EXPECT_NEAR(closure, 80.0, 5.0);
    } else {
      EXPECT_LT(closure, 2.0);
    }
  }
}

}  // namespace
}  // namespace ontogeny::experiments::grasping
