// Paper 000's power grasp (Alg. 2) on the iCub platform's hand.
#include <gtest/gtest.h>

#include "experiments/grasping/icub_hand.h"
#include "learning/grasping/power_grasp.h"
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

// A toy held in the palm: the palm feels it (the reflex's trigger), the digits stop on it, and
// the closure is well short of a free close. (Whether a sensor still reads the toy at the end,
// `object_held`, is left to the experiment's held fraction: the squeezing fingers push the
// compliant arm, and the palm, off a toy the experimenter holds still.)
TEST(IcubPowerGrasp, ABallInThePalmSetsOffTheReflexAndStopsTheFingers) {
  sim::IcubPlatformParams p;
  p.objects = {sim::load_object_file(sim::models_dir() / "icub" / "toys" / "ball.xml")};
  auto body = sim::make_icub_platform(p);
  const auto hand = icub_hand_layout(true);
  EXPECT_FALSE(learning::grasping::hand_touched(*body, hand, 0.05));
  const Eigen::Matrix3d R_WH = body->world().site_rotation(n::kRightPalmSite);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  // The ball's centre 23 mm out from the palm face (radius 25 mm: 2 mm into it), 2 cm towards
  // the fingers; its body frame is at its base, 25 mm below the centre.
  const Eigen::Vector3d centre =
      body->world().site_position(n::kRightPalmSite) + R_WH * Eigen::Vector3d(0.0, 0.023, -0.02);
  X.translation() = centre - Eigen::Vector3d(0.0, 0.0, 0.025);
  body->world().set_mocap_pose("ball", X);
  body->advance(0.05);
  EXPECT_TRUE(learning::grasping::hand_touched(*body, hand, 0.05));
  const PowerGraspResult r = power_grasp(*body, hand, {});
  int touched = 0;
  for (bool t : r.digit_touched) touched += t ? 1 : 0;
  EXPECT_GE(touched, 2);
  EXPECT_LT(r.closure_percent, 85.0);
  EXPECT_GT(r.closure_percent, 30.0);
}

}  // namespace
}  // namespace ontogeny::experiments::grasping
