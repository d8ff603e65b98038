#pragma once
// A scripted person: plays a trajectory of waypoints on a mocap body (paper 002 Sec. III: the
// human who moves the cup, or the blue marker on a chopstick, in front of the NAO). Experiments
// drive it; no learner sees it.
//
// Frames and units: positions p_W in the MuJoCo world frame, metres; times in seconds since the
// script's start (t = 0 at `start`).

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "sim/mujoco_body.h"

namespace ontogeny::sim {

// One leg of a script: move from where the previous leg ended to p_W in `duration` seconds, then
// rest there for `pause` seconds. duration 0 is a jump.
struct Waypoint {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double duration = 1.0;
  double pause = 0.0;
};

enum class Interpolation {
  kLinear,       // constant speed along each leg
  kMinimumJerk,  // s(u) = 10u^3 - 15u^4 + 6u^5: rest to rest, smooth as a human arm (Flash and
                 // Hogan 1985)
};

// An axis-aligned box of positions, world frame, metres.
struct PositionBox {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();
};

// How random_script draws its legs. Durations and pauses in seconds.
struct RandomScriptOptions {
  double min_duration = 0.8;  // an ordinary move
  double max_duration = 2.0;
  double sudden_probability = 0.25;  // a leg is a sudden move ...
  double sudden_min_duration = 0.1;  // ... this short
  double sudden_max_duration = 0.25;
  double depth_probability = 0.25;  // a leg changes only the distance to the robot (see below)
  double pause_probability = 0.5;   // a leg ends in a pause ...
  double min_pause = 0.5;           // ... this long
  double max_pause = 2.0;
  // The direction "away from the robot" in the world (NAO platform: +x). A depth leg keeps the
  // position across it and moves along it into the quarter of the box at the far end from where
  // it is: a change of distance of at least a quarter of the box's extent along it.
  Eigen::Vector3d depth_axis = Eigen::Vector3d::UnitX();
  Interpolation interpolation = Interpolation::kMinimumJerk;

  // "" if usable, else a message naming the first bad field.
  std::string validate() const;
};

class ScriptedPerson {
 public:
  // Starts at `start_W` at t = 0 and plays `waypoints` in order. A negative or non-finite duration
  // or pause, or a non-finite position, is a failed check (core::InternalError).
  ScriptedPerson(const Eigen::Vector3d& start_W, std::vector<Waypoint> waypoints,
                 Interpolation interpolation = Interpolation::kMinimumJerk);

  // Position at time t: `start` for t <= 0, the last waypoint once finished(t); in between
  // interpolated along the current leg (holding still during pauses). At the arrival time of a
  // waypoint it is exactly that waypoint.
  Eigen::Vector3d position_at(double t) const;
  // True once every leg and pause has been played (t >= total_duration()).
  bool finished(double t) const;
  // Moves `mocap_body` of `body` to position_at(t). Throws what set_mocap_position throws.
  void apply(MujocoBody& body, const std::string& mocap_body, double t) const;

  double total_duration() const;
  // When waypoint i is reached (before its pause), s.
  double arrival_time(int i) const;
  const Eigen::Vector3d& start() const { return start_; }
  const std::vector<Waypoint>& waypoints() const { return waypoints_; }
  Interpolation interpolation() const { return interpolation_; }

  // A random script of n_waypoints legs inside `box`, starting at a random point of it, with
  // pauses, sudden moves and depth changes as `options` draws them; if n_waypoints >= 3 it has
  // at least one of each. Deterministic for the state of `rng` (its own arithmetic on the raw
  // 64-bit output, not std:: distributions, so the script is the same on every standard library).
  // n_waypoints < 1, an empty or inverted box, or bad options are a failed check
  // (core::InternalError).
  static ScriptedPerson random_script(std::mt19937_64& rng, const PositionBox& box, int n_waypoints,
                                      const RandomScriptOptions& options = {});

  // Two legs that pass behind an occluder as seen from a camera: first to A (taking
  // approach_duration, then pause), then across to B in pass_duration. The midpoint of A-B lies
  // on the ray from the camera through the occluder's centre, `behind` metres beyond the
  // centre; A and B lie half_length either side of it, horizontally and across the line of
  // sight. Both interpolations pass the midpoint at half the pass. A zero or vertical line of
  // sight, or a non-positive length or duration, is a failed check (core::InternalError).
  static std::vector<Waypoint> occluder_pass(const Eigen::Vector3d& p_camera_W,
                                             const Eigen::Vector3d& p_occluder_W, double behind,
                                             double half_length, double approach_duration,
                                             double pass_duration, double pause = 0.0);

 private:
  Eigen::Vector3d start_;
  std::vector<Waypoint> waypoints_;
  Interpolation interpolation_;
  std::vector<double> arrival_;  // arrival_[i]: when waypoint i is reached
  std::vector<double> leave_;    // leave_[i]: when its pause ends
};

}  // namespace ontogeny::sim
