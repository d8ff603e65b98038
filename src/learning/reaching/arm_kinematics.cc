#include "learning/reaching/arm_kinematics.h"

#include "core/check.h"

namespace ontogeny::learning::reaching {

Eigen::Vector3d ArmKinematics::hand_point(const Eigen::VectorXd& q) const {
  ONTOGENY_CHECK(q.size() == 7, "ArmKinematics::hand_point: {} joint angles, expected 7", q.size());
  const double side = g_.left ? 1.0 : -1.0;  // the right arm mirrors the left in the xz plane
  using A = Eigen::AngleAxisd;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Eigen::Vector3d(0.0, side * g_.shoulder_offset, g_.shoulder_height));
  T.rotate(A(q[0], y));
  T.rotate(A(q[1], side * x));
  T.rotate(A(q[2], side * z));
  T.translate(Eigen::Vector3d(0.0, 0.0, -g_.upper_arm));
  T.rotate(A(q[3], -y));
  T.translate(Eigen::Vector3d(0.0, 0.0, -g_.forearm));
  T.rotate(A(q[4], side * z));
  T.rotate(A(q[5], side * x));
  T.rotate(A(q[6], y));
  return T * Eigen::Vector3d(0.0, 0.0, -g_.hand_offset);
}

Eigen::Vector3d ArmKinematics::hand_point(const Eigen::Vector4d& reach,
                                          const Eigen::Vector3d& wrist) const {
  Eigen::VectorXd q(7);
  q << reach, wrist;
  return hand_point(q);
}

}  // namespace ontogeny::learning::reaching
