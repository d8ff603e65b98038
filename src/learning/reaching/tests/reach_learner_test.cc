#include "learning/reaching/reach_learner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <numbers>
#include <random>

#include "core/check.h"
#include "learning/reaching/tests/fake_arm.h"

namespace ontogeny::learning::reaching {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
using testing::FakeArm;

ArmKinematics left_arm(ArmGeometry g = {}) { return ArmKinematics(g); }

// A target the arm can reach: the hand point of a random posture of the 4 reach joints within
// the part of their ranges that keeps the hand in front of the body (wrist straight).
Eigen::Vector3d reachable_target(std::mt19937_64& rng, const ArmKinematics& arm = left_arm()) {
  auto u = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng) * kDeg;
  };
  const Eigen::Vector4d q(u(-80, -20), u(5, 50), u(-20, 40), u(20, 90));
  return arm.hand_point(q, Eigen::Vector3d::Zero());
}

// With nothing learned every step is a babble (the paper's motor babbling): a fresh learner's
// first step is one, and so is every step of the first movement until its own samples lie near
// the hand and point somewhere; each movement leaves one K and one M field.
TEST(ReachLearner, WithEmptyMapsEveryVelocityIsABabble) {
  std::mt19937_64 rng(1);
  ReachOptions one_step;
  one_step.max_steps = 1;
  one_step.babble_share = 0.0;  // babbles only for want of samples
  for (int trial = 0; trial < 20; ++trial) {
    FakeArm arm;
    ReachLearner fresh(left_arm(), "left_arm", one_step);
    const ReachMove first = fresh.move(arm, reachable_target(rng), MovementType::kVisual, rng);
    ASSERT_EQ(first.steps, 1);
    EXPECT_EQ(first.babbles, 1);
    EXPECT_TRUE(first.new_k_field);
    EXPECT_TRUE(first.new_m_field);
    EXPECT_EQ(fresh.k_pop(), 1);
    EXPECT_EQ(fresh.samples(), 1);
  }
}

// In an elbow-locked movement the elbow keeps its angle exactly, whatever the samples say.
TEST(ReachLearner, TheElbowNeverMovesInElbowLockedMovements) {
  FakeArm arm;
  ReachLearner learner(left_arm(), "left_arm");
  std::mt19937_64 rng(2);
  for (int i = 0; i < 60; ++i) learner.move(arm, reachable_target(rng), MovementType::kVisual, rng);
  for (int i = 0; i < 30; ++i) {
    const double elbow = arm.joint_positions("left_arm")[3];
    const ReachMove m = learner.move(arm, reachable_target(rng), MovementType::kElbowLocked, rng);
    EXPECT_EQ(arm.joint_positions("left_arm")[3], elbow) << "movement " << i;
    EXPECT_GT(m.steps, 0);
  }
}

// From empty maps the K map fills to K_stop = 200 fields, and then learning stops.
TEST(ReachLearner, KPopReachesKStopFromEmptyMapsAndLearningStops) {
  FakeArm arm;
  ReachLearner learner(left_arm(), "left_arm");
  std::mt19937_64 rng(3);
  int movements = 0;
  while (!learner.saturated() && movements < 3000) {
    learner.move(arm, reachable_target(rng), MovementType::kVisual, rng);
    ++movements;
  }
  EXPECT_EQ(learner.k_pop(), 200) << "after " << movements << " movements";
  const int samples = learner.samples();
  const ReachMove m = learner.move(arm, reachable_target(rng), MovementType::kVisual, rng);
  EXPECT_FALSE(m.new_k_field);
  EXPECT_EQ(learner.k_pop(), 200);
  EXPECT_EQ(learner.samples(), samples);
  EXPECT_EQ(learner.k_to_m().size() >= 200, true);
}

