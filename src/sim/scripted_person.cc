#include "sim/scripted_person.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace ontogeny::sim {

namespace {

// Uniform in [0, 1) from the top 53 bits of one draw: portable across standard libraries.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}
bool chance(std::mt19937_64& rng, double p) { return uniform01(rng) < p; }

// Progress along a leg at fraction u of its duration, in [0, 1].
double shape(Interpolation interpolation, double u) {
  u = std::clamp(u, 0.0, 1.0);
  if (interpolation == Interpolation::kLinear) return u;
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

std::string check_positive_range(const char* lo_name, double lo, const char* hi_name, double hi) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo >= 0 && lo <= hi)) {
    return std::string(lo_name) + " .. " + hi_name + " must satisfy 0 <= " + lo_name +
           " <= " + hi_name + "; got " + std::to_string(lo) + " .. " + std::to_string(hi);
  }
  return "";
}

std::string check_probability(const char* name, double p) {
  if (!(p >= 0 && p <= 1))
    return std::string(name) + " = " + std::to_string(p) + " is not in 0 .. 1";
  return "";
}

}  // namespace

std::string RandomScriptOptions::validate() const {
  for (const std::string& problem : {
           check_positive_range("min_duration", min_duration, "max_duration", max_duration),
           check_positive_range("sudden_min_duration", sudden_min_duration, "sudden_max_duration",
                                sudden_max_duration),
           check_positive_range("min_pause", min_pause, "max_pause", max_pause),
           check_probability("sudden_probability", sudden_probability),
           check_probability("depth_probability", depth_probability),
           check_probability("pause_probability", pause_probability),
       }) {
    if (!problem.empty()) return problem;
  }
  if (!(depth_axis.allFinite() && depth_axis.norm() > 0)) return "depth_axis must be non-zero";
  return "";
}

ScriptedPerson::ScriptedPerson(const Eigen::Vector3d& start_W, std::vector<Waypoint> waypoints,
                               Interpolation interpolation)
    : start_(start_W), waypoints_(std::move(waypoints)), interpolation_(interpolation) {
  ONTOGENY_CHECK(start_.allFinite(), "ScriptedPerson: non-finite start");
  double t = 0;
  for (std::size_t i = 0; i < waypoints_.size(); ++i) {
    const Waypoint& w = waypoints_[i];
    ONTOGENY_CHECK(w.p_W.allFinite() && std::isfinite(w.duration) && w.duration >= 0 &&
                       std::isfinite(w.pause) && w.pause >= 0,
                   "ScriptedPerson: waypoint {} needs a finite position and finite duration, "
                   "pause >= 0; got duration {}, pause {}",
                   i, w.duration, w.pause);
    t += w.duration;
    arrival_.push_back(t);
    t += w.pause;
    leave_.push_back(t);
  }
}

Eigen::Vector3d ScriptedPerson::position_at(double t) const {
  if (waypoints_.empty() || t <= 0) return start_;
  // The leg in progress: the first waypoint not yet left.
  const auto it = std::upper_bound(leave_.begin(), leave_.end(), t);
  if (it == leave_.end()) return waypoints_.back().p_W;
  const std::size_t i = static_cast<std::size_t>(it - leave_.begin());
  const Eigen::Vector3d& from = i == 0 ? start_ : waypoints_[i - 1].p_W;
  const Waypoint& to = waypoints_[i];
  if (t >= arrival_[i]) return to.p_W;  // pausing
  const double t0 = arrival_[i] - to.duration;
  const double s = shape(interpolation_, (t - t0) / to.duration);  // duration > 0 here
  return from + s * (to.p_W - from);
}

bool ScriptedPerson::finished(double t) const { return t >= total_duration(); }

void ScriptedPerson::apply(MujocoBody& body, const std::string& mocap_body, double t) const {
  body.world().set_mocap_position(mocap_body, position_at(t));
}

double ScriptedPerson::total_duration() const { return leave_.empty() ? 0.0 : leave_.back(); }

double ScriptedPerson::arrival_time(int i) const {
  return arrival_.at(static_cast<std::size_t>(i));
}

