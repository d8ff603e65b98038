#pragma once
// A Body without physics for the learner's tests: a planar 2-joint arm with a green fingertip
// disc, a pan/tilt pinhole camera looking down on a white table, and green objects. Joints slew
// toward their set-points at a fixed speed. It implements only the Body interface, so passing
// tests here shows the learners need nothing else.

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "body/testing/slewing_joints.h"

namespace ontogeny::learning::handeye::testing {

class FakeBody : public body::testing::SlewingJointsBody {
 public:
  FakeBody() {
    add_group({"eye", {"pan", "tilt"}, Eigen::Vector2d(-0.6, -0.35), Eigen::Vector2d(0.6, 0.35)},
              8.0);
    add_group({"arm", {"shoulder", "elbow"}, Eigen::Vector2d(-1.3, 0.0), Eigen::Vector2d(1.3, 2.3)},
              3.0, Eigen::Vector2d(0.0, 1.0));
  }

  // --- world access for the tests -------------------------------------------------------------
  Eigen::Vector2d fingertip() const {
    const Eigen::VectorXd q = joint_positions("arm");
    return shoulder_ + kUpper * Eigen::Vector2d(-std::sin(q[0]), std::cos(q[0])) +
           kFore * Eigen::Vector2d(-std::sin(q[0] + q[1]), std::cos(q[0] + q[1]));
  }
  Eigen::Vector2d fingertip_at(const Eigen::Vector2d& q) const {
    return shoulder_ + kUpper * Eigen::Vector2d(-std::sin(q[0]), std::cos(q[0])) +
           kFore * Eigen::Vector2d(-std::sin(q[0] + q[1]), std::cos(q[0] + q[1]));
  }
  void add_object(const Eigen::Vector2d& p) { objects_.push_back(p); }
  void clear_objects() { objects_.clear(); }
  void set_frames_dropped(bool dropped) { drop_frames_ = dropped; }
  static constexpr double kObjectRadius = 0.025;
  static constexpr double kProbeRadius = 0.012;

  // --- Body ------------------------------------------------------------------------------------
  std::vector<std::string> camera_names() const override { return {"eye"}; }
  body::CameraIntrinsics camera_intrinsics(std::string_view) const override {
    return {kWidth, kHeight, kFocal, kFocal, kWidth / 2.0, kHeight / 2.0};
  }
  body::ImageRGB capture_rgb(std::string_view) override {
    if (drop_frames_) return {};
    body::ImageRGB img(kWidth, kHeight);
    std::fill(img.pixels.begin(), img.pixels.end(), 235);
    draw(img, fingertip(), 0.018);
    for (const auto& o : objects_) draw(img, o, kObjectRadius);
    return img;
  }
  body::DepthImage capture_depth(std::string_view) override { return {}; }
  std::vector<std::string> touch_sensor_names() const override { return {"touch"}; }
  double touch(std::string_view) const override {
    for (const auto& o : objects_) {
      if ((fingertip() - o).norm() < kObjectRadius + kProbeRadius) return 1.0;
    }
    return 0.0;
  }

 private:
  static constexpr int kWidth = 320, kHeight = 240;
  static constexpr double kFocal = 257.0;  // px: a 50-degree vertical field of view
  static constexpr double kUpper = 0.25, kFore = 0.25;
  static constexpr double kCameraHeight = 1.2, kCameraY = 0.2;

  // Pinhole camera looking down, rotated by pan (about world y) and tilt (about world x).
  bool project(const Eigen::Vector2d& p, Eigen::Vector2d& pixel, double& depth) const {
    const Eigen::VectorXd e = joint_positions("eye");
    Eigen::Vector3d d(p.x(), p.y() - kCameraY, -kCameraHeight);
    const double cp = std::cos(e[0]), sp = std::sin(e[0]), ct = std::cos(e[1]), st = std::sin(e[1]);
    // Undo pan, then tilt: coordinates in the camera frame (x right, y up in image, -z forward).
    const Eigen::Vector3d a(cp * d.x() + sp * d.z(), d.y(), -sp * d.x() + cp * d.z());
    const Eigen::Vector3d c(a.x(), ct * a.y() + st * a.z(), -st * a.y() + ct * a.z());
    if (c.z() >= 0) return false;
    depth = -c.z();
    pixel = {kWidth / 2.0 + kFocal * c.x() / depth, kHeight / 2.0 - kFocal * c.y() / depth};
    return true;
  }
  void draw(body::ImageRGB& img, const Eigen::Vector2d& p, double radius) const {
    Eigen::Vector2d px;
    double depth = 0;
    if (!project(p, px, depth)) return;
    const double r = kFocal * radius / depth;
    for (int y = std::max(0, int(px.y() - r - 1)); y < std::min(kHeight, int(px.y() + r + 2));
         ++y) {
      for (int x = std::max(0, int(px.x() - r - 1)); x < std::min(kWidth, int(px.x() + r + 2));
           ++x) {
        if (std::hypot(x + 0.5 - px.x(), y + 0.5 - px.y()) <= r) {
          std::uint8_t* c = img.at(x, y);
          c[0] = 30;
          c[1] = 210;
          c[2] = 30;
        }
      }
    }
  }

  std::vector<Eigen::Vector2d> objects_;
  Eigen::Vector2d shoulder_{-0.1, 0.0};
  bool drop_frames_ = false;
};

}  // namespace ontogeny::learning::handeye::testing