// Learning: over 400 movements to reachable targets the final error falls, to within 3 cm (median
// of the last 50), and the reaches take fewer steps; a learner that only babbles (babble_share
// 1), a clearly worse one, ends 20 times further away.
struct Progress {
  double first_error, last_error;  // medians over the first and the last 50 movements
  int first_steps, last_steps;     // totals over them
};
Progress learn(double babble_share, ArmGeometry geometry = {},
               const std::string& velocity_rule = "average",
               const std::string& limit_rule = "resolve") {
  FakeArm arm;
  ReachOptions o;
  o.babble_share = babble_share;
  o.velocity_rule = velocity_rule;
  o.limit_rule = limit_rule;
  const ArmKinematics kinematics = left_arm(geometry);
  ReachLearner learner(kinematics, "left_arm", o);
  std::mt19937_64 rng(4);
  std::vector<double> errors;
  Progress p{0.0, 0.0, 0, 0};
  for (int i = 0; i < 400; ++i) {
    const ReachMove m =
        learner.move(arm, reachable_target(rng, kinematics), MovementType::kVisual, rng);
    errors.push_back(m.error);
    if (i < 50) p.first_steps += m.steps;
    if (i >= 350) p.last_steps += m.steps;
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  p.first_error = median({errors.begin(), errors.begin() + 50});
  p.last_error = median({errors.end() - 50, errors.end()});
  return p;
}

TEST(ReachLearner, ReachErrorFallsWithExperienceAndBeatsBabbling) {
  const Progress p = learn(0.1);
  EXPECT_LT(p.last_error, p.first_error);
  EXPECT_LE(p.last_error, 0.03);
  EXPECT_LT(p.last_steps, p.first_steps);
  // Another morphology (a longer upper arm, a shorter forearm): learning works the same.
  ArmGeometry other;
  other.upper_arm = 0.2;
  other.forearm = 0.11;
  const Progress morphed = learn(0.1, other);
  EXPECT_LE(morphed.last_error, 0.03);
  EXPECT_LT(morphed.last_steps, morphed.first_steps);
  const Progress babbling = learn(1.0);
  EXPECT_GT(babbling.last_error, 20.0 * p.last_error);
  std::cout << "median final error: first 50 " << p.first_error << " m, last 50 " << p.last_error
            << " m (steps " << p.first_steps << " -> " << p.last_steps << "); babbling only "
            << babbling.last_error << " m\n";
}

// The local Jacobian rule (reach.velocity_rule) learns on the same arm as well: its error falls
// to within 3 cm, and babbling ends 20 times further away. With joints at their limits left out
// (reach.limit_rule=resolve) the Jacobian fitted from the first movement's own samples already
// brings the hand within the 1 cm tolerance (the median of the first 50 is 0.9 cm), so there the
// fall is not measurable over movements and the babbler is the comparison; with the limited
// joints zeroed (limit_rule=zero) the error falls too.
TEST(ReachLearner, TheLocalJacobianRuleLearnsTooAndBeatsBabbling) {
  const Progress jacobian = learn(0.1, {}, "local_jacobian");
  EXPECT_LE(jacobian.last_error, 0.03);
  EXPECT_GT(learn(1.0).last_error, 20.0 * jacobian.last_error);
  const Progress zeroed = learn(0.1, {}, "local_jacobian", "zero");
  EXPECT_LT(zeroed.last_error, zeroed.first_error);
  EXPECT_LE(zeroed.last_error, 0.03);
  std::cout << "local Jacobian: median final error of the first and last 50 "
            << jacobian.first_error << ", " << jacobian.last_error << " m (steps "
            << jacobian.first_steps << " -> " << jacobian.last_steps << ")\n";
}

// Closed forms: samples of a linear arm dh = J0 dq give back J0, and the damped inverse with no
// damping moves the hand exactly at d with the least-norm velocity (one in J0's row space); with
// the elbow locked its column is zero and the shoulder's three joints alone fit and move it.
TEST(LocalJacobian, ALinearArmIsFittedExactlyAndInvertedExactly) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  Eigen::Matrix<double, 3, 4> J0;
  for (int i = 0; i < 12; ++i) J0(i / 4, i % 4) = 0.3 * normal(rng);
  std::vector<WeightedSample> samples;
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector4d dq(normal(rng), normal(rng), normal(rng), normal(rng));
    samples.push_back({0.1 + 0.05 * i, 0.01 * dq, J0 * (0.01 * dq)});
  }
  const auto J = fit_local_jacobian(samples, false);
  ASSERT_TRUE(J);
  EXPECT_LT((*J - J0).norm(), 1e-9);
  const Eigen::Vector3d d(0.03, -0.01, 0.02);
  const Eigen::Vector4d v = damped_inverse(*J, d, 0.0);
  EXPECT_LT((J0 * v - d).norm(), 1e-9);
  const Eigen::Vector4d in_row_space = J0.transpose() * (J0 * J0.transpose()).ldlt().solve(J0 * v);
  EXPECT_LT((v - in_row_space).norm(), 1e-9);
  // Damping shortens the step, never turns it away from d.
  const Eigen::Vector4d damped = damped_inverse(*J, d, 0.05);
  EXPECT_LT((J0 * damped).norm(), d.norm());
  EXPECT_GT((J0 * damped).dot(d), 0.0);

  Eigen::Matrix<double, 3, 4> shoulder = J0;
  shoulder.col(3).setZero();
  for (WeightedSample& s : samples) s.dh = shoulder * s.dq;
  const auto locked = fit_local_jacobian(samples, true);
  ASSERT_TRUE(locked);
  EXPECT_LT((*locked - shoulder).norm(), 1e-9);
  EXPECT_EQ(damped_inverse(*locked, d, 0.0)[3], 0.0);
}