ScriptedPerson ScriptedPerson::random_script(std::mt19937_64& rng, const PositionBox& box,
                                             int n_waypoints, const RandomScriptOptions& o) {
  ONTOGENY_CHECK(n_waypoints >= 1, "random_script: n_waypoints = {}; expected >= 1", n_waypoints);
  ONTOGENY_CHECK(
      box.lo.allFinite() && box.hi.allFinite() && (box.lo.array() < box.hi.array()).all(),
      "random_script: the box needs lo < hi on every axis");
  const std::string problem = o.validate();
  ONTOGENY_CHECK(problem.empty(), "random_script: {}", problem);
  auto random_point = [&] {
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) p[k] = uniform(rng, box.lo[k], box.hi[k]);
    return p;
  };
  const Eigen::Vector3d axis = o.depth_axis.normalized();
  // The box's extent along the depth axis: the range of axis . p over its corners.
  double d_lo = 0, d_hi = 0;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1) ? box.hi.x() : box.lo.x(),
                                 (c & 2) ? box.hi.y() : box.lo.y(),
                                 (c & 4) ? box.hi.z() : box.lo.z());
    const double d = axis.dot(corner);
    d_lo = c == 0 ? d : std::min(d_lo, d);
    d_hi = c == 0 ? d : std::max(d_hi, d);
  }

  // Kinds of leg: drawn per leg; with three or more legs, at least one of each is forced onto a
  // random leg.
  enum Kind { kOrdinary, kSudden, kDepth };
  std::vector<Kind> kinds(n_waypoints);
  std::vector<bool> pauses(n_waypoints);
  for (int i = 0; i < n_waypoints; ++i) {
    kinds[i] = chance(rng, o.depth_probability)    ? kDepth
               : chance(rng, o.sudden_probability) ? kSudden
                                                   : kOrdinary;
    pauses[i] = chance(rng, o.pause_probability);
  }
  if (n_waypoints >= 3) {
    auto force = [&](Kind kind) {
      if (std::find(kinds.begin(), kinds.end(), kind) != kinds.end()) return;
      // A leg whose kind is not the only one of its kind.
      for (;;) {
        const int i = static_cast<int>(rng() % static_cast<std::uint64_t>(n_waypoints));
        if (std::count(kinds.begin(), kinds.end(), kinds[i]) > 1) {
          kinds[i] = kind;
          return;
        }
      }
    };
    force(kSudden);
    force(kDepth);
    if (std::find(pauses.begin(), pauses.end(), true) == pauses.end()) {
      pauses[rng() % static_cast<std::uint64_t>(n_waypoints)] = true;
    }
  }

  const Eigen::Vector3d start = random_point();
  Eigen::Vector3d at = start;
  std::vector<Waypoint> legs;
  for (int i = 0; i < n_waypoints; ++i) {
    Waypoint w;
    if (kinds[i] == kDepth) {
      // To the other end along the depth axis, within a quarter of the extent of it.
      const double d = axis.dot(at);
      const double u = uniform(rng, 0.0, 0.25);
      const double target =
          d > 0.5 * (d_lo + d_hi) ? d_lo + u * (d_hi - d_lo) : d_hi - u * (d_hi - d_lo);
      w.p_W = (at + (target - d) * axis).cwiseMax(box.lo).cwiseMin(box.hi);
    } else {
      w.p_W = random_point();
    }
    w.duration = kinds[i] == kSudden ? uniform(rng, o.sudden_min_duration, o.sudden_max_duration)
                                     : uniform(rng, o.min_duration, o.max_duration);
    w.pause = pauses[i] ? uniform(rng, o.min_pause, o.max_pause) : 0.0;
    at = w.p_W;
    legs.push_back(w);
  }
  return ScriptedPerson(start, std::move(legs), o.interpolation);
}

std::vector<Waypoint> ScriptedPerson::occluder_pass(const Eigen::Vector3d& p_camera_W,
                                                    const Eigen::Vector3d& p_occluder_W,
                                                    double behind, double half_length,
                                                    double approach_duration, double pass_duration,
                                                    double pause) {
  const Eigen::Vector3d ray = p_occluder_W - p_camera_W;
  // Across the line of sight, horizontally.
  const Eigen::Vector3d across = ray.cross(Eigen::Vector3d::UnitZ());
  ONTOGENY_CHECK(ray.norm() > 0 && across.norm() > 1e-9 * ray.norm(),
                 "occluder_pass: the line of sight from the camera to the occluder must be "
                 "non-zero and not vertical");
  ONTOGENY_CHECK(
      behind > 0 && half_length > 0 && approach_duration >= 0 && pass_duration > 0 && pause >= 0,
      "occluder_pass: needs behind > 0, half_length > 0, pass_duration > 0, approach_duration "
      ">= 0, pause >= 0");
  const Eigen::Vector3d mid = p_occluder_W + behind * ray.normalized();
  const Eigen::Vector3d side = half_length * across.normalized();
  return {Waypoint{mid - side, approach_duration, pause}, Waypoint{mid + side, pass_duration, 0.0}};
}

}  // namespace ontogeny::sim
