#include "learning/scaffolding/reach_controller.h"

#include <algorithm>
#include <utility>

#include "core/check.h"
#include "core/profile.h"

namespace ontogeny::learning::scaffolding {

Eigen::Matrix3d hand_facing(const Eigen::Vector3d& normal) {
  Eigen::Matrix3d R;
  R.col(1) = normal.normalized();
  R.col(2) = R.col(1).cross(Eigen::Vector3d::UnitZ()).normalized();
  R.col(0) = R.col(1).cross(R.col(2));
  return R;
}

Eigen::Vector3d orientation_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_goal) {
  return 0.5 * (R.col(0).cross(R_goal.col(0)) + R.col(1).cross(R_goal.col(1)) +
                R.col(2).cross(R_goal.col(2)));
}

Eigen::Vector3d clip_norm(const Eigen::Vector3d& v, double max) {
  const double norm = v.norm();
  return norm > max ? Eigen::Vector3d(v * (max / norm)) : v;
}

Eigen::Vector3d soft_deadband(const Eigen::Vector3d& v, double band) {
  const double norm = v.norm();
  return norm <= band ? Eigen::Vector3d::Zero() : Eigen::Vector3d(v * (1.0 - band / norm));
}

Eigen::VectorXd clamp_to_limits(const body::Body& body, std::string_view group, Eigen::VectorXd q) {
  const auto& info = body.joint_group(group);
  return q.cwiseMax(info.lower).cwiseMin(info.upper);
}

Eigen::VectorXd reach_step(const body::Body& body, const ArmParts& parts,
                           const Eigen::Vector3d& p_goal, const Eigen::Matrix3d& R_goal,
                           double max_move, double max_turn) {
  // Plain copies of the frames' position and rotation, so that the arithmetic below runs on the
  // same types (and bits) whatever the body returns.
  const Eigen::Vector3d p_BP = body.frame_pose(parts.palm).translation();
  const Eigen::Matrix3d R_BH = body.frame_pose(parts.hand).linear();
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = clip_norm(p_goal - p_BP, max_move);
  e.tail<3>() = clip_norm(orientation_error(R_BH, R_goal), max_turn);
  const Eigen::MatrixXd J = body.frame_jacobian(parts.palm, parts.arm);
  const Eigen::MatrixXd A = J * J.transpose() + kReachDamping * Eigen::MatrixXd::Identity(6, 6);
  return J.transpose() * A.ldlt().solve(e);
}

ReachPath::ReachPath(const Eigen::Vector3d& start, const Eigen::Vector3d& end, double seconds,
                     double period, bool yield)
    : start_(start), end_(end), seconds_(seconds), period_(period), yield_(yield) {
  ONTOGENY_CHECK(seconds > 0.0 && period > 0.0, "ReachPath: seconds and period must be > 0");
}

double ReachPath::progress() const { return std::min(1.0, elapsed_ * period_ / seconds_); }

Eigen::Vector3d ReachPath::step(bool pushed) {
  const double tau = progress();
  if (!(yield_ && pushed)) ++elapsed_;
  return start_ + (end_ - start_) * (tau * tau * (3.0 - 2.0 * tau)) + shift_;
}

GuidedReach::GuidedReach(const body::Body& body, ArmParts parts, const GravityModel& gravity,
                         const Eigen::Vector3d& target, const Eigen::Matrix3d& R_goal,
                         const GuidedReachOptions& options)
    : parts_(std::move(parts)),
      gravity_(gravity),
      options_(options),
      period_(body.control_period()),
      path_(body.frame_pose(parts_.palm).translation(), target, options.path_seconds, period_,
            options.yield_to_guidance),
      R_goal_(R_goal) {
  if (options.tare_at_start) {
    const body::ForceTorqueReading r = body.force_torque(parts_.wrist_sensor);
    f_tare_ = -gravity_.external_force(r.R_BS, r.force);
    m_tare_ = -gravity_.external_moment(r.R_BS, r.moment);
  }
}

GuidedReach::Step GuidedReach::step(const body::Body& body, const Eigen::VectorXd& q_cmd) {
  const core::ProfileScope scope(core::ProfileSection::kLearner);
  const GuidedReachOptions& o = options_;
  const body::ForceTorqueReading r = body.force_torque(parts_.wrist_sensor);
  // The sensor reads the wrist's force on the hand: a push on the hand reads as its opposite,
  // so the applied force and moment are minus the compensated reading.
  const Eigen::Vector3d f_raw = -gravity_.external_force(r.R_BS, r.force) - f_tare_;
  const Eigen::Vector3d m_raw = -gravity_.external_moment(r.R_BS, r.moment) - m_tare_;
  // A low-pass filter: the arm's own accelerations load the sensor too, and following them would
  // feed back into more acceleration.
  const double alpha = std::min(1.0, period_ / o.filter_seconds);
  if (first_) f_ext_ = f_raw, m_ext_ = m_raw, first_ = false;
  f_ext_ += alpha * (f_raw - f_ext_);
  m_ext_ += alpha * (m_raw - m_ext_);
  if (f_ext_.norm() > o.safety_force) return {body.joint_positions(parts_.arm), true};

  // Yield: the push moves the joints and shifts the path, the twist turns the hand's goal.
  const Eigen::Vector3d f_push = soft_deadband(f_ext_, o.force_deadband);
  const HandMotion motion =
      hand_motion(r.R_BS, f_push, soft_deadband(m_ext_, o.moment_deadband), o.gains);
  const Eigen::MatrixXd J = body.frame_jacobian(parts_.hand, parts_.arm);
  Eigen::MatrixXd J_hz(3, J.cols());
  for (int j = 0; j < J.cols(); ++j) J_hz.col(j) = J.block<3, 1>(3, j).cross(r.R_BS.col(2));
  Step out{q_cmd, false};
  out.q += joint_step(J.topRows(3), J_hz, motion, o.gains);
  path_.shift(motion.dp);
  R_goal_ = R_goal_ * rotation_xyz(motion.dtheta);
  // Then the robot's own reach towards the path's goal (which waits while pushed, if yielding).
  const Eigen::Vector3d p_goal = path_.step(f_push.squaredNorm() > 0.0);
  out.q +=
      reach_step(body, parts_, p_goal, R_goal_, o.reach_speed * period_, o.turn_speed * period_);
  return out;
}

}  // namespace ontogeny::learning::scaffolding
