// The reach controller on a Body without physics: a gantry arm with a spherical wrist whose
// kinematics are closed-form, and a wrist force/torque sensor that reads what the test pushes.
// Oracles: the fake's Jacobian against finite differences of its pose, the closed-form poses the
// reach must arrive at, and the path's smoothstep.

#include "learning/scaffolding/reach_controller.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "body/testing/slewing_joints.h"
#include "core/check.h"

namespace ontogeny::learning::scaffolding {
namespace {

using ::testing::HasSubstr;

constexpr double kFdStep = 1e-6;        // m or rad, finite differences of the fake's pose
constexpr double kJacobianTol = 1e-8;   // the fake's Jacobian vs its finite differences
constexpr double kArriveTol = 1e-6;     // m and rad: a converged reach's miss
constexpr double kPathTol = 1e-12;      // m: the smoothstep path vs its closed form
constexpr double kDirectionTol = 1e-9;  // 1 - cos of the angle between parallel vectors
constexpr double kFollowTol = 1e-3;     // m: the guided reach's palm vs its path's end
constexpr double kShiftTol = 1e-6;      // relative: a pushed palm's move vs the closed form

// Joints x, y, z (slides along B's axes) carry the wrist point o; hinges a, b, c turn the hand
// R_BH = R_x(a) R_y(b) R_z(c) about o, the last about the hand's own h_z (as joint_step wants).
// The palm's centre sits at kPalm in the hand frame; the hand frame is the sensor's.
class GantryArm : public body::testing::SlewingJointsBody {
 public:
  static inline const Eigen::Vector3d kPalm{0.0, 0.03, 0.06};

  GantryArm() {
    Eigen::VectorXd lower(6), upper(6), start(6);
    lower << -1, -1, -1, -2, -1.4, -3;
    upper << 1, 1, 1, 2, 1.4, 3;
    start << 0.3, -0.1, 0.5, 0.2, -0.3, 0.4;
    // Fast enough that a control period's step is always reached within the period.
    add_group({"arm", {"x", "y", "z", "a", "b", "c"}, lower, upper}, 100.0, start);
  }

  // --- the test's hand on the wrist -----------------------------------------------------------
  // A push f_S and twist m_S on the hand, hand frame, until changed.
  void push(const Eigen::Vector3d& f_S, const Eigen::Vector3d& m_S = Eigen::Vector3d::Zero()) {
    f_S_ = f_S;
    m_S_ = m_S;
  }
  // Joint positions set at once (the fake's teleport).
  void set(const Eigen::VectorXd& q) {
    command_positions("arm", q);
    advance(kTick);
  }

  // --- closed-form kinematics ------------------------------------------------------------------
  static Eigen::Matrix3d rotation(const Eigen::VectorXd& q) {
    return (Eigen::AngleAxisd(q[3], Eigen::Vector3d::UnitX()) *
            Eigen::AngleAxisd(q[4], Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(q[5], Eigen::Vector3d::UnitZ()))
        .toRotationMatrix();
  }
  static Eigen::Isometry3d pose(const Eigen::VectorXd& q, std::string_view frame) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = rotation(q);
    X.translation() = q.head<3>();
    if (frame == "palm") X.translation() += X.linear() * kPalm;
    return X;
  }

