#include "learning/recognition/hand_association.h"

#include <fmt/format.h>

#include <cmath>

#include "core/check.h"

namespace ontogeny::learning::recognition {

namespace {
constexpr double kDegPerRad = 180.0 / M_PI;
}

std::string HandAssociationOptions::validate() const {
  if (!(match_deg > 0.0 && std::isfinite(match_deg))) {
    return fmt::format("HandAssociationOptions: match_deg must be > 0, got {}", match_deg);
  }
  if (!(link_radius_m > 0.0 && std::isfinite(link_radius_m))) {
    return fmt::format("HandAssociationOptions: link_radius_m must be > 0, got {}", link_radius_m);
  }
  return "";
}

reaching::Gaze gaze_of_pixel(const reaching::Gaze& fixation, const Eigen::Vector2d& pixel,
                             const body::CameraIntrinsics& camera) {
  ONTOGENY_CHECK(camera.fx > 0.0 && camera.fy > 0.0, "gaze_of_pixel: focal lengths {} and {}",
                 camera.fx, camera.fy);
  reaching::Gaze g = fixation;
  g.yaw_deg -= std::atan((pixel.x() - camera.cx) / camera.fx) * kDegPerRad;
  g.pitch_deg -= std::atan((pixel.y() - camera.cy) / camera.fy) * kDegPerRad;
  return g;
}

double gaze_distance_deg(const reaching::Gaze& a, const reaching::Gaze& b) {
  return std::hypot(a.yaw_deg - b.yaw_deg, a.pitch_deg - b.pitch_deg);
}

std::optional<reaching::Gaze> predicted_hand_gaze(const reaching::GazeReach& arm,
                                                  const Eigen::Vector3d& hand_k,
                                                  const HandAssociationOptions& options) {
  const std::string problem = options.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
  return arm.gaze_near(hand_k, options.link_radius_m);
}

bool is_hand(const reaching::Gaze& seen,
             const std::vector<std::optional<reaching::Gaze>>& predicted,
             const HandAssociationOptions& options) {
  const std::string problem = options.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
  for (const auto& p : predicted) {
    if (p && gaze_distance_deg(seen, *p) <= options.match_deg) return true;
  }
  return false;
}

}  // namespace ontogeny::learning::recognition
