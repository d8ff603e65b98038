#include "perception/neighbourhood_truncation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"
#include "core/profile.h"

namespace ontogeny::perception {
namespace {

constexpr float kNoDepth = std::numeric_limits<float>::infinity();

// Per pixel, the depth to judge occlusion by: the filtered depth of every object's points (less
// noisy than the raw reading), the raw reading elsewhere; kNoDepth where there is none.
std::vector<float> scene_depth(const RangeFrame& frame, const Eigen::Isometry3d& X_RC,
                               const RangeSegmentation& seg, int width) {
  std::vector<float> z(frame.depth.metres.size(), kNoDepth);
  for (std::size_t i = 0; i < z.size(); ++i) {
    const float d = frame.depth.metres[i];
    if (d > 0.0f && std::isfinite(d)) z[i] = d;
  }
  const Eigen::Isometry3d X_CR = X_RC.inverse();
  for (const ObjectCloud& o : seg.objects) {
    for (std::size_t k = 0; k < o.points_R.size(); ++k) {
      const auto i = static_cast<std::size_t>(o.pixels[k].y()) * width + o.pixels[k].x();
      z[i] = static_cast<float>((X_CR * o.points_R[k]).z());
    }
  }
  return z;
}

// Per pixel, its depth where it is the near side of an occluding edge (a pixel at most two away
// reads at least `jump` farther), kNoDepth elsewhere.
std::vector<float> occluder_depth(const std::vector<float>& z, int width, int height, double jump) {
  std::vector<float> out(z.size(), kNoDepth);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const float near = z[static_cast<std::size_t>(v) * width + u];
      if (near == kNoDepth) continue;
      bool edge = false;
      for (int dv = -2; dv <= 2 && !edge; ++dv) {
        for (int du = -2; du <= 2 && !edge; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu < 0 || vv < 0 || uu >= width || vv >= height) continue;
          const float far = z[static_cast<std::size_t>(vv) * width + uu];
          edge = far != kNoDepth && far > near + jump;
        }
      }
      if (edge) out[static_cast<std::size_t>(v) * width + u] = near;
    }
  }
  return out;
}

}  // namespace

std::string TruncationOptions::validate() const {
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    return fmt::format("TruncationOptions: radius must be > 0 metres, got {}", radius);
  }
  if (!(occluder_jump > 0.0) || !std::isfinite(occluder_jump)) {
    return fmt::format("TruncationOptions: occluder_jump must be > 0 metres, got {}",
                       occluder_jump);
  }
  return "";
}

int NeighbourhoodTruncation::count() const {
  int n = 0;
  for (std::size_t i = 0; i < occluded.size(); ++i) n += truncated(i) ? 1 : 0;
  return n;
}

NeighbourhoodTruncation truncated_neighbourhoods(const RangeFrame& frame,
                                                 const body::CameraIntrinsics& camera,
                                                 const Eigen::Isometry3d& X_RC,
                                                 const RangeSegmentation& seg, int object,
                                                 const TruncationOptions& options) {
  const core::ProfileScope scope(core::ProfileSection::kDetectors);
  const std::string problem = options.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
  const int W = camera.width, H = camera.height;
  const auto n = static_cast<std::size_t>(W) * H;
  ONTOGENY_CHECK(frame.depth.metres.size() == n && seg.labels.size() == n && seg.extent.size() == n,
                 "truncated_neighbourhoods: frame and segmentation must have {} pixels, got {}, "
                 "{} and {}",
                 n, frame.depth.metres.size(), seg.labels.size(), seg.extent.size());
  ONTOGENY_CHECK(object >= 0 && object < static_cast<int>(seg.objects.size()),
                 "truncated_neighbourhoods: object {} outside the {} objects", object,
                 seg.objects.size());
  const std::vector<float> z = scene_depth(frame, X_RC, seg, W);
  const std::vector<float> occluder = occluder_depth(z, W, H, options.occluder_jump);
  const ObjectCloud& o = seg.objects[static_cast<std::size_t>(object)];
  NeighbourhoodTruncation out;
  out.occluded.assign(o.points_R.size(), false);
  out.cut.assign(o.points_R.size(), false);
  const double r2 = options.radius * options.radius;
  for (std::size_t k = 0; k < o.points_R.size(); ++k) {
    const int u = o.pixels[k].x(), v = o.pixels[k].y();
    const double d = z[static_cast<std::size_t>(v) * W + u];
    // The neighbourhood's disc in the image, a pixel's margin added.
    const int r = static_cast<int>(std::ceil(options.radius * std::max(camera.fx, camera.fy) / d));
    for (int vv = std::max(0, v - r); vv <= std::min(H - 1, v + r); ++vv) {
      for (int uu = std::max(0, u - r); uu <= std::min(W - 1, u + r); ++uu) {
        if ((uu - u) * (uu - u) + (vv - v) * (vv - v) > r * r) continue;
        const auto i = static_cast<std::size_t>(vv) * W + uu;
        if (occluder[i] + options.occluder_jump < d) out.occluded[k] = true;
        if (seg.extent[i] == object || z[i] == kNoDepth || out.cut[k]) continue;
        const Eigen::Vector3d q_R = X_RC * back_project(camera, uu, vv, frame.depth.metres[i]);
        out.cut[k] = (q_R - o.points_R[k]).squaredNorm() < r2;
      }
    }
  }
  return out;
}

}  // namespace ontogeny::perception
