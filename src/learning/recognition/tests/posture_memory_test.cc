// The posture memory: meanGrippersInPerc in closed form, habituation at exactly the fifth grasp,
// posture fields at the radius, and Alg. 2's result taken in radians.
#include "learning/recognition/posture_memory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/check.h"

namespace ontogeny::learning::recognition {
namespace {

TEST(PostureMemory, MeanClosureAndHabituation) {
  PostureMemory m(8);  // 5 grasps to habituate
  EXPECT_FALSE(m.mean_closure(0).has_value());
  const double closures[] = {97.0, 96.0, 98.5, 97.5, 96.0};  // mean 485 / 5 = 97
  for (int k = 0; k < 5; ++k) {
    EXPECT_FALSE(m.habituated(0)) << k;
    m.add(0, Eigen::VectorXd::Constant(8, 40.0 + k), closures[k]);
  }
  EXPECT_TRUE(m.habituated(0));
  EXPECT_EQ(m.grasps(0), 5);
  EXPECT_DOUBLE_EQ(*m.mean_closure(0), 97.0);
  EXPECT_EQ(m.grasps(1), 0);
  EXPECT_FALSE(m.habituated(1));
}

TEST(PostureMemory, PosturesWithinTheRadiusShareAField) {
  PostureMemory m(2);  // radius 10 deg
  const int a = m.add(0, Eigen::Vector2d(10, 10), 50);
  const int b = m.add(1, Eigen::Vector2d(16, 18), 50);  // 10 deg away: within
  const int c = m.add(1, Eigen::Vector2d(30, 10), 50);  // 20 deg away: a new field
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(m.postures().size(), 2);
  EXPECT_EQ(m.of(1).size(), 2u);
  EXPECT_THROW(m.add(0, Eigen::Vector3d(1, 2, 3), 50), core::InternalError);
  EXPECT_EQ(m.to_json()["grasps"]["1"].size(), 2u);
}

TEST(PostureMemory, TakesAlgorithmTwosResultInRadians) {
  PostureMemory m(2);
  grasping::PowerGraspResult g;
  g.encoders = Eigen::Vector2d(M_PI / 2, M_PI / 4);  // 90 and 45 deg
  g.closure_percent = 77.0;
  const int field = m.add(3, g);
  EXPECT_TRUE(m.postures().field(field).centre.isApprox(Eigen::Vector2d(90, 45)));
  EXPECT_DOUBLE_EQ(*m.mean_closure(3), 77.0);
}

TEST(PostureMemory, RoundTripsThroughJson) {
  PostureMemory m(3);
  m.add(0, Eigen::Vector3d(10, 20, 30), 55.0);
  m.add(0, Eigen::Vector3d(12, 20, 30), 57.0);
  m.add(4, Eigen::Vector3d(60, 70, 80), 97.0);
  const PostureMemory back = PostureMemory::from_json(m.to_json());
  EXPECT_EQ(back.to_json(), m.to_json());
  EXPECT_DOUBLE_EQ(*back.mean_closure(0), 56.0);
  EXPECT_EQ(back.postures().size(), 2);
  EXPECT_THROW(PostureMemory::from_json(nlohmann::json::array()), core::InternalError);
}

}  // namespace
}  // namespace ontogeny::learning::recognition