// Closed form: on a linear arm dh = J0 dq with the shoulder roll at its lower limit, a d that the
// plain inverse reaches by pushing the roll down is reached exactly (no damping) by the other three
// joints alone, with the roll still; one that pulls the roll off its limit leaves the plain
// inverse's answer; and the zeroing of the plain rule falls short of d.
TEST(LocalJacobian, AJointAtItsLimitIsLeftOutAndTheOthersMakeUpTheMotion) {
  std::mt19937_64 rng(6);
  std::normal_distribution<double> normal;
  Eigen::Matrix<double, 3, 4> J0;
  for (int i = 0; i < 12; ++i) J0(i / 4, i % 4) = 0.3 * normal(rng);
  const FakeArm arm;
  const body::JointGroupInfo& info = arm.joint_group("left_arm");
  Eigen::Vector4d q(-30 * kDeg, info.lower[1], 0.0, 60 * kDeg);  // roll at its lower limit
  const double margin = 0.5 * kDeg;
  int pushed = 0, pulled = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Vector3d d(0.03 * normal(rng), 0.03 * normal(rng), 0.03 * normal(rng));
    const Eigen::Vector4d plain = damped_inverse(J0, d, 0.0);
    const Eigen::Vector4d v = limited_inverse(J0, d, 0.0, q, info, margin);
    if (plain[1] < 0.0) {  // the plain inverse pushes the roll further down
      ++pushed;
      EXPECT_EQ(v[1], 0.0);
      EXPECT_LT((J0 * v - d).norm(), 1e-9);
      Eigen::Vector4d zeroed = plain;
      zeroed[1] = 0.0;
      EXPECT_GT((J0 * zeroed - d).norm(), 1e-6);
    } else {
      ++pulled;
      EXPECT_LT((v - plain).norm(), 1e-12);
    }
  }
  EXPECT_GT(pushed, 5);
  EXPECT_GT(pulled, 5);
}

