// Paper 000's arm forward kinematics (learning/reaching/arm_kinematics.h) against the simulator.
#include "learning/reaching/arm_kinematics.h"

#include <gtest/gtest.h>

#include <random>

#include "sim/icub_platform.h"

namespace ontogeny::learning::reaching {
namespace {

namespace n = sim::icub_names;

ArmGeometry icub_arm(bool left, double scale) {
  ArmGeometry g;
  g.left = left;
  g.upper_arm = sim::kIcubUpperArmLength * scale;
  g.forearm = sim::kIcubForearmLength * scale;
  return g;
}

// Over 200 random postures of each arm (all 7 joints within their ranges), at three arm
// lengths, the hand point is the model's hand-centre site in the torso frame within 1 mm.
TEST(ArmKinematics, MatchesTheSimulatorsHandCentre) {
  std::mt19937_64 rng(5);
  for (const double scale : {0.8, 1.0, 1.2}) {
    sim::IcubPlatformParams p;
    p.arm_link_scale = scale;
    auto body = sim::make_icub_platform(p);
    for (const bool left : {true, false}) {
      const char* group = left ? n::kLeftArm : n::kRightArm;
      const ArmKinematics fk(icub_arm(left, scale));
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

}  // namespace
}  // namespace ontogeny::learning::reaching
