#pragma once
// A Body without physics for the saccade learner's tests: an iCub-like head (neck pitch, roll,
// yaw; eyes tilt, version, vergence, at the iCub's joint ranges) and the left camera, a pinhole
// with radial distortion, looking at one point target. The target's pixel is a closed-form
// function of the joint angles; the focal length and distortion are unknown to the learner.
// The eyes sit ahead of and above the neck axes, so neck rotations also translate the camera
// (parallax) and the neck's retinal effect depends on the target's distance.

#include <cmath>
#include <optional>

#include "body/testing/slewing_joints.h"

namespace ontogeny::learning::saccades::testing {

class FakeHead : public body::testing::SlewingJointsBody {
 public:
  static constexpr int kWidth = 320, kHeight = 240;

  explicit FakeHead(double focal_px = 257.0, double distortion = -0.08)
      : focal_(focal_px), k1_(distortion) {
    // iCub ranges (degrees): eyes tilt -35..15, version -50..50, vergence 0..90 (here 0..50);
    // neck pitch -40..30, roll -20..20, yaw -55..55.
    const double d = M_PI / 180.0;
    add_group({"eyes",
               {"eyes_tilt", "eyes_version", "eyes_vergence"},
               Eigen::Vector3d(-35 * d, -30 * d, 0),
               Eigen::Vector3d(15 * d, 30 * d, 50 * d)},
              6.0, Eigen::Vector3d(0, 0, 10 * d));
    add_group({"neck",
               {"neck_pitch", "neck_roll", "neck_yaw"},
               Eigen::Vector3d(-40 * d, -20 * d, -55 * d),
               Eigen::Vector3d(30 * d, 20 * d, 55 * d)},
              2.0);
  }

  void set_target(const Eigen::Vector3d& p) { target_ = p; }
  const Eigen::Vector3d& target() const { return target_; }

  // The target's pixel in the left camera, or nullopt if behind it or off the image.
  std::optional<Eigen::Vector2d> target_pixel() const {
    const Eigen::Vector3d c = to_camera(target_);
    if (c.z() <= 0.05) return std::nullopt;
    const Eigen::Vector2d n(c.x() / c.z(), c.y() / c.z());
    const Eigen::Vector2d u = n * (1.0 + k1_ * n.squaredNorm());
    const Eigen::Vector2d px(kWidth / 2.0 + focal_ * u.x(), kHeight / 2.0 - focal_ * u.y());
    if (px.x() < 0 || px.x() >= kWidth || px.y() < 0 || px.y() >= kHeight) return std::nullopt;
    return px;
  }

  // Puts the target where the camera sees it at `pixel`, `depth` metres along the view.
  void place_target_at(const Eigen::Vector2d& pixel, double depth) {
    const Eigen::Vector2d u((pixel.x() - kWidth / 2.0) / focal_,
                            (kHeight / 2.0 - pixel.y()) / focal_);
    Eigen::Vector2d n = u;  // invert the distortion by fixed-point iteration
    for (int i = 0; i < 20; ++i) n = u / (1.0 + k1_ * n.squaredNorm());
    const Eigen::Vector3d c = depth * Eigen::Vector3d(n.x(), n.y(), 1.0);
    target_ = camera_position() + camera_rotation() * c;
  }

 private:
  // Head frame: x right, y up, z forward; rotations about x (pitch, tilt) and y (yaw, version).
  static Eigen::Matrix3d rot_x(double a) {
    Eigen::Matrix3d r;
    r << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
    return r;
  }
  static Eigen::Matrix3d rot_y(double a) {
    Eigen::Matrix3d r;
    r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
    return r;
  }
  static Eigen::Matrix3d rot_z(double a) {
    Eigen::Matrix3d r;
    r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
    return r;
  }
  Eigen::Matrix3d neck_rotation() const {
    const Eigen::VectorXd q = joint_positions("neck");
    // Positive pitch looks down, positive yaw looks left (the learner need not know).
    return rot_y(q[2]) * rot_x(q[0]) * rot_z(q[1]);
  }
  Eigen::Matrix3d camera_rotation() const {
    const Eigen::VectorXd e = joint_positions("eyes");
    const double left_yaw = e[1] + 0.5 * e[2];  // version plus half the vergence
    return neck_rotation() * rot_y(left_yaw) * rot_x(-e[0]);
  }
  Eigen::Vector3d camera_position() const {
    return neck_rotation() * Eigen::Vector3d(-0.034, 0.11, 0.06);  // left eye, head frame
  }
  Eigen::Vector3d to_camera(const Eigen::Vector3d& p) const {
    return camera_rotation().transpose() * (p - camera_position());
  }

  double focal_;
  double k1_;
  Eigen::Vector3d target_ = Eigen::Vector3d(0, 0.1, 1.0);
};

}  // namespace ontogeny::learning::saccades::testing
