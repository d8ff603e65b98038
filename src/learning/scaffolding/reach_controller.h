#pragma once
// The robot's own reach in paper 003's trials, on body::Body alone (its joints, its wrist
// force/torque sensor and its kinematics): the default reach (Sec. II-A: a trajectory from the
// robot's kinematics to the object's perceived centre, the hand at a fixed orientation) and the
// force-guided motion that yields to the caregiver's push and twist as the gravity-compensated
// wrist sensor reads it (Sec. II-B.1; force_guidance.h, gravity_compensation.h).
//
// Frames and units. Everything is in the body's base frame B (body::Body): positions p_B in
// metres, orientations R_B* with the frame's axes as columns, Jacobians as frame_jacobian gives
// them. The hand frame H = [h_x h_y h_z] is the wrist sensor's frame S (force_guidance.h): h_y the
// palm normal, h_z the middle finger's direction. Radians, seconds, newtons.
//
// The body must have the frames and sensor that ArmParts names; a missing one throws
// body::UnknownNameError from the body.

#include <Eigen/Core>
#include <string>
#include <string_view>

#include "body/body.h"
#include "learning/scaffolding/force_guidance.h"
#include "learning/scaffolding/gravity_compensation.h"

namespace ontogeny::learning::scaffolding {

// The parts of the body that reach.
struct ArmParts {
  std::string arm;           // joint group that reaches; its last joint turns the hand about h_z
  std::string palm;          // frame whose origin is steered: the palm's centre
  std::string hand;          // frame whose orientation is steered: H, the wrist sensor's frame
  std::string wrist_sensor;  // force/torque sensor between arm and hand, reading in H
};

// The side-grasp hand orientation R_BH whose palm normal h_y is `normal` (horizontal in B, B's z
// up): fingers h_z = h_y x z, thumb up (h_x = h_y x h_z points down). With normal +y: fingers +x.
Eigen::Matrix3d hand_facing(const Eigen::Vector3d& normal);

// The rotation vector taking R to R_goal (both in B), small-angle form:
// 0.5 (r_x x g_x + r_y x g_y + r_z x g_z) over the columns r of R and g of R_goal.
Eigen::Vector3d orientation_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_goal);

// v, scaled down to norm `max` if it is longer.
Eigen::Vector3d clip_norm(const Eigen::Vector3d& v, double max);

// Soft deadband: vectors of norm <= `band` become zero, longer ones lose `band` of their norm.
Eigen::Vector3d soft_deadband(const Eigen::Vector3d& v, double band);

// q clamped to the limits of the body's joint group `group`.
Eigen::VectorXd clamp_to_limits(const body::Body& body, std::string_view group, Eigen::VectorXd q);

// Damping of reach_step's least squares, (m or rad)^2.
inline constexpr double kReachDamping = 1e-3;

// One damped-least-squares step of the palm towards p_goal and the hand towards R_goal, from the
// body's current kinematics: the task error e = [clip_norm(p_goal - p_BP, max_move);
// clip_norm(orientation_error(R_BH, R_goal), max_turn)] (m, rad), J the palm frame's Jacobian for
// the arm group (6 x n; its angular rows are the hand's, palm and hand being one link), and
// dq = J^T (J J^T + kReachDamping I)^-1 e, rad. Add it to the arm's set-points.
Eigen::VectorXd reach_step(const body::Body& body, const ArmParts& parts,
                           const Eigen::Vector3d& p_goal, const Eigen::Matrix3d& R_goal,
                           double max_move, double max_turn);

// The default reach's own path: the palm from `start` to `end` along a straight line, timed by the
// smoothstep 3 tau^2 - 2 tau^3 with tau = elapsed / seconds (so it starts and arrives at rest),
// then waiting at `end`; plus the displacements guidance asked for (shift), which stay when the
// caregiver lets go. With `yield`, a control period in which the wrist feels a push does not
// count as elapsed: the robot's own path waits while the caregiver leads. Seconds or period not
// > 0 are a failed check (core::InternalError).
class ReachPath {
 public:
  ReachPath(const Eigen::Vector3d& start, const Eigen::Vector3d& end, double seconds, double period,
            bool yield);
  // The palm's goal for this control period; afterwards the path advances one period, unless
  // `pushed` and yielding.
  Eigen::Vector3d step(bool pushed);
  void shift(const Eigen::Vector3d& dp) { shift_ += dp; }
  double progress() const;  // tau in [0, 1]

