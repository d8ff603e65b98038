#include "learning/scaffolding/first_touch.h"

#include <gtest/gtest.h>

#include "core/check.h"

namespace ontogeny::learning::scaffolding {
namespace {

// A 10 x 10 patch of object points 5 mm apart in the plane z = 0.
std::vector<Eigen::Vector3d> patch() {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) p.emplace_back(0.005 * i, 0.005 * j, 0.0);
  }
  return p;
}

TEST(FirstTouch, NeedsEnoughPointsForLongEnough) {
  FirstTouchDetector d;  // 2 cm, 15 points, 300 ms
  const auto object = patch();
  const std::vector<Eigen::Vector3d> far = {{0.0, 0.0, 0.5}};
  const std::vector<Eigen::Vector3d> near = {{0.02, 0.02, 0.01}};
  double t = 0.0;
  EXPECT_FALSE(d.update(t, object, far));
  // Near for 0.25 s, then away: no touch (the run is broken).
  for (; t < 0.25; t += 0.05) EXPECT_FALSE(d.update(t, object, near));
  EXPECT_FALSE(d.update(t, object, far));
  // Near again: established exactly 0.3 s after the run began.
  const double start = t += 0.05;
  bool fired = false;
  for (; t < start + 0.5 && !fired; t += 0.05) fired = d.update(t, object, near);
  ASSERT_TRUE(fired);
  EXPECT_NEAR(*d.touch_time(), start, 1e-12);
  EXPECT_NEAR(t - 0.05 - start, 0.3, 1e-9);
  // The stored points are exactly those within 2 cm of the joint.
  int expected = 0;
  for (const auto& p : object) expected += (p - near[0]).norm() <= 0.02;
  EXPECT_GE(expected, 15);
  EXPECT_EQ(static_cast<int>(d.touched_points().size()), expected);
  // Only the first touch counts.
  EXPECT_FALSE(d.update(t + 1.0, object, {{0.0, 0.0, 0.0}}));
  EXPECT_EQ(static_cast<int>(d.touched_points().size()), expected);
}

TEST(FirstTouch, AGrazeWithTooFewPointsIsNoTouch) {
  FirstTouchDetector d;
  const auto object = patch();
  // At the patch's corner, 1.5 cm out of its plane: only a few points lie within 2 cm.
  const std::vector<Eigen::Vector3d> graze = {{-0.005, -0.005, 0.015}};
  for (double t = 0.0; t < 1.0; t += 0.05) EXPECT_FALSE(d.update(t, object, graze));
  EXPECT_FALSE(d.touched());
  EXPECT_THROW(FirstTouchDetector(FirstTouchOptions{0.0, 15, 0.3}), core::InternalError);
}

}  // namespace
}  // namespace ontogeny::learning::scaffolding
