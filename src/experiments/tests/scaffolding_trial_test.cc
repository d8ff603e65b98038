#include "experiments/scaffolding/scaffolding_trial.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "core/check.h"
#include "learning/scaffolding/gravity_compensation.h"
#include "sim/object_file.h"
#include "sim/scaffolding_platform.h"

namespace ontogeny::experiments::scaffolding {
namespace {

namespace n = sim::scaffolding_names;

constexpr double kDeg = M_PI / 180.0;
constexpr double kPoseTolerance = 1e-3;   // m: the solver's miss of a reachable palm position
constexpr double kTurnTolerance = 0.01;   // rad: and of a reachable hand orientation
constexpr double kSameTolerance = 1e-12;  // rad: set-points that must come back unchanged
constexpr double kSagTolerance = 2e-4;    // rad: a settled arm's miss of its posture

// A recorded-looking trajectory: the arm's set-points from one posture to another (the reach,
// `close` set-points), then on along the same direction (the lift).
std::vector<Eigen::VectorXd> straight_trajectory(int close, int total, bool high = false) {
  Eigen::VectorXd a(7), b(7);
  a << 40, 0, 0, -50, 0, 0, 90;
  b << 25, 10, 5, -75, 10, 10, 80;
  if (high) {  // the hand well above the table
    a << 80, 0, 0, -60, 0, 0, 90;
    b << 70, 10, 5, -80, 10, 10, 80;
  }
  a *= kDeg, b *= kDeg;
  std::vector<Eigen::VectorXd> q;
  for (int k = 0; k < total; ++k) q.push_back(a + (b - a) * (double(k) / (close - 1)) * 0.8);
  return q;
}

struct Pose {
  Eigen::Vector3d p;
  Eigen::Matrix3d R;
};

std::vector<Pose> palm_poses(const std::vector<Eigen::VectorXd>& q) {
  auto body = sim::make_scaffolding_platform({});
  std::vector<Pose> out;
  for (const auto& qk : q) {
    body->world().set_joint_positions(n::kArm, qk);
    out.push_back(
        {body->world().site_position(n::kPalmSite), body->world().site_rotation(n::kWristFtSite)});
  }
  return out;
}

double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST(ScaffoldingTurnTrajectory, NoTurnAndNoMoveGivesTheRecordedSetPointsBack) {
  const auto q = straight_trajectory(40, 60);
  const Eigen::Vector3d centre = sim::kDefaultObjectPosition;
  const TurnedTrajectory t = turn_trajectory(q, 40, centre, centre, 0.0);
  ASSERT_EQ(t.q.size(), q.size());
  for (std::size_t k = 0; k < q.size(); ++k) {
    EXPECT_LT((t.q[k] - q[k]).cwiseAbs().maxCoeff(), kSameTolerance) << "set-point " << k;
  }
  EXPECT_LT(t.max_position_error, kPoseTolerance);
}

TEST(ScaffoldingTurnTrajectory, PalmPathTurnsAboutTheObjectAndKeepsTheLiftsDisplacement) {
  const int close = 40;
  const auto q = straight_trajectory(close, 60);
  const Eigen::Vector3d from = sim::kDefaultObjectPosition;
  const Eigen::Vector3d to = from + Eigen::Vector3d(0.01, -0.02, 0.03);  // z is ignored
  const double angle = 25.0 * kDeg;
  const TurnedTrajectory t = turn_trajectory(q, close, from, to, angle);
  ASSERT_EQ(t.q.size(), q.size());
  EXPECT_LT(t.max_position_error, kPoseTolerance);
  EXPECT_LT(t.max_orientation_error, kTurnTolerance);
  const auto before = palm_poses(q), after = palm_poses(t.q);
  // The start is shared.
  EXPECT_LT((after[0].p - before[0].p).norm(), kPoseTolerance);
  // At the close: turned about the vertical through `from`, then moved horizontally to `to`.
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).matrix();
  const Eigen::Vector3d axis(from.x(), from.y(), 0.0);
  const Eigen::Vector3d shift(0.01, -0.02, 0.0);
  const int c = close - 1;
  const Eigen::Vector3d expected = axis + shift + turn * (before[c].p - axis);
  EXPECT_LT((after[c].p - expected).norm(), kPoseTolerance);
  EXPECT_LT(angle_between(after[c].R, turn * before[c].R), kTurnTolerance);
  // Half-way through the reach: half of the turn (the smooth step is 1/2 at 1/2).
  const int h = c / 2;  // c is odd: h / c is not exactly 1/2, so compare with its own share
  const double x = double(h) / c, s = x * x * (3.0 - 2.0 * x);
  const Eigen::Matrix3d part = Eigen::AngleAxisd(s * angle, Eigen::Vector3d::UnitZ()).matrix();
  EXPECT_LT((after[h].p - (axis + s * shift + part * (before[h].p - axis))).norm(), kPoseTolerance);
  // The lift: the recorded displacement from the close, in the robot frame.
  for (std::size_t k = close; k < q.size(); ++k) {
    EXPECT_LT(((after[k].p - after[c].p) - (before[k].p - before[c].p)).norm(), kPoseTolerance)
        << "set-point " << k;
  }
  // The turn is real: the turned palm at the close is where the recorded one was not.
  EXPECT_GT((after[c].p - before[c].p).norm(), 0.02);
}

TEST(ScaffoldingTurnTrajectory, ACloseOutsideTheTrajectoryThrows) {
  const auto q = straight_trajectory(10, 20);
  const Eigen::Vector3d c = sim::kDefaultObjectPosition;
  EXPECT_THROW(turn_trajectory(q, 0, c, c, 0.1), core::InternalError);
  EXPECT_THROW(turn_trajectory(q, 21, c, c, 0.1), core::InternalError);
}

TEST(ScaffoldingMeasuredReplay, SetPointsBringTheArmToTheMeasuredPostures) {
  // Measured postures along a reach (every 5th sampled for the sag, so most are interpolated).
  const auto measured = straight_trajectory(20, 26, true);
  // The recorded set-points: above the measured postures by a "push" of 0.05 rad at the elbow.
  std::vector<Eigen::VectorXd> recorded = measured;
  for (auto& q : recorded) q[3] += 0.05;
  const int close = 20, blend = 4;
  const auto set_points = measured_replay(recorded, measured, close, blend, 5, 0.3);
  ASSERT_EQ(set_points.size(), measured.size());
  // From the close on: the recorded set-points; just before it, between the two.
  for (std::size_t k = close; k < measured.size(); ++k) {
    EXPECT_LT((set_points[k] - recorded[k]).cwiseAbs().maxCoeff(), kSameTolerance);
  }
  const double share = (set_points[close - 1][3] - measured[close - 1][3]) / 0.05;
  EXPECT_GT(share, 0.5);
  EXPECT_LT(share, 1.0);
  auto body = sim::make_scaffolding_platform({});
  double largest_sag = 0.0;
  for (std::size_t k = 0; k < static_cast<std::size_t>(close - blend); k += 3) {
    // Told to go to the replay's set-point, the arm settles where it was measured; told to go
    // to the measured posture itself, it sags below it.
    body->world().set_joint_positions(n::kArm, set_points[k]);
    body->advance(0.3);
    const Eigen::VectorXd reached = body->joint_positions(n::kArm);
    ASSERT_TRUE(body->world().contacts().empty()) << "posture " << k << " touches something";
    body->world().set_joint_positions(n::kArm, measured[k]);
    body->advance(0.3);
    const double sag = (body->joint_positions(n::kArm) - measured[k]).cwiseAbs().maxCoeff();
    largest_sag = std::max(largest_sag, sag);
    EXPECT_LT((reached - measured[k]).cwiseAbs().maxCoeff(), 0.2 * sag + kSagTolerance)
        << "posture " << k;
  }
  EXPECT_GT(largest_sag, 5.0 * kSagTolerance);  // the sag is real, so the test can fail
  EXPECT_THROW(measured_replay({}, {}, 0), core::InternalError);
  EXPECT_THROW(measured_replay(recorded, {measured[0]}, 0), core::InternalError);
  EXPECT_THROW(measured_replay(recorded, measured, 27), core::InternalError);
  EXPECT_THROW(measured_replay(recorded, measured, close, blend, 0), core::InternalError);
}

// The platform with its constant cable alone and no sensor drift (as before issue 15): the
// caregiver's test isolates the caregiver from the cable's posture-dependent tension, which
// halves these lifts with a first touch (6 -> 3 of 12 at 5 N/m; the contacts are chaotic
// enough that even the drift's ~1 mN moves the counts, 6/2 -> 5/4).
sim::ScaffoldingPlatformParams constant_cable() {
  sim::ScaffoldingPlatformParams p;
  p.cable_stiffness = 0.0;
  p.ft_drift_force_per_hour = 0.0;
  p.ft_drift_moment_per_hour = 0.0;
  return p;
}

// The learned gravity model of a coarse scan (30 deg steps), enough for the trials' guidance.
const learning::scaffolding::GravityModel& coarse_gravity() {
  static const learning::scaffolding::GravityModel model = [] {
    learning::scaffolding::GravityScanOptions scan;
    scan.step_deg = 30.0;
    auto body = sim::make_scaffolding_platform(constant_cable());
    std::vector<learning::scaffolding::GravitySample> samples;
    for (const auto& q : learning::scaffolding::gravity_scan_poses(scan)) {
      body->world().set_joint_positions(n::kArm, q);
      body->advance(0.1);
      const body::ForceTorqueReading r = body->force_torque(n::kWristForceTorque);
      samples.push_back({r.R_BS, r.force, r.moment});
    }
    return learning::scaffolding::GravityModel::fit(samples);
  }();
  return model;
}

// Guided trials of the medium mug, its handle turned from behind the approaching hand to its
// side. Without holding, the caregiver's partial pushes (60 % of 0.2 s windows) let the robot's
// own path move the hand, and the first touch comes where the fingers cross the handle on the
// way in, not where the hand can grasp it; holding, the fingers rest against the bar at the
// knuckles and the lifts begin with a first touch there (in these draws 6 of 12 against 2).
TEST(ScaffoldingCaregiver, HoldingTheWristMakesLiftsThatBeginWithAFirstTouchOnTheHandle) {
  const sim::ObjectModel mug = sim::load_object_file(sim::objects_dir() / "mug_medium.xml");
  int touched_lifts[2] = {0, 0}, touch_points = 0, on_handle = 0;
  for (int hold = 0; hold < 2; ++hold) {
    TrialOptions o;  // the experiment's defaults, on the constant cable
    o.platform = constant_cable();
    if (!hold) o.caregiver.hold_radius = 0.0;
    for (int trial = 0; trial < 12; ++trial) {
      const double yaw = -115.0 + 10.0 * (trial % 4);
      std::mt19937_64 rng(static_cast<std::uint64_t>(trial));
      const TrialSetup setup{&mug, sim::kDefaultObjectPosition, yaw, true};
      const TrialResult r = run_trial(setup, o, coarse_gravity(), rng);
      ASSERT_TRUE(r.seen);
      ASSERT_FALSE(r.aborted) << "trial " << trial;
      if (!(r.touched && r.lifted)) continue;
      ++touched_lifts[hold];
      if (!hold) continue;
      for (std::size_t i = 0; i < r.points.size(); ++i) {
        if (!r.first_touch[i]) continue;
        ++touch_points;
        on_handle += r.true_handle[i] ? 1 : 0;
      }
    }
  }
  EXPECT_GE(touched_lifts[1], 5);
  EXPECT_GE(touched_lifts[1], touched_lifts[0] + 3);
  ASSERT_GT(touch_points, 0);
  EXPECT_GE(on_handle, 0.9 * touch_points);
}

}  // namespace
}  // namespace ontogeny::experiments::scaffolding
