#include "learning/reaching/gaze_reach.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"
#include "core/exact_json.h"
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

nlohmann::json GazeReach::state_json() const {
  nlohmann::json links = nlohmann::json::array();
  for (const Link& l : links_) {
    links.push_back({{"gaze",
                      {core::exact_number(l.gaze.yaw_deg), core::exact_number(l.gaze.pitch_deg),
                       core::exact_number(l.gaze.vergence_deg)}},
                     {"hand", core::exact_vector(l.hand)},
                     {"head", core::exact_vector(l.head)},
                     {"v_field", l.v_field}});
  }
  return {{"v", v_.to_json()}, {"links", links}};
}

void GazeReach::restore_state(const nlohmann::json& j) {
  constexpr const char* kWhat = "GazeReach::restore_state";
  core::SparseFieldMap v = core::SparseFieldMap::from_json(core::json_member(j, "v", kWhat));
  ONTOGENY_CHECK(v.dimensions() == v_.dimensions() && v.radius() == v_.radius(),
                 "{}: a V map of {} dims and radius {}, expected {} and {}", kWhat, v.dimensions(),
                 v.radius(), v_.dimensions(), v_.radius());
  const nlohmann::json& links_j = core::json_member(j, "links", kWhat);
  ONTOGENY_CHECK(links_j.is_array(), "{}: 'links' is not an array", kWhat);
  std::vector<Link> links;
  for (const nlohmann::json& l : links_j) {
    const Eigen::VectorXd g = core::exact_vector_from_json(core::json_member(l, "gaze", kWhat), 3);
    const int field = core::json_int(core::json_member(l, "v_field", kWhat), kWhat);
    ONTOGENY_CHECK(field >= 0 && field < v.size(), "{}: a link to V field {} of {}", kWhat, field,
                   v.size());
    links.push_back({{g[0], g[1], g[2]},
                     core::exact_vector_from_json(core::json_member(l, "hand", kWhat), 3),
                     core::exact_vector_from_json(core::json_member(l, "head", kWhat)),
                     field});
  }
  v_ = std::move(v);
  links_ = std::move(links);
}

}  // namespace ontogeny::learning::reaching
