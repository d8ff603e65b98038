#include "learning/handeye/movement_targets.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace ontogeny::learning::handeye {
namespace {

const Eigen::Vector2d kLower(-1.3, 0.0), kUpper(1.3, 2.3);

core::FieldMap hsm() { return core::FieldMap::grid("HSM", kLower, kUpper, {10, 10}, 1.5); }

TEST(FieldTour, EveryPassVisitsEveryFieldOnceInsideItsCell) {
  const core::FieldMap map = hsm();
  FieldTour tour(map, kLower, kUpper, 1.0);
  std::mt19937_64 rng(4);
  std::vector<std::vector<int>> passes(3);
  for (auto& pass : passes) {
    for (int i = 0; i < map.capacity(); ++i) {
      const Eigen::VectorXd q = tour.next(rng);
      // In range, and the field drawn is the target's own (nearest) field.
      EXPECT_TRUE((q.array() >= kLower.array()).all() && (q.array() <= kUpper.array()).all());
      EXPECT_EQ(map.nearest(q), tour.last_field());
      pass.push_back(tour.last_field());
    }
    EXPECT_EQ(std::set<int>(pass.begin(), pass.end()).size(),
              static_cast<std::size_t>(map.capacity()));
  }
  EXPECT_EQ(tour.passes(), 3);
  // Reshuffled per pass: the orders differ.
  EXPECT_NE(passes[0], passes[1]);
  EXPECT_NE(passes[1], passes[2]);
}

TEST(FieldTour, JitterSetsTheSpreadAroundTheCentre) {
  const core::FieldMap map = hsm();
  std::mt19937_64 rng(8);
  FieldTour exact(map, kLower, kUpper, 0.0);
  for (int i = 0; i < 50; ++i) {
    const Eigen::VectorXd q = exact.next(rng);
    EXPECT_NEAR((q - map.to_raw_units(map.field(exact.last_field()).centre)).norm(), 0.0, 1e-12);
  }
  // Jitter 0.5: within a quarter cell of the centre in each joint, and spread over it.
  FieldTour half(map, kLower, kUpper, 0.5);
  double widest = 0.0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::VectorXd q = half.next(rng);
    const Eigen::VectorXd off =
        map.to_map_units(q) - map.field(half.last_field()).centre;  // in cells
    EXPECT_LE(off.cwiseAbs().maxCoeff(), 0.25 + 1e-12);
    widest = std::max(widest, off.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(widest, 0.2);
}

TEST(UniformJointTarget, KeepsTheMarginClear) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 200; ++i) {
    const Eigen::VectorXd q = uniform_joint_target(kLower, kUpper, 0.1, rng);
    const Eigen::Array2d span = (kUpper - kLower).array();
    EXPECT_TRUE((q.array() >= kLower.array() + 0.1 * span).all());
    EXPECT_TRUE((q.array() <= kUpper.array() - 0.1 * span).all());
  }
}

}  // namespace
}  // namespace ontogeny::learning::handeye
