#pragma once
// Where the hand's random movements go (paper 001 Sec. 4.2: "the robot hand moved randomly above
// the workspace"). The paper does not say how its random targets were drawn. Two ways:
//  - uniform_joint_target: uniform over the joint ranges, independently at every movement. With
//    N distinct places to learn, a few stay unvisited for a long time (a coupon-collector tail).
//  - FieldTour, a reconstruction: the targets are drawn without replacement over the HSM's fields,
//    each pass visiting every field once in a fresh random order, at a point jittered within the
//    field. So the first pass meets a new field at nearly every movement and the later passes
//    revisit learned ones, the two stages of paper 001's Fig. 9-10.

#include <Eigen/Core>
#include <random>
#include <vector>

#include "core/field_map.h"

namespace ontogeny::learning::handeye {

// A target uniform over [lower + margin * span, upper - margin * span] in each joint.
Eigen::VectorXd uniform_joint_target(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                     double margin, std::mt19937_64& rng);

class FieldTour {
 public:
  // Tours the fields of `map` (a grid over joint space). `jitter` in cells: a target lies within
  // jitter / 2 cells of its field's centre in each dimension, and within [lower, upper]; with
  // jitter <= 1 it stays in its field's own cell (the field is the nearest to it).
  FieldTour(core::FieldMap map, Eigen::VectorXd lower, Eigen::VectorXd upper, double jitter);

  // The next target (raw units). A pass ends when every field has been visited once; the next
  // pass is reshuffled.
  Eigen::VectorXd next(std::mt19937_64& rng);
  // The field the last target was drawn in (-1 before the first).
  int last_field() const { return last_field_; }
  // Passes begun so far (1 during the first).
  int passes() const { return passes_; }

 private:
  void reshuffle(std::mt19937_64& rng);

  core::FieldMap map_;  // its own copy: only the fields' centres and scale are used
  Eigen::VectorXd lower_, upper_;
  double jitter_;
  std::vector<int> order_;
  std::size_t next_ = 0;
  int last_field_ = -1;
  int passes_ = 0;
};

}  // namespace ontogeny::learning::handeye
