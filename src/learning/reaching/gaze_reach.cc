#include "learning/reaching/gaze_reach.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"
#include "core/field_map.h"

namespace ontogeny::learning::reaching {

std::string GazeReachOptions::validate() const {
  if (!(v_radius_deg > 0.0 && std::isfinite(v_radius_deg))) {
    return fmt::format("GazeReachOptions: v_radius_deg must be > 0, got {}", v_radius_deg);
  }
  if (!(neighbourhood_radii >= 1.0 && std::isfinite(neighbourhood_radii))) {
    return fmt::format("GazeReachOptions: neighbourhood_radii must be >= 1, got {}",
                       neighbourhood_radii);
  }
  if (!(vergence_tolerance_deg > 0.0 && std::isfinite(vergence_tolerance_deg))) {
    return fmt::format("GazeReachOptions: vergence_tolerance_deg must be > 0, got {}",
                       vergence_tolerance_deg);
  }
  if (min_samples < 1) return "GazeReachOptions: min_samples must be >= 1";
  return "";
}

GazeReach::GazeReach(GazeReachOptions options)
    : options_(options), v_("V", 2, options.v_radius_deg) {
  const std::string problem = options_.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
}

bool GazeReach::learn(const Gaze& gaze, const Eigen::Vector3d& hand, const Eigen::VectorXd& head) {
  ONTOGENY_CHECK(hand.allFinite() && head.allFinite() && std::isfinite(gaze.yaw_deg) &&
                     std::isfinite(gaze.pitch_deg) && std::isfinite(gaze.vergence_deg),
                 "GazeReach::learn: a gaze, hand or head value is not finite");
  const auto v = v_.activate(Eigen::Vector2d(gaze.yaw_deg, gaze.pitch_deg));
  links_.push_back({gaze, hand, head, v.field});
  return v.created;
}

std::vector<core::PlacedMotor> GazeReach::taking_part(const Gaze& gaze) const {
  const Eigen::Vector2d g(gaze.yaw_deg, gaze.pitch_deg);
  const double reach = options_.neighbourhood_radii * options_.v_radius_deg;
  std::vector<core::PlacedMotor> placed;
  for (const Link& l : links_) {
    const double d = v_.distance(g, v_.field(l.v_field).centre);
    const double dv = std::abs(l.gaze.vergence_deg - gaze.vergence_deg);
    if (d > reach || dv > options_.vergence_tolerance_deg) continue;
    const double w = (1.0 - d / reach) * (1.0 - dv / options_.vergence_tolerance_deg);
    if (!(w > 0.0)) continue;
    placed.push_back(
        {w, Eigen::Vector3d(l.gaze.yaw_deg, l.gaze.pitch_deg, l.gaze.vergence_deg), l.hand});
  }
  return placed;
}

std::optional<GazeEstimate> GazeReach::estimate(const Gaze& gaze) const {
  const std::vector<core::PlacedMotor> placed = taking_part(gaze);
  if (static_cast<int>(placed.size()) < options_.min_samples) return std::nullopt;
  GazeEstimate out;
  out.k = core::merge_motor_local_linear(
      placed, Eigen::Vector3d(gaze.yaw_deg, gaze.pitch_deg, gaze.vergence_deg));
  out.samples = static_cast<int>(placed.size());
  return out;
}

int GazeReach::links_near(const Gaze& gaze) const {
  return static_cast<int>(taking_part(gaze).size());
}

double GazeReach::nearest_link_deg(const Gaze& gaze) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (const Link& l : links_) {
    nearest = std::min(
        nearest, std::hypot(l.gaze.yaw_deg - gaze.yaw_deg, l.gaze.pitch_deg - gaze.pitch_deg));
  }
  return nearest;
}

const GazeReach::Link* GazeReach::nearest_link(const Eigen::Vector3d& hand, double radius) const {
  const Link* best = nullptr;
  double nearest = radius;
  for (const Link& l : links_) {
    const double d = (l.hand - hand).norm();
    if (d <= nearest) {
      nearest = d;
      best = &l;
    }
  }
  return best;
}

std::optional<Eigen::VectorXd> GazeReach::head_near(const Eigen::Vector3d& hand,
                                                    double radius) const {
  const Link* best = nearest_link(hand, radius);
  if (!best) return std::nullopt;
  return best->head;
}

std::optional<Gaze> GazeReach::gaze_near(const Eigen::Vector3d& hand, double radius) const {
  const Link* best = nearest_link(hand, radius);
  if (!best) return std::nullopt;
  return best->gaze;
}

}  // namespace ontogeny::learning::reaching