  // --- Body: kinematics and the wrist sensor ---------------------------------------------------
  std::vector<std::string> frame_names() const override { return {"palm", "hand"}; }
  Eigen::Isometry3d frame_pose(std::string_view frame) const override {
    check_frame(frame);
    return pose(joint_positions("arm"), frame);
  }
  Eigen::MatrixXd frame_jacobian(std::string_view frame, std::string_view group) const override {
    check_frame(frame);
    joint_group(group);  // throws for another group
    const Eigen::VectorXd q = joint_positions("arm");
    const Eigen::Vector3d o = q.head<3>(), p = pose(q, frame).translation();
    // The hinges' axes in B: x, then y turned by a, then z turned by a and b.
    const Eigen::Vector3d axes[3] = {
        Eigen::Vector3d::UnitX(),
        Eigen::AngleAxisd(q[3], Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitY(),
        (Eigen::AngleAxisd(q[3], Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(q[4], Eigen::Vector3d::UnitY())) *
            Eigen::Vector3d::UnitZ()};
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, 6);
    J.topLeftCorner<3, 3>().setIdentity();
    for (int i = 0; i < 3; ++i) {
      J.block<3, 1>(0, 3 + i) = axes[i].cross(p - o);
      J.block<3, 1>(3, 3 + i) = axes[i];
    }
    return J;
  }
  std::vector<std::string> force_torque_sensor_names() const override { return {"wrist"}; }
  body::ForceTorqueReading force_torque(std::string_view sensor) const override {
    if (sensor != "wrist") throw body::UnknownNameError("no sensor " + std::string(sensor));
    // Weightless hand: the sensor reads the arm's force on the hand, against the push.
    return {-f_S_, -m_S_, rotation(joint_positions("arm"))};
  }

 private:
  static void check_frame(std::string_view frame) {
    if (frame != "palm" && frame != "hand") {
      throw body::UnknownNameError("no frame '" + std::string(frame) + "'; has palm, hand");
    }
  }
  Eigen::Vector3d f_S_ = Eigen::Vector3d::Zero(), m_S_ = Eigen::Vector3d::Zero();
};

const ArmParts kParts{"arm", "palm", "hand", "wrist"};

// A weightless hand's gravity model: every prediction zero.
GravityModel no_load() { return GravityModel::fit({GravitySample{}}); }

TEST(ScaffoldingReachFake, JacobianMatchesFiniteDifferencesOfThePose) {
  GantryArm arm;
  const Eigen::VectorXd q = arm.joint_positions("arm");
  for (const char* f : {"palm", "hand"}) {
    const Eigen::MatrixXd J = arm.frame_jacobian(f, "arm");
    for (int j = 0; j < 6; ++j) {
      Eigen::VectorXd qp = q, qm = q;
      qp[j] += kFdStep;
      qm[j] -= kFdStep;
      const Eigen::Isometry3d plus = GantryArm::pose(qp, f), minus = GantryArm::pose(qm, f);
      const Eigen::AngleAxisd turn(plus.linear() * minus.linear().transpose());
      EXPECT_LT(
          (J.col(j).head<3>() - (plus.translation() - minus.translation()) / (2 * kFdStep)).norm(),
          kJacobianTol)
          << f << " joint " << j;
      EXPECT_LT((J.col(j).tail<3>() - turn.axis() * turn.angle() / (2 * kFdStep)).norm(),
                kJacobianTol)
          << f << " joint " << j;
    }
  }
}

// Iterated on the fake, reach_step arrives at a reachable pose given in closed form.
TEST(ScaffoldingReach, ReachStepArrivesAtAReachablePose) {
  GantryArm arm;
  Eigen::VectorXd q_goal(6);
  q_goal << -0.2, 0.25, 0.35, -0.4, 0.5, -0.8;
  const Eigen::Isometry3d palm = GantryArm::pose(q_goal, "palm");
  const Eigen::Matrix3d R_goal = GantryArm::rotation(q_goal);
  Eigen::VectorXd q = arm.joint_positions("arm");
  for (int it = 0; it < 200; ++it) {
    const Eigen::VectorXd dq = reach_step(arm, kParts, palm.translation(), R_goal, 0.05, 0.2);
    // Damped least squares never overshoots: the task-space move is at most the clipped error.
    const Eigen::MatrixXd J = arm.frame_jacobian("palm", "arm");
    EXPECT_LE((J * dq).norm(), std::hypot(0.05, 0.2) + 1e-12);
    q = clamp_to_limits(arm, "arm", q + dq);
    arm.set(q);
  }
  EXPECT_LT((arm.frame_pose("palm").translation() - palm.translation()).norm(), kArriveTol);
  EXPECT_LT(orientation_error(arm.frame_pose("hand").linear(), R_goal).norm(), kArriveTol);
}

TEST(ScaffoldingReach, HandFacingAndOrientationError) {
  // Palm normal +y: fingers +x, thumb side down (the platform's grasp test posture).
  const Eigen::Matrix3d R = hand_facing(Eigen::Vector3d::UnitY());
  EXPECT_TRUE(R.col(2).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(R.col(0).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  // A small turn about an axis: the error is the rotation vector, to second order.
  const Eigen::Vector3d w(0.001, -0.002, 0.0015);
  const Eigen::Matrix3d turned = Eigen::AngleAxisd(w.norm(), w.normalized()) * R;
  EXPECT_LT((orientation_error(R, turned) - w).norm(), 1e-8);
  EXPECT_EQ(orientation_error(R, R), Eigen::Vector3d::Zero());
  // The helpers' closed forms.
  EXPECT_TRUE(clip_norm(Eigen::Vector3d(3, 4, 0), 1.0).isApprox(Eigen::Vector3d(0.6, 0.8, 0)));
  EXPECT_EQ(clip_norm(Eigen::Vector3d(0.3, 0.4, 0), 1.0), Eigen::Vector3d(0.3, 0.4, 0));
  EXPECT_EQ(soft_deadband(Eigen::Vector3d(0.3, 0.4, 0), 0.5), Eigen::Vector3d::Zero());
  EXPECT_TRUE(soft_deadband(Eigen::Vector3d(3, 4, 0), 1.0).isApprox(Eigen::Vector3d(2.4, 3.2, 0)));
}

TEST(ScaffoldingReachPath, FollowsTheSmoothstepFromStartToEndAndWaitsThere) {
  const Eigen::Vector3d a(0.3, -0.15, 0.95), b(0.55, 0.0, 0.8);
  const double seconds = 3.0, period = 0.01;
  ReachPath path(a, b, seconds, period, true);
  for (int k = 0; k < 400; ++k) {
    const double tau = std::min(1.0, k * period / seconds);
    const Eigen::Vector3d expected = a + (b - a) * (3.0 * tau * tau - 2.0 * tau * tau * tau);
    ASSERT_LT((path.step(false) - expected).norm(), kPathTol) << "period " << k;
  }
  EXPECT_EQ(path.progress(), 1.0);
  // Halfway in time is halfway in space (the smoothstep's symmetry); its speed there is 1.5 times
  // the mean speed, a finite-difference check of the timing.
  ReachPath half(a, b, seconds, period, true);
  for (int k = 0; k < 150; ++k) half.step(false);
  const Eigen::Vector3d mid = half.step(false), next = half.step(false);
  EXPECT_LT((mid - 0.5 * (a + b)).norm(), kPathTol);
  EXPECT_NEAR((next - mid).norm() / period, 1.5 * (b - a).norm() / seconds, 1e-3);
}

TEST(ScaffoldingReachPath, AYieldingPathWaitsWhilePushedAndKeepsTheShift) {
  const Eigen::Vector3d a(0.3, -0.15, 0.95), b(0.55, 0.0, 0.8), dp(0.0, 0.01, 0.0);
  ReachPath yielding(a, b, 1.0, 0.01, true), firm(a, b, 1.0, 0.01, false);
  int unpushed = 0;
  for (int k = 0; k < 60; ++k) {
    const bool pushed = k % 3 != 0;  // pushed two periods in three
    unpushed += pushed ? 0 : 1;
    yielding.step(pushed);
    firm.step(pushed);
  }
  EXPECT_NEAR(yielding.progress(), unpushed * 0.01, 1e-12);
  EXPECT_NEAR(firm.progress(), 0.6, 1e-12);
  // A shift moves every later goal by itself, pushed or not.
  ReachPath shifted(a, b, 1.0, 0.01, true), plain(a, b, 1.0, 0.01, true);
  shifted.shift(dp);
  for (int k = 0; k < 5; ++k) {
    EXPECT_LT((shifted.step(k == 2) - plain.step(k == 2) - dp).norm(), kPathTol);
  }
  EXPECT_THROW(ReachPath(a, b, 0.0, 0.01, true), core::InternalError);
  EXPECT_THROW(ReachPath(a, b, 1.0, -0.01, true), core::InternalError);
}

// Nobody pushes: the palm follows its own path to the target, the hand keeps its orientation.
TEST(ScaffoldingGuidedReach, UnpushedTheReachArrivesAtItsTarget) {
  GantryArm arm;
  const GravityModel gravity = no_load();
  const Eigen::Vector3d start = arm.frame_pose("palm").translation();
  const Eigen::Vector3d target = start + Eigen::Vector3d(0.2, 0.1, -0.15);
  const Eigen::Matrix3d R0 = arm.frame_pose("hand").linear();
  GuidedReachOptions o;
  GuidedReach reach(arm, kParts, gravity, target, R0, o);
  Eigen::VectorXd q = arm.joint_positions("arm");
  const int steps = static_cast<int>((o.path_seconds + 1.0) / arm.control_period());
  for (int k = 0; k < steps; ++k) {
    const GuidedReach::Step s = reach.step(arm, q);
    ASSERT_FALSE(s.stopped);
    q = clamp_to_limits(arm, "arm", s.q);
    arm.command_positions("arm", q);
    arm.advance(arm.control_period());
  }
  EXPECT_EQ(reach.path().progress(), 1.0);
  EXPECT_LT((arm.frame_pose("palm").translation() - target).norm(), kFollowTol);
  EXPECT_LT(orientation_error(arm.frame_pose("hand").linear(), R0).norm(), kFollowTol);
  EXPECT_EQ(reach.push(), Eigen::Vector3d::Zero());
}

// A steady push on the hand: the robot's own path waits, and the hand goes where it is pushed (the
// path shifted along the push in B, k_p per newton beyond the deadband per period) and stays there
// when the push ends.
TEST(ScaffoldingGuidedReach, YieldsToAPushAndWaitsWhilePushed) {
  GantryArm arm;
  const GravityModel gravity = no_load();
  const Eigen::Vector3d start = arm.frame_pose("palm").translation();
  const Eigen::Matrix3d R0 = arm.frame_pose("hand").linear();
  GuidedReachOptions o;
  // The target is where the palm is: whatever moves it is the push.
  GuidedReach reach(arm, kParts, gravity, start, R0, o);
  const Eigen::Vector3d f_S(2.0, -4.0, 1.0);  // N, hand frame; well above the 1 N deadband
  const Eigen::Vector3d f_B = R0 * f_S;
  arm.push(f_S);
  Eigen::VectorXd q = arm.joint_positions("arm");
  auto run = [&](int steps) {
    for (int k = 0; k < steps; ++k) {
      const GuidedReach::Step s = reach.step(arm, q);
      ASSERT_FALSE(s.stopped);
      q = clamp_to_limits(arm, "arm", s.q);
      arm.command_positions("arm", q);
      arm.advance(arm.control_period());
    }
  };
  const int pushed = 50;
  run(pushed);
  EXPECT_EQ(reach.path().progress(), 0.0);  // the own path waited
  // The filter starts at the first reading, so the push was felt whole from the start; the path
  // moved by k_p (|f| - deadband) along f_B every period.
  EXPECT_LT((reach.push() - f_S).norm(), 1e-12);
  arm.push(Eigen::Vector3d::Zero());
  run(300);  // the filter decays and the palm settles on the shifted path
  // The shift in closed form: k_p (|f| - deadband) per pushed period, then the filter's decaying
  // tail, |f| (1 - alpha)^k after the k-th period without the push, while it exceeds the deadband.
  const double alpha = arm.control_period() / o.filter_seconds;
  double shift = pushed * (f_S.norm() - o.force_deadband);
  for (int k = 1; std::pow(1.0 - alpha, k) * f_S.norm() > o.force_deadband; ++k) {
    shift += std::pow(1.0 - alpha, k) * f_S.norm() - o.force_deadband;
  }
  shift *= o.gains.k_p;
  const Eigen::Vector3d moved = arm.frame_pose("palm").translation() - start;
  EXPECT_LT(1.0 - moved.normalized().dot(f_B.normalized()), kDirectionTol);
  EXPECT_NEAR(moved.norm(), shift, kShiftTol * shift);
  EXPECT_GT(reach.path().progress(), 0.0);  // released, the own path went on
}

TEST(ScaffoldingGuidedReach, StopsWhereTheArmIsBeyondTheSafetyForce) {
  GantryArm arm;
  const GravityModel gravity = no_load();
  GuidedReachOptions o;
  GuidedReach reach(arm, kParts, gravity, Eigen::Vector3d(0.5, 0.5, 0.5),
                    arm.frame_pose("hand").linear(), o);
  arm.push(Eigen::Vector3d(0.0, 0.0, 1.5 * o.safety_force));
  Eigen::VectorXd q_cmd = arm.joint_positions("arm");
  q_cmd[0] += 0.01;  // set-points that the arm has not reached
  const GuidedReach::Step s = reach.step(arm, q_cmd);
  EXPECT_TRUE(s.stopped);
  EXPECT_EQ(s.q, arm.joint_positions("arm"));
}

TEST(ScaffoldingGuidedReach, MissingPartsThrowFromTheBody) {
  GantryArm arm;
  const GravityModel gravity = no_load();
  EXPECT_THROW(GuidedReach(arm, {"arm", "nose", "hand", "wrist"}, gravity, Eigen::Vector3d::Zero(),
                           Eigen::Matrix3d::Identity()),
               body::UnknownNameError);
  GuidedReach reach(arm, {"arm", "palm", "hand", "ankle"}, gravity, Eigen::Vector3d::Zero(),
                    Eigen::Matrix3d::Identity());
  EXPECT_THROW(reach.step(arm, arm.joint_positions("arm")), body::UnknownNameError);
}

// A body that does not override the kinematics part has no frames, and says so.
TEST(BodyKinematics, ABodyWithoutAKinematicModelHasNoFrames) {
  body::testing::SlewingJointsBody plain;
  EXPECT_TRUE(plain.frame_names().empty());
  EXPECT_THAT([&] { plain.frame_pose("palm"); },
              ::testing::ThrowsMessage<body::UnknownNameError>(HasSubstr("'palm'")));
  EXPECT_THAT([&] { plain.frame_jacobian("palm", "arm"); },
              ::testing::ThrowsMessage<body::UnknownNameError>(HasSubstr("'palm'")));
}

}  // namespace
}  // namespace ontogeny::learning::scaffolding
