#include "learning/reaching/reflexes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/check.h"
#include "learning/reaching/tests/fake_arm.h"

namespace ontogeny::learning::reaching {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
using testing::FakeArm;

// 10 000 draws per row of Table II fall, for each kind, within the binomial 99.9 % interval
// (3.29 standard deviations) of the row's share.
TEST(MovementMix, DrawsFollowTableII) {
  std::mt19937_64 rng(11);
  for (const core::ArmMovementMix& row : core::paper000_arm_timeline()) {
    const int n = 10000;
    int counts[3] = {0, 0, 0};
    for (int i = 0; i < n; ++i) ++counts[static_cast<int>(draw_movement(row, rng))];
    const double shares[3] = {row.reflex / 100.0, row.elbow_locked / 100.0, row.visual / 100.0};
    for (int k = 0; k < 3; ++k) {
      const double sd = std::sqrt(n * shares[k] * (1.0 - shares[k]));
      EXPECT_LE(std::abs(counts[k] - n * shares[k]), 3.29 * sd + 1e-9)
          << "weeks " << row.weeks << " kind " << k;
    }
  }
  EXPECT_THROW(draw_movement({"x", 0.0, 0.0, 0.0, "open"}, rng), core::InternalError);
}

// The deck holds every row's shares exactly over each 20 movements, in a shuffled order that
// differs between decks, and starts afresh when the row changes.
TEST(MovementMix, TheDeckHoldsTableIIExactlyOverEveryTwentyCards) {
  std::mt19937_64 rng(12);
  MovementDeck deck(20);
  for (const core::ArmMovementMix& row : core::paper000_arm_timeline()) {
    deck.deal(core::paper000_arm_timeline().front(), rng);  // a partly dealt deck of another row
    std::vector<MovementKind> first;
    for (int d = 0; d < 3; ++d) {
      int counts[3] = {0, 0, 0};
      for (int i = 0; i < 20; ++i) {
        const MovementKind k = deck.deal(row, rng);
        ++counts[static_cast<int>(k)];
        if (d == 0) first.push_back(k);
      }
      EXPECT_EQ(counts[0], std::lround(row.reflex / 5.0)) << row.weeks;
      EXPECT_EQ(counts[1], std::lround(row.elbow_locked / 5.0)) << row.weeks;
      EXPECT_EQ(counts[2], std::lround(row.visual / 5.0)) << row.weeks;
    }
  }
  const core::ArmMovementMix mixed = core::paper000_arm_timeline()[1];  // 60 / 30 / 10
  std::vector<MovementKind> a, b;
  for (int i = 0; i < 20; ++i) a.push_back(deck.deal(mixed, rng));
  for (int i = 0; i < 20; ++i) b.push_back(deck.deal(mixed, rng));
  EXPECT_NE(a, b);  // shuffled anew
  EXPECT_THROW(deck.deal({"x", 0.0, 0.0, 0.0, "open"}, rng), core::InternalError);
}

// Each reach joint goes to the outer 15 % of its span at one end, the shoulder pitch within the
// forward half of its range; the wrist stays; both ends are drawn.
TEST(Reflexes, ExtensionGoesToTheEndsOfTheRanges) {
  FakeArm arm;
  const auto& info = arm.joint_group("left_arm");
  const Eigen::VectorXd q = arm.joint_positions("left_arm");
  std::mt19937_64 rng(12);
  ReflexOptions o;
  int upper[4] = {0, 0, 0, 0};
  for (int i = 0; i < 200; ++i) {
    const Eigen::VectorXd t = extension_reflex_target(info, q, o, rng);
    for (int j = 0; j < 4; ++j) {
      const double lo = info.lower[j],
                   hi = j == 0 ? 0.5 * (info.lower[j] + info.upper[j]) : info.upper[j];
      const double outer = 0.15 * (hi - lo);
      const bool at_upper = t[j] >= hi - outer && t[j] <= hi;
      const bool at_lower = t[j] >= lo && t[j] <= lo + outer;
      EXPECT_TRUE(at_upper || at_lower) << "joint " << j << " at " << t[j] / kDeg << " deg";
      upper[j] += at_upper ? 1 : 0;
    }
    EXPECT_EQ(t.tail<3>(), q.tail<3>());
  }
  for (int j = 0; j < 4; ++j) {
    EXPECT_GT(upper[j], 60) << j;
    EXPECT_LT(upper[j], 140) << j;
  }
}

TEST(Reflexes, AtnrExtendsTheFaceSideArmAndFlexesTheOther) {
  FakeArm arm;
  const auto& info = arm.joint_group("left_arm");
  const Eigen::VectorXd q = arm.joint_positions("left_arm");
  std::mt19937_64 rng(13);
  for (int i = 0; i < 50; ++i) {
    const Eigen::VectorXd extended = atnr_target(info, q, true, {}, rng);
    EXPECT_GE(extended[3] / kDeg, 5.5 - 1e-9);
    EXPECT_LE(extended[3] / kDeg, 20.0 + 1e-9);
    EXPECT_GE(extended[0] / kDeg, -80.0 - 1e-9);
    EXPECT_LE(extended[0] / kDeg, -50.0 + 1e-9);
    const Eigen::VectorXd flexed = atnr_target(info, q, false, {}, rng);
    EXPECT_GE(flexed[3] / kDeg, 80.0 - 1e-9);
    EXPECT_EQ(flexed[0], q[0]);
  }
}

// The minimum-jerk blend: its closed form's ends and midpoint, and a move that ends on target
// with set-points one per control period.
TEST(Reflexes, MinimumJerkMoveFollowsTheClosedForm) {
  const Eigen::Vector2d a(0.0, 1.0), b(1.0, -1.0);
  EXPECT_EQ(minimum_jerk(a, b, 0.0), a);
  EXPECT_EQ(minimum_jerk(a, b, 1.0), b);
  EXPECT_TRUE(minimum_jerk(a, b, 0.5).isApprox(0.5 * (a + b)));
  EXPECT_NEAR(minimum_jerk(a, b, 0.25)[0], 0.103515625, 1e-12);  // 10/64 - 15/256 + 6/1024
  FakeArm arm;
  const Eigen::VectorXd from = arm.joint_positions("left_arm");
  Eigen::VectorXd to = from;
  to[3] += 30.0 * kDeg;
  const double t0 = arm.time();
  minimum_jerk_move(arm, "left_arm", to, 1.5);
  EXPECT_NEAR(arm.time() - t0, 1.5, 1e-9);
  EXPECT_TRUE(arm.joint_positions("left_arm").isApprox(to, 1e-12));
}

// Table II's fisting hand: open at the cycle's ends, its grasp joints at `closure` of their range
// at half time (the other joints open), the way back the mirror of the way there; a reflex move
// with the cycle drives the hand with it, set-point by set-point.
TEST(Reflexes, AFistCycleClosesToItsShareAtHalfTimeAndOpensByTheEnd) {
  body::JointGroupInfo hand;
  hand.name = "hand";
  hand.joints = {"abduction", "a", "b"};
  hand.lower = Eigen::Vector3d(0.0, 0.1, -0.5);
  hand.upper = Eigen::Vector3d(1.0, 1.1, 1.5);
  const HandCycle cycle(hand, {1, 2}, 0.75, 2.0);
  EXPECT_EQ(cycle.posture(0.0), hand.lower);
  EXPECT_EQ(cycle.posture(2.0), hand.lower);
  EXPECT_EQ(cycle.posture(3.0), hand.lower);
  EXPECT_TRUE(cycle.posture(1.0).isApprox(Eigen::Vector3d(0.0, 0.85, 1.0), 1e-12));
  for (const double t : {0.1, 0.4, 0.7}) {
    EXPECT_TRUE(cycle.posture(t).isApprox(cycle.posture(2.0 - t), 1e-12)) << t;
    EXPECT_LT(cycle.posture(t)[1], cycle.posture(t + 0.2)[1]) << t;  // closing
    EXPECT_EQ(cycle.posture(t)[0], 0.0);
  }
  EXPECT_THROW(HandCycle(hand, {1}, 1.5, 2.0), core::InternalError);
  EXPECT_THROW(HandCycle(hand, {3}, 0.5, 2.0), core::InternalError);

  FakeArm arm;
  arm.add_group(hand, 1e9, hand.lower);
  const Eigen::VectorXd to = arm.joint_positions("left_arm");
  minimum_jerk_move(arm, "left_arm", to, 1.0, &cycle);  // the cycle's first half
  EXPECT_TRUE(arm.joint_positions("hand").isApprox(cycle.posture(1.0), 1e-3));
  minimum_jerk_move(arm, "left_arm", to, 2.0, &cycle);  // a whole cycle: the last set-point
  EXPECT_TRUE(arm.joint_positions("hand").isApprox(cycle.posture(1.99), 1e-9));  // one tick early
  EXPECT_LT((arm.joint_positions("hand") - hand.lower).norm(), 1e-4);
}

}  // namespace
}  // namespace ontogeny::learning::reaching
