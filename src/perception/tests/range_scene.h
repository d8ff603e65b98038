#pragma once
// A synthetic range scene for perception's tests: boxes on a black table (z = 0), ray-cast
// exactly, seen by the paper's SR-4000 (176x144 pixels at 0.23 deg a pixel).

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>
#include <vector>

#include "perception/range_image.h"

namespace ontogeny::perception::range_scene {

constexpr double kDeg = M_PI / 180.0;
constexpr double kExactSurface = 1e-4;  // m: float depth round-off at about a metre

// The paper's camera: 176x144 pixels at 0.23 deg a pixel.
inline body::CameraIntrinsics sr4000() {
  body::CameraIntrinsics c;
  c.width = 176;
  c.height = 144;
  c.fx = c.fy = 1.0 / std::tan(0.23 * kDeg);
  c.cx = 88;
  c.cy = 72;
  return c;
}

// A camera at `eye` looking at `target`, robot z up: the optical frame (x right, y down,
// z forward) in the robot frame.
inline Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();  // straight down: image x along robot x
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << x, y, z;
  X.translation() = eye;
  return X;
}

struct Box {
  Eigen::Vector3d lo, hi;
  float amplitude = 0.8f;
  double distance_to_surface(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
    const Eigen::Vector3d q = (p - c).cwiseAbs() - h;
    const double outside = q.cwiseMax(0.0).norm();
    return outside > 0 ? outside : -q.maxCoeff();
  }
};

// A black table (z = 0) with boxes on it, ray-cast exactly.
struct Scene {
  std::vector<Box> boxes;
  float table_amplitude = 0.05f;

  // Ray o + t d; nearest hit: t, amplitude and which box (-1 for the table).
  std::optional<std::tuple<double, float, int>> cast(const Eigen::Vector3d& o,
                                                     const Eigen::Vector3d& d) const {
    double best = std::numeric_limits<double>::infinity();
    float amp = 0;
    int which = -2;
    if (d.z() < 0) {
      best = -o.z() / d.z();
      amp = table_amplitude;
      which = -1;
    }
    for (int b = 0; b < static_cast<int>(boxes.size()); ++b) {
      double t0 = 0, t1 = std::numeric_limits<double>::infinity();
      bool hit = true;
      for (int a = 0; a < 3 && hit; ++a) {
        const double inv = 1.0 / d[a];
        double ta = (boxes[b].lo[a] - o[a]) * inv, tb = (boxes[b].hi[a] - o[a]) * inv;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        hit = t0 <= t1;
      }
      if (hit && t0 < best) {
        best = t0;
        amp = boxes[b].amplitude;
        which = b;
      }
    }
    if (which == -2) return std::nullopt;
    return std::tuple{best, amp, which};
  }

  // The frame the camera sees, and which box each pixel shows (-1 table, -2 nothing).
  RangeFrame render(const body::CameraIntrinsics& cam, const Eigen::Isometry3d& X_RC,
                    std::vector<int>* owner = nullptr) const {
    RangeFrame f;
    f.depth.width = cam.width;
    f.depth.height = cam.height;
    const auto n = static_cast<std::size_t>(cam.width) * cam.height;
    f.depth.metres.assign(n, 0.0f);
    f.amplitude.assign(n, 0.0f);
    f.confidence.assign(n, 1.0f);
    if (owner) owner->assign(n, -2);
    for (int v = 0; v < cam.height; ++v) {
      for (int u = 0; u < cam.width; ++u) {
        const Eigen::Vector3d ray_C = back_project(cam, u, v, 1.0);  // unit depth
        const auto hit = cast(X_RC.translation(), X_RC.linear() * ray_C);
        if (!hit) continue;
        const int i = v * cam.width + u;
        f.depth.metres[i] = static_cast<float>(std::get<0>(*hit));  // t along a unit-depth ray
        f.amplitude[i] = std::get<1>(*hit);
        if (owner) (*owner)[i] = std::get<2>(*hit);
      }
    }
    return f;
  }
};

inline RangeSegmentationOptions over_table() {
  RangeSegmentationOptions o;
  o.region_of_interest = {Eigen::Vector3d(-0.5, -0.5, 0.005), Eigen::Vector3d(0.5, 0.5, 0.5)};
  return o;
}

inline Box box_at(double x, double y, double size = 0.10, double height = 0.05) {
  return {{x - size / 2, y - size / 2, 0.0}, {x + size / 2, y + size / 2, height}};
}

inline const Eigen::Isometry3d kOverhead = look_at({0.0, 0.0, 1.2}, {0.0, 0.0, 0.0});

}  // namespace ontogeny::perception::range_scene
