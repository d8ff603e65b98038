#include "sim/range_camera.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "sim/model_template.h"

namespace ontogeny::sim {

std::string RangeCameraOptions::validate() const {
  for (const std::string& problem : {
           check_range("depth_noise_std", depth_noise_std, 0.0, 1.0),
           check_range("full_confidence_amplitude", full_confidence_amplitude, 1e-3, 1.0),
           check_range("full_confidence_incidence_deg", full_confidence_incidence_deg, 0.0, 89.0),
           check_range("zero_confidence_incidence_deg", zero_confidence_incidence_deg, 1.0, 90.0),
           check_range("max_range", max_range, 0.1, 100.0),
       }) {
    if (!problem.empty()) return problem;
  }
  if (!(zero_confidence_incidence_deg > full_confidence_incidence_deg)) {
    return "zero_confidence_incidence_deg must exceed full_confidence_incidence_deg";
  }
  return "";
}

body::RangeFrame capture_range(MujocoBody& body, std::string_view camera,
                               const RangeCameraOptions& o, std::mt19937_64& rng) {
  const std::string problem = o.validate();
  ONTOGENY_CHECK(problem.empty(), "range camera: {}", problem);
  const body::CameraIntrinsics k = body.camera_intrinsics(camera);
  body::ImageRGB rgb;
  body::DepthImage truth;
  body.capture_rgb_depth(camera, &rgb, &truth);
  const int w = k.width, h = k.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;

  // The point of pixel (u, v) in the optical frame (x right, y down, z forward); valid if hit.
  auto depth_at = [&](int u, int v) { return truth.metres[static_cast<std::size_t>(v) * w + u]; };
  auto valid = [&](float z) { return z > 0.0f && z <= o.max_range; };
  auto point = [&](int u, int v) {
    const double z = depth_at(u, v);
    return Eigen::Vector3d((u + 0.5 - k.cx) / k.fx * z, (v + 0.5 - k.cy) / k.fy * z, z);
  };
  // Difference along one image axis, on the side whose depth is closer to the centre's.
  auto difference = [&](int u, int v, int du, int dv, Eigen::Vector3d* out) {
    const float z = depth_at(u, v);
    bool found = false;
    double best = 0.0;
    for (int s : {1, -1}) {
      const int uu = u + s * du, vv = v + s * dv;
      if (uu < 0 || vv < 0 || uu >= w || vv >= h || !valid(depth_at(uu, vv))) continue;
      const double gap = std::abs(depth_at(uu, vv) - z);
      if (!found || gap < best) {
        best = gap;
        found = true;
        *out = s * (point(uu, vv) - point(u, v));
      }
    }
    return found;
  };

  const double cos_full = std::cos(o.full_confidence_incidence_deg * M_PI / 180.0);
  const double cos_zero = std::cos(o.zero_confidence_incidence_deg * M_PI / 180.0);
  std::normal_distribution<double> noise(0.0, 1.0);

  body::RangeFrame frame;
  frame.depth.width = w;
  frame.depth.height = h;
  frame.depth.metres.assign(n, 0.0f);
  frame.confidence.assign(n, 0.0f);
  frame.amplitude.assign(n, 0.0f);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const double deviate = noise(rng);  // drawn for every pixel: reproducible streams
      const std::uint8_t* c = rgb.at(u, v);
      const double amplitude = (c[0] + c[1] + c[2]) / (3.0 * 255.0);
      frame.amplitude[i] = static_cast<float>(amplitude);
      const float z = depth_at(u, v);
      if (!valid(z)) continue;
      frame.depth.metres[i] = static_cast<float>(std::max(1e-3, z + o.depth_noise_std * deviate));
      // Incidence from the normal of the true surface.
      Eigen::Vector3d du, dv;
      double incidence_term = 0.0;
      if (difference(u, v, 1, 0, &du) && difference(u, v, 0, 1, &dv)) {
        const Eigen::Vector3d normal = du.cross(dv);
        if (normal.norm() > 0) {
          const double cos_incidence = std::abs(normal.normalized().dot(point(u, v).normalized()));
          incidence_term = std::clamp((cos_incidence - cos_zero) / (cos_full - cos_zero), 0.0, 1.0);
        }
      }
      const double amplitude_term = std::min(1.0, amplitude / o.full_confidence_amplitude);
      frame.confidence[i] = static_cast<float>(amplitude_term * incidence_term);
    }
  }
  return frame;
}

}  // namespace ontogeny::sim
