// Paper 000's arm forward kinematics (learning/reaching/arm_kinematics.h) against the simulator.
#include "learning/reaching/arm_kinematics.h"

#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "learning/reaching/reach_learner.h"
#include "sim/icub_platform.h"

namespace ontogeny::learning::reaching {
namespace {

namespace n = sim::icub_names;

ArmGeometry icub_arm(bool left, double scale, double upper_arm = sim::kIcubUpperArmLength,
                     double forearm = sim::kIcubForearmLength) {
  ArmGeometry g;
  g.left = left;
  g.upper_arm = upper_arm * scale;
  g.forearm = forearm * scale;
  return g;
}

// Over 200 random postures of each arm (all 7 joints within their ranges), at three arm scales
// and with a longer upper arm and a shorter forearm (robot.upper_arm_length, forearm_length),
// the hand point is the model's hand-centre site in the torso frame within 1 mm.
TEST(ArmKinematics, MatchesTheSimulatorsHandCentre) {
  std::mt19937_64 rng(5);
  struct Morphology {
    double scale, upper_arm, forearm;
  };
  for (const Morphology m : {Morphology{0.8, sim::kIcubUpperArmLength, sim::kIcubForearmLength},
                             Morphology{1.0, sim::kIcubUpperArmLength, sim::kIcubForearmLength},
                             Morphology{1.2, sim::kIcubUpperArmLength, sim::kIcubForearmLength},
                             Morphology{1.0, 0.2, 0.11}}) {
    const double scale = m.scale;
    sim::IcubPlatformParams p;
    p.arm_link_scale = scale;
    p.upper_arm_length = m.upper_arm;
    p.forearm_length = m.forearm;
    auto body = sim::make_icub_platform(p);
    for (const bool left : {true, false}) {
      const char* group = left ? n::kLeftArm : n::kRightArm;
      const ArmKinematics fk(icub_arm(left, scale, m.upper_arm, m.forearm));
      const auto& info = body->joint_group(group);
      double worst = 0.0;
      for (int i = 0; i < 200; ++i) {
        Eigen::VectorXd q(7);
        for (int j = 0; j < 7; ++j) {
          q[j] = std::uniform_real_distribution<double>(info.lower[j], info.upper[j])(rng);
        }
        body->world().set_joint_positions(group, q);
        const Eigen::Vector3d site =
            body->world().site_position(left ? n::kLeftHandSite : n::kRightHandSite) -
            Eigen::Vector3d(0.0, 0.0, sim::kIcubWaistHeight);
        worst = std::max(worst, (fk.hand_point(q) - site).norm());
      }
      EXPECT_LT(worst, 1e-3) << (left ? "left" : "right") << " arm at scale " << scale;
    }
  }
}

// Which part of its hand a look fixates, against closed forms: a line of sight across the
// hand's axis at right angles through the point 5 cm from the wrist finds that point (miss 0);
// the same line moved 2 cm along the axis's normal misses by 2 cm; one aimed past the
// fingertips finds the fingertip end of the axis.
TEST(ArmKinematics, FixatedHandPointIsTheAxisPointNearestTheLineOfSight) {
  const ArmKinematics fk(icub_arm(true, 1.0));
  Eigen::VectorXd q(7);
  q << -0.6, 0.4, 0.2, 1.1, 0.3, -0.2, 0.1;
  const Eigen::Isometry3d W = fk.wrist_frame(q);
  const Eigen::Vector3d along = -W.linear().col(2), across = W.linear().col(0),
                        normal = W.linear().col(1);
  const Eigen::Vector3d at5 = W.translation() + 0.05 * along;
  const Eigen::Vector3d eye = at5 - 0.3 * across;
  const FixatedHandPoint hit = fk.fixated_hand_point(q, eye, across);
  EXPECT_LT((hit.point - at5).norm(), 1e-9);
  EXPECT_NEAR(hit.miss_m, 0.0, 1e-9);
  const FixatedHandPoint off = fk.fixated_hand_point(q, eye + 0.02 * normal, across);
  EXPECT_LT((off.point - at5).norm(), 1e-9);
  EXPECT_NEAR(off.miss_m, 0.02, 1e-9);
  const Eigen::Vector3d beyond = W.translation() + 0.2 * along;
  const FixatedHandPoint past = fk.fixated_hand_point(q, beyond - 0.3 * across, across);
  EXPECT_LT((past.point - (W.translation() + fk.geometry().hand_length * along)).norm(), 1e-9);
  EXPECT_NEAR(past.miss_m, 0.2 - fk.geometry().hand_length, 1e-9);
  // The hand point is the wrist frame's point hand_offset down the axis.
  EXPECT_LT((fk.hand_point(q) - (W.translation() + fk.geometry().hand_offset * along)).norm(),
            1e-12);
}

// The left eye's frame (a Body frame: the robot's head kinematics) looks along its +x: a point
// ahead on that line projects to the left image's centre, whatever the neck and the eyes' tilt.
TEST(IcubEyeFrame, ItsXAxisIsTheLeftCamerasLineOfSight) {
  auto body = sim::make_icub_platform();
  std::mt19937_64 rng(3);
  const auto& neck = body->joint_group(n::kNeck);
  for (int i = 0; i < 20; ++i) {
    Eigen::VectorXd q(3);
    for (int j = 0; j < 3; ++j) {
      q[j] = std::uniform_real_distribution<double>(0.7 * neck.lower[j], 0.7 * neck.upper[j])(rng);
    }
    body->world().set_joint_positions(n::kNeck, q);
    Eigen::VectorXd eyes = body->joint_positions(n::kEyes);
    eyes[0] = std::uniform_real_distribution<double>(-0.4, 0.2)(rng);  // the tilt
    body->world().set_joint_positions(n::kEyes, eyes);
    const Eigen::Isometry3d eye = body->frame_pose(n::kLeftEyeSite);
    const auto px = body->world().project_to_pixels(n::kLeftCamera,
                                                    eye.translation() + 0.4 * eye.linear().col(0));
    ASSERT_TRUE(px.has_value());
    const body::CameraIntrinsics c = body->camera_intrinsics(n::kLeftCamera);
    EXPECT_LT((*px - Eigen::Vector2d(c.cx, c.cy)).norm(), 0.5) << "posture " << i;
  }
}

// On the platform, with physics: 30 movements of each arm to random targets of its box (some
// below the table top, where the table stops the hand) run without a PhysicsError, and the
// learner's hand point stays the site's.
TEST(ReachLearnerOnTheIcub, MovementsAgainstTheTableRunAndTheHandPointHolds) {
  auto body = sim::make_icub_platform();
  std::mt19937_64 rng(8);
  for (const bool left : {true, false}) {
    ReachLearner learner(ArmKinematics(icub_arm(left, 1.0)), left ? n::kLeftArm : n::kRightArm);
    int reached = 0;
    for (int i = 0; i < 30; ++i) {
      const ReachMove m =
          learner.move(*body, learner.random_target(rng), MovementType::kVisual, rng);
      reached += m.reached ? 1 : 0;
      const Eigen::Vector3d site =
          body->world().site_position(left ? n::kLeftHandSite : n::kRightHandSite) -
          Eigen::Vector3d(0.0, 0.0, sim::kIcubWaistHeight);
      EXPECT_LT((learner.hand(*body) - site).norm(), 1e-3);
    }
    EXPECT_GT(learner.k_pop(), 5);
    std::cout << (left ? "left" : "right") << ": " << reached << " of 30 reached, K_pop "
              << learner.k_pop() << "\n";
  }
}

}  // namespace
}  // namespace ontogeny::learning::reaching
