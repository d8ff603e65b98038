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
