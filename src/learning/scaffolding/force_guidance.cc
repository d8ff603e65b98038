#include "learning/scaffolding/force_guidance.h"

#include <Eigen/Geometry>

#include "core/check.h"

namespace ontogeny::learning::scaffolding {

Eigen::Matrix3d rotation_xyz(const Eigen::Vector3d& a) {
  return (Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

HandMotion hand_motion(const Eigen::Matrix3d& hand, const Eigen::Vector3d& f_app,
                       const Eigen::Vector3d& m_app, const GuidanceGains& gains) {
  HandMotion out;
  out.f_glob = hand * f_app;
  out.dp = gains.k_p * out.f_glob;
  out.dtheta = gains.k_theta * m_app;
  const Eigen::Matrix3d desired = hand * rotation_xyz(out.dtheta);
  out.dh_z = desired.col(2) - hand.col(2);
  return out;
}

Eigen::VectorXd joint_step(const Eigen::MatrixXd& J_p, const Eigen::MatrixXd& J_hz,
                           const HandMotion& motion, const GuidanceGains& gains) {
  ONTOGENY_CHECK(J_p.rows() == 3 && J_hz.rows() == 3 && J_p.cols() == J_hz.cols() && J_p.cols() > 0,
                 "joint_step: Jacobians must be 3 x n with the same n > 0, got {} x {} and {} x {}",
                 J_p.rows(), J_p.cols(), J_hz.rows(), J_hz.cols());
  const Eigen::Index n = J_p.cols();
  Eigen::MatrixXd J(6, n);
  J << J_p, J_hz;
  Eigen::VectorXd task(6);
  task << motion.dp, motion.dh_z;
  Eigen::VectorXd dq = gains.k_q * J.transpose() * task;
  dq[n - 1] = gains.k_z * motion.dtheta.z();
  return dq.cwiseMax(-gains.max_step).cwiseMin(gains.max_step);
}

}  // namespace ontogeny::learning::scaffolding