 private:
  Eigen::Vector3d start_, end_, shift_ = Eigen::Vector3d::Zero();
  double seconds_, period_;
  bool yield_;
  int elapsed_ = 0;  // control periods
};

// The guided reach's settings; the defaults are the scaffolding experiment's.
struct GuidedReachOptions {
  // Force guidance (guidance.k_p, guidance.k_theta; 1 rad/s at most).
  GuidanceGains gains{.k_p = 0.0002, .k_theta = 0.01, .max_step = 0.01};
  double force_deadband = 1.0;   // N: compensated readings below this are noise, not a push
  double moment_deadband = 0.3;  // N m
  double filter_seconds = 0.1;   // time constant of the low-pass filter on the reading
  double path_seconds = 3.0;     // the default reach's path to its target
  double reach_speed = 0.3;      // m/s: the palm's fastest tracking of its path
  double turn_speed = 0.8;       // rad/s of the hand towards its goal orientation
  // The robot's own path waits while the wrist feels a push (the caregiver leads, it follows).
  bool yield_to_guidance = true;
  double safety_force = 40.0;  // N: a filtered push beyond this stops the arm
  // Zero the compensated reading at the reach's start (the hand still and untouched), as a
  // robot re-biases its sensor before contact: what the learned model mispredicts there (an
  // unmodelled cable's pull, a drifted zero) is not taken for a push. The paper does not say;
  // false: the compensated reading as it is.
  bool tare_at_start = false;
};

// The default reach with force-guided motion, one control period at a time. Each step reads the
// wrist sensor and compensates the hand's own load with the learned model; the applied push is
// minus that (body::ForceTorqueReading's sign: the sensor reads the arm's force on the hand). The
// push and twist, low-pass filtered (alpha = min(1, period / filter_seconds), the filter starting
// at the first reading) and soft-deadbanded, ask for a hand motion (hand_motion) that moves the
// joints directly (joint_step, with the hand frame's Jacobian; J_hz's columns are the angular
// columns crossed with h_z), shifts the path and turns the hand's goal orientation
// (R_goal <- R_goal R_x R_y R_z(dtheta)); then reach_step tracks the path's goal at reach_speed and
// turn_speed. A filtered push beyond safety_force stops the arm where it is.
class GuidedReach {
 public:
  // A reach of the palm from where it is (body.frame_pose(parts.palm)) to `target` (B), the hand's
  // goal orientation starting at R_goal, at the body's control period. `gravity` must outlive
  // the reach.
  GuidedReach(const body::Body& body, ArmParts parts, const GravityModel& gravity,
              const Eigen::Vector3d& target, const Eigen::Matrix3d& R_goal,
              const GuidedReachOptions& options = {});

  struct Step {
    Eigen::VectorXd q;     // the arm's next set-points, rad (not clamped to the limits)
    bool stopped = false;  // the filtered push exceeded safety_force: q is where the arm is
  };
  // One control period from the arm's current set-points q_cmd.
  Step step(const body::Body& body, const Eigen::VectorXd& q_cmd);

  const ReachPath& path() const { return path_; }
  const Eigen::Matrix3d& hand_goal() const { return R_goal_; }
  // The filtered push and twist the wrist feels, N and N m, hand frame.
  const Eigen::Vector3d& push() const { return f_ext_; }
  const Eigen::Vector3d& twist() const { return m_ext_; }
  // The compensated push and twist zeroed at the start (tare_at_start), N and N m, hand frame.
  const Eigen::Vector3d& tare_push() const { return f_tare_; }
  const Eigen::Vector3d& tare_twist() const { return m_tare_; }

 private:
  ArmParts parts_;
  const GravityModel& gravity_;
  GuidedReachOptions options_;
  double period_;
  ReachPath path_;
  Eigen::Matrix3d R_goal_;
  Eigen::Vector3d f_ext_ = Eigen::Vector3d::Zero(), m_ext_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_tare_ = Eigen::Vector3d::Zero(), m_tare_ = Eigen::Vector3d::Zero();
  bool first_ = true;
};

}  // namespace ontogeny::learning::scaffolding
