#include "experiments/infant/experimenter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ontogeny::experiments::infant {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The minimum-jerk profile: 0 at s = 0, 1 at s = 1, with zero velocity and acceleration at both.
double minimum_jerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

}  // namespace

Leg::Leg(const ToyPose& from, const Eigen::Vector3d& to, const ExperimenterOptions& o,
         std::mt19937_64& rng)
    : from_(from), to_(to) {
  move_s_ = uniform(rng, o.leg_min_s, o.leg_max_s);
  angle_rad_ = uniform(rng, o.turn_min_deg, o.turn_max_deg) * kDeg;
  std::normal_distribution<double> n(0.0, 1.0);
  axis_ = Eigen::Vector3d(n(rng), n(rng), n(rng));
  if (axis_.norm() < 1e-9) axis_ = Eigen::Vector3d::UnitZ();
  axis_.normalize();
  pause_s_ = uniform(rng, 0.0, 1.0) < o.pause_probability
                 ? uniform(rng, o.pause_min_s, o.pause_max_s)
                 : 0.0;
}

ToyPose Leg::at(double t) const {
  const double s = minimum_jerk(t / move_s_);
  ToyPose p;
  p.centre = from_.centre + s * (to_ - from_.centre);
  p.turn = Eigen::Quaterniond(Eigen::AngleAxisd(s * angle_rad_, axis_)) * from_.turn;
  p.turn.normalize();
  return p;
}

Eigen::Quaterniond random_turn(std::mt19937_64& rng) {
  const double u1 = uniform(rng, 0.0, 1.0), u2 = uniform(rng, 0.0, 2.0 * std::numbers::pi),
               u3 = uniform(rng, 0.0, 2.0 * std::numbers::pi);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  return Eigen::Quaterniond(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3));
}

}  // namespace ontogeny::experiments::infant
