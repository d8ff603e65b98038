#include "learning/scaffolding/force_guidance.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/check.h"

namespace ontogeny::learning::scaffolding {
namespace {

Eigen::Matrix3d some_hand_frame() {
  return (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
}

TEST(ForceGuidance, PushIsTakenToTheWorldFrameAndScaled) {
  const Eigen::Matrix3d H = some_hand_frame();
  GuidanceGains g;
  const Eigen::Vector3d f(1.0, -2.0, 0.5);
  const HandMotion m = hand_motion(H, f, Eigen::Vector3d::Zero(), g);
  EXPECT_TRUE(m.f_glob.isApprox(f.x() * H.col(0) + f.y() * H.col(1) + f.z() * H.col(2)));
  EXPECT_TRUE(m.dp.isApprox(g.k_p * m.f_glob));
  EXPECT_NEAR(m.dh_z.norm(), 0.0, 1e-15);  // no moment, no turn
}

TEST(ForceGuidance, TwistAboutTheHandAxesTurnsTheFingerDirection) {
  // Closed form: rotating the hand by a about its own x axis takes h_z to
  // cos(a) h_z - sin(a) h_y; about its own z axis leaves h_z alone.
  const Eigen::Matrix3d H = some_hand_frame();
  GuidanceGains g;
  g.k_theta = 1.0;
  const double a = 0.1;
  const HandMotion about_x = hand_motion(H, Eigen::Vector3d::Zero(), Eigen::Vector3d(a, 0, 0), g);
  EXPECT_TRUE(
      about_x.dh_z.isApprox(std::cos(a) * H.col(2) - std::sin(a) * H.col(1) - H.col(2), 1e-12));
  const HandMotion about_z = hand_motion(H, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, a), g);
  EXPECT_NEAR(about_z.dh_z.norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(about_z.dtheta.z(), a);
}

TEST(ForceGuidance, JointStepFollowsThePushAndTurnsTheLastJointDirectly) {
  // For any Jacobian, J^T e is a descent direction: the hand moves along the requested
  // [dp; dh_z] to first order (its dot product with J dq is |J^T e|^2 >= 0).
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  GuidanceGains g;
  g.max_step = 10.0;  // no clipping here
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::MatrixXd Jp(3, 7), Jh(3, 7);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 7; ++j) {
        Jp(i, j) = n(rng);
        Jh(i, j) = n(rng);
      }
    }
    Jp.col(6).setZero();  // the last joint turns about h_z: no effect on p or h_z
    Jh.col(6).setZero();
    const HandMotion m = hand_motion(some_hand_frame(), Eigen::Vector3d(n(rng), n(rng), n(rng)),
                                     Eigen::Vector3d(n(rng), n(rng), n(rng)), g);
    const Eigen::VectorXd dq = joint_step(Jp, Jh, m, g);
    Eigen::VectorXd task(6);
    task << m.dp, m.dh_z;
    Eigen::MatrixXd J(6, 7);
    J << Jp, Jh;
    EXPECT_GT(task.dot(J * dq), 0.0);
    EXPECT_DOUBLE_EQ(dq[6], g.k_z * m.dtheta.z());
  }
}

TEST(ForceGuidance, StepsAreClippedAndBadJacobiansRejected) {
  GuidanceGains g;
  g.max_step = 0.01;
  const HandMotion m = hand_motion(Eigen::Matrix3d::Identity(), Eigen::Vector3d(100, 0, 0),
                                   Eigen::Vector3d(0, 0, 5), g);
  const Eigen::MatrixXd Jp = Eigen::MatrixXd::Ones(3, 4), Jh = Eigen::MatrixXd::Zero(3, 4);
  const Eigen::VectorXd dq = joint_step(Jp, Jh, m, g);
  EXPECT_LE(dq.cwiseAbs().maxCoeff(), 0.01);
  EXPECT_THROW(joint_step(Eigen::MatrixXd::Ones(2, 4), Jh, m, g), core::InternalError);
  EXPECT_THROW(joint_step(Jp, Eigen::MatrixXd::Ones(3, 5), m, g), core::InternalError);
}

}  // namespace
}  // namespace ontogeny::learning::scaffolding
