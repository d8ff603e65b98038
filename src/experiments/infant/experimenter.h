#pragma once
// The experimenter's hands in `infant` (spec §4.13): how a presented toy moves between the places
// she picks. A leg takes the toy's centre from where it is to a waypoint along a minimum-jerk
// path and turns it by U(20, 60) deg about a random axis; after a leg she pauses now and then.
// Where she holds it (within the robot's reach and in its view) is the study's to say; the
// learners never read any of this.
#include <Eigen/Geometry>
#include <random>

#include "experiments/infant/infant_settings.h"

namespace ontogeny::experiments::infant {

// A toy's pose: where its centre is (world frame) and how it is turned.
struct ToyPose {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Quaterniond turn = Eigen::Quaterniond::Identity();
};

// One leg of the toy's movement, then an optional pause.
class Leg {
 public:
  // From `from` to a centre at `to`, with the options' duration, turn and pause, from `rng`.
  Leg(const ToyPose& from, const Eigen::Vector3d& to, const ExperimenterOptions& options,
      std::mt19937_64& rng);
  // The pose `t` s after the leg began (the end pose during the pause and after).
  ToyPose at(double t) const;
  double seconds() const { return move_s_ + pause_s_; }

 private:
  ToyPose from_;
  Eigen::Vector3d to_;
  Eigen::Vector3d axis_;
  double angle_rad_;
  double move_s_;
  double pause_s_;
};

// A uniformly random orientation (Shoemake's method), for a test toy.
Eigen::Quaterniond random_turn(std::mt19937_64& rng);

}  // namespace ontogeny::experiments::infant