// In a corner of the ranges (all four reach joints at a limit, as an arm folded behind the body)
// the re-solve can leave every joint out and would stop the arm for good; there the step is the
// plain inverse with its outward velocities zeroed (limit_rule=zero's), which moves it. Elsewhere
// in the corner no joint of the step pushes outwards.
TEST(LocalJacobian, InACornerWhereEveryJointIsLeftOutTheStepIsTheZeroedOne) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  const FakeArm arm;
  const body::JointGroupInfo& info = arm.joint_group("left_arm");
  const Eigen::Vector4d corner(info.lower[0], info.upper[1], info.upper[2], info.upper[3]);
  const double margin = 0.5 * kDeg;
  auto out = [&](const Eigen::Vector4d& v, int j) {
    return (corner[j] >= info.upper[j] - margin && v[j] > 0.0) ||
           (corner[j] <= info.lower[j] + margin && v[j] < 0.0);
  };
  int fell_back = 0, resolved = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix<double, 3, 4> J;
    for (int i = 0; i < 12; ++i) J(i / 4, i % 4) = 0.3 * normal(rng);
    const Eigen::Vector3d d(0.03 * normal(rng), 0.03 * normal(rng), 0.03 * normal(rng));
    const Eigen::Vector4d plain = damped_inverse(J, d, 0.02);
    Eigen::Vector4d zeroed = plain;
    for (int j = 0; j < 4; ++j) zeroed[j] = out(plain, j) ? 0.0 : plain[j];
    const Eigen::Vector4d v = limited_inverse(J, d, 0.02, corner, info, margin);
    if (v == zeroed && !zeroed.isZero() && v != plain) {
      ++fell_back;
    } else if (v != plain) {
      ++resolved;
      for (int j = 0; j < 4; ++j) EXPECT_FALSE(out(v, j)) << trial << " joint " << j;
    }
    EXPECT_FALSE(v.isZero() && !zeroed.isZero()) << trial;  // never stopped where zeroing moves
  }
  EXPECT_GT(fell_back, 10);
  EXPECT_GT(resolved, 10);
}

// Samples whose dq all lie along one direction do not span the joints: no Jacobian.
TEST(LocalJacobian, SamplesThatDoNotSpanTheJointsFitNone) {
  std::vector<WeightedSample> samples;
  for (int i = 1; i <= 10; ++i) {
    const Eigen::Vector4d dq = 0.001 * i * Eigen::Vector4d(1.0, 2.0, -1.0, 0.5);
    samples.push_back({1.0, dq, Eigen::Vector3d(dq[0], dq[1], dq[2])});
  }
  EXPECT_FALSE(fit_local_jacobian(samples, false));
  EXPECT_FALSE(fit_local_jacobian({}, true));
}

// The remembered posture nearest a target (reaching.first_move) is, by brute force over every
// K->M link's posture, the one whose hand point lies nearest it, at the distance reported; with
// nothing learned there is none.
TEST(ReachLearner, TheNearestRememberedPostureIsTheNearestOfAllLinks) {
  FakeArm arm;
  ReachLearner learner(left_arm(), "left_arm");
  const Eigen::Vector3d wrist = Eigen::Vector3d::Zero();
  EXPECT_FALSE(learner.nearest_posture(Eigen::Vector3d(0.2, 0.1, 0.0), wrist));
  std::mt19937_64 rng(6);
  for (int i = 0; i < 40; ++i) learner.move(arm, reachable_target(rng), MovementType::kVisual, rng);
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3d target = reachable_target(rng);
    const auto found = learner.nearest_posture(target, wrist);
    ASSERT_TRUE(found);
    EXPECT_NEAR((left_arm().hand_point(found->q, wrist) - target).norm(), found->distance, 1e-12);
    for (const core::Link& l : learner.k_to_m().links()) {
      const Eigen::Vector4d q = Eigen::Vector4d(l.motor) * kDeg;
      EXPECT_GE((left_arm().hand_point(q, wrist) - target).norm(), found->distance - 1e-12);
    }
  }
}

TEST(ReachLearner, OptionsAreChecked) {
  ReachOptions o;
  o.k_radius = 0.0;
  EXPECT_EQ(o.validate(), "ReachOptions: k_radius must be > 0, got 0");
  EXPECT_THROW(ReachLearner(left_arm(), "left_arm", o), core::InternalError);
  o = {};
  o.babble_share = 2.0;
  EXPECT_EQ(o.validate(), "ReachOptions: babble_share must be in [0, 1], got 2");
}

}  // namespace
}  // namespace ontogeny::learning::reaching
