#include "learning/reaching/arm_kinematics.h"

#include <algorithm>

#include "core/check.h"

namespace ontogeny::learning::reaching {

Eigen::Vector3d ArmKinematics::hand_point(const Eigen::VectorXd& q) const {
  return wrist_frame(q) * Eigen::Vector3d(0.0, 0.0, -g_.hand_offset);
}

Eigen::Isometry3d ArmKinematics::wrist_frame(const Eigen::VectorXd& q) const {
  ONTOGENY_CHECK(q.size() == 7, "ArmKinematics: {} joint angles, expected 7", q.size());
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
  return T;
}

FixatedHandPoint ArmKinematics::fixated_hand_point(const Eigen::VectorXd& q,
                                                   const Eigen::Vector3d& eye,
                                                   const Eigen::Vector3d& sight) const {
  const Eigen::Isometry3d W = wrist_frame(q);
  const Eigen::Vector3d wrist = W.translation();
  const Eigen::Vector3d along = -W.linear().col(2);  // the hand's axis, wrist to fingertips
  const Eigen::Vector3d d = sight.normalized();
  // The closest points of two lines: minimise |wrist + s along - (eye + t d)| over s and t.
  const Eigen::Vector3d w = wrist - eye;
  const double b = along.dot(d), denom = 1.0 - b * b;
  double s = 0.0;
  if (denom > 1e-9) s = (b * d.dot(w) - along.dot(w)) / denom;
  s = std::clamp(s, 0.0, g_.hand_length);
  const Eigen::Vector3d point = wrist + s * along;
  const Eigen::Vector3d to_point = point - eye;
  return {point, (to_point - to_point.dot(d) * d).norm()};
}

Eigen::Vector3d ArmKinematics::hand_point(const Eigen::Vector4d& reach,
                                          const Eigen::Vector3d& wrist) const {
  Eigen::VectorXd q(7);
  q << reach, wrist;
  return hand_point(q);
}

}  // namespace ontogeny::learning::reaching
