#pragma once
// Force-guided motion (paper 003, Sec. II-B.1): the caregiver pushes and twists the robot's wrist;
// the force/torque sensor between wrist and hand reads the applied force f_app and moment m_app
// (gravity-compensated, in the sensor frame), and the arm yields:
//
//   f_glob  = [h_x h_y h_z] f_app                     the push in the world frame
//   dp      = k_p f_glob                              desired hand displacement
//   dtheta  = k_theta m_app                           desired rotation about the hand's axes
//   H_des   = H R_x(dtheta_x) R_y(dtheta_y) R_z(dtheta_z),   dh_z = h_z^des - h_z
//   dq      = k_q J^T [dp; dh_z],  J = [dp/dq; dh_z/dq]
//   dq_last += k_z dtheta_z                           the last joint turns about h_z directly
//
// H = [h_x h_y h_z] is the hand frame: h_y the palm normal, h_z the middle finger's direction
// with the finger extended, h_x = h_y x h_z. We take the sensor frame to be the hand frame (the
// sensor sits between wrist and hand, aligned with it); a mounting rotation would multiply in.
// The paper writes R [h_x h_y h_z]; it also says the rotations are "around the end-effector
// reference frame axes", which is H R (post-multiplied), and that is what we compute.
// Units: metres, radians, newtons, newton-metres; gains convert them.

#include <Eigen/Core>

namespace ontogeny::learning::scaffolding {

struct GuidanceGains {
  double k_p = 0.004;      // m per N: a 5 N push asks for 2 cm
  double k_theta = 0.3;    // rad per N m
  double k_q = 1.0;        // J^T gain (rad per m of task error; the task mixes m and unit vector)
  double k_z = 1.0;        // last joint, rad per rad of dtheta_z
  double max_step = 0.05;  // rad: no joint moves more than this per step
};

// The desired hand motion a reading asks for.
struct HandMotion {
  Eigen::Vector3d f_glob = Eigen::Vector3d::Zero();
  Eigen::Vector3d dp = Eigen::Vector3d::Zero();      // world frame, m
  Eigen::Vector3d dtheta = Eigen::Vector3d::Zero();  // about h_x, h_y, h_z, rad
  Eigen::Vector3d dh_z = Eigen::Vector3d::Zero();    // change of the finger direction
};

// R_x(a) R_y(b) R_z(c).
Eigen::Matrix3d rotation_xyz(const Eigen::Vector3d& angles);

// `hand` = [h_x h_y h_z] in the world frame (columns), `f_app`, `m_app` in the hand frame.
HandMotion hand_motion(const Eigen::Matrix3d& hand, const Eigen::Vector3d& f_app,
                       const Eigen::Vector3d& m_app, const GuidanceGains& gains);

// dq for an arm whose hand position and finger direction have Jacobians `J_p` and `J_hz`
// (3 x n each, world frame). The last joint (index n-1) turns about h_z, so it gets k_z dtheta_z
// in place of its J^T term. Every component is clipped to +-max_step. Jacobians of other shapes
// are a failed check (core::InternalError).
Eigen::VectorXd joint_step(const Eigen::MatrixXd& J_p, const Eigen::MatrixXd& J_hz,
                           const HandMotion& motion, const GuidanceGains& gains);

}  // namespace ontogeny::learning::scaffolding
