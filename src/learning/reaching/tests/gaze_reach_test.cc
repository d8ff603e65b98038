// The gaze half of Alg. 1 against closed forms: where the hand is an affine function of the gaze,
// the V links give back the place of any thing fixated among them exactly; too few links, or
// links at another vergence, give none.
#include "learning/reaching/gaze_reach.h"

#include <gtest/gtest.h>

#include <random>

#include "core/check.h"

namespace ontogeny::learning::reaching {
namespace {

// An affine world: the hand's place in K as a function of (yaw, pitch, vergence), degrees.
Eigen::Vector3d affine_place(const Gaze& g) {
  return Eigen::Vector3d(0.25 + 0.002 * g.yaw_deg - 0.004 * g.vergence_deg,
                         0.004 * g.yaw_deg + 0.0005 * g.pitch_deg,
                         0.05 + 0.003 * g.pitch_deg + 0.001 * g.vergence_deg);
}

GazeReach learned_patch(std::mt19937_64& rng, int links) {
  GazeReach learner;
  std::uniform_real_distribution<double> yaw(-10, 10), pitch(-20, 0), verg(8, 12);
  for (int i = 0; i < links; ++i) {
    const Gaze g{yaw(rng), pitch(rng), verg(rng)};
    learner.learn(g, affine_place(g), Eigen::VectorXd::Constant(6, i));
  }
  return learner;
}

TEST(GazeReach, AnAffineWorldIsRecoveredExactlyAmongTheLinks) {
  std::mt19937_64 rng(4);
  const GazeReach learner = learned_patch(rng, 400);
  EXPECT_GT(learner.v_pop(), 10);
  EXPECT_EQ(learner.links(), 400);
  std::uniform_real_distribution<double> yaw(-8, 8), pitch(-18, -2), verg(9, 11);
  for (int i = 0; i < 50; ++i) {
    const Gaze g{yaw(rng), pitch(rng), verg(rng)};
    const auto e = learner.estimate(g);
    ASSERT_TRUE(e.has_value());
    EXPECT_GE(e->samples, 3);
    EXPECT_LT((e->k - affine_place(g)).norm(), 1e-9);
  }
}

TEST(GazeReach, NoEstimateFromTooFewLinksOrAnotherVergence) {
  std::mt19937_64 rng(5);
  const GazeReach learner = learned_patch(rng, 400);
  EXPECT_FALSE(learner.estimate({40.0, -10.0, 10.0}).has_value());  // no V field near
  EXPECT_FALSE(learner.estimate({0.0, -10.0, 20.0}).has_value());   // vergence 8 off
  GazeReach sparse;
  sparse.learn({0, 0, 10}, Eigen::Vector3d(0.2, 0, 0), Eigen::VectorXd::Zero(6));
  sparse.learn({1, 0, 10}, Eigen::Vector3d(0.2, 0.01, 0), Eigen::VectorXd::Zero(6));
  EXPECT_FALSE(sparse.estimate({0.5, 0, 10}).has_value());  // 2 links, 3 needed
  sparse.learn({0, 1, 10}, Eigen::Vector3d(0.2, 0, 0.01), Eigen::VectorXd::Zero(6));
  EXPECT_TRUE(sparse.estimate({0.5, 0, 10}).has_value());
}

TEST(GazeReach, WhereToLookForTheHandIsTheNearestLinkWithinTheRadius) {
  GazeReach learner;
  learner.learn({0, 0, 10}, Eigen::Vector3d(0.2, 0.1, 0.0), Eigen::VectorXd::Constant(6, 1));
  learner.learn({5, 0, 10}, Eigen::Vector3d(0.2, 0.2, 0.0), Eigen::VectorXd::Constant(6, 2));
  EXPECT_DOUBLE_EQ((*learner.head_near(Eigen::Vector3d(0.2, 0.17, 0.0), 0.05))[0], 2.0);
  EXPECT_DOUBLE_EQ((*learner.head_near(Eigen::Vector3d(0.2, 0.13, 0.0), 0.05))[0], 1.0);
  EXPECT_FALSE(learner.head_near(Eigen::Vector3d(0.4, 0.1, 0.0), 0.05).has_value());
  // The same link's gaze: where the hand is expected to be seen.
  EXPECT_DOUBLE_EQ(learner.gaze_near(Eigen::Vector3d(0.2, 0.17, 0.0), 0.05)->yaw_deg, 5.0);
  EXPECT_DOUBLE_EQ(learner.gaze_near(Eigen::Vector3d(0.2, 0.13, 0.0), 0.05)->yaw_deg, 0.0);
  EXPECT_FALSE(learner.gaze_near(Eigen::Vector3d(0.4, 0.1, 0.0), 0.05).has_value());
}

TEST(GazeReach, MisuseIsAFailedCheck) {
  GazeReachOptions bad;
  bad.v_radius_deg = 0;
  EXPECT_THROW(GazeReach{bad}, core::InternalError);
  GazeReach learner;
  EXPECT_THROW(learner.learn({NAN, 0, 0}, Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(6)),
               core::InternalError);
}

}  // namespace
}  // namespace ontogeny::learning::reaching
