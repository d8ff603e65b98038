#include "learning/handeye/movement_targets.h"

#include <algorithm>
#include <numeric>

#include "core/check.h"

namespace ontogeny::learning::handeye {

Eigen::VectorXd uniform_joint_target(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                     double margin, std::mt19937_64& rng) {
  Eigen::VectorXd target(lower.size());
  for (Eigen::Index j = 0; j < lower.size(); ++j) {
    const double clear = margin * (upper[j] - lower[j]);
    target[j] = std::uniform_real_distribution<double>(lower[j] + clear, upper[j] - clear)(rng);
  }
  return target;
}

FieldTour::FieldTour(core::FieldMap map, Eigen::VectorXd lower, Eigen::VectorXd upper,
                     double jitter)
    : map_(std::move(map)), lower_(std::move(lower)), upper_(std::move(upper)), jitter_(jitter) {
  ONTOGENY_CHECK(lower_.size() == map_.dimensions() && upper_.size() == map_.dimensions(),
                 "FieldTour: bounds of dimension {}, expected {}", lower_.size(),
                 map_.dimensions());
  ONTOGENY_CHECK(jitter_ >= 0.0, "FieldTour: jitter must be >= 0, got {}", jitter_);
}

void FieldTour::reshuffle(std::mt19937_64& rng) {
  order_.resize(static_cast<std::size_t>(map_.capacity()));
  std::iota(order_.begin(), order_.end(), 0);
  std::shuffle(order_.begin(), order_.end(), rng);
  next_ = 0;
  ++passes_;
}

Eigen::VectorXd FieldTour::next(std::mt19937_64& rng) {
  if (next_ == order_.size()) reshuffle(rng);
  last_field_ = order_[next_++];
  const Eigen::VectorXd centre = map_.to_raw_units(map_.field(last_field_).centre);
  const Eigen::VectorXd half = 0.5 * jitter_ * map_.unit();
  Eigen::VectorXd target(centre.size());
  for (Eigen::Index j = 0; j < centre.size(); ++j) {
    // Within the jitter box and the joint range; a field on the range's edge is jittered inward
    // only.
    const double lo = std::max(lower_[j], centre[j] - half[j]);
    const double hi = std::min(upper_[j], centre[j] + half[j]);
    target[j] = lo < hi ? std::uniform_real_distribution<double>(lo, hi)(rng) : lo;
  }
  return target;
}

}  // namespace ontogeny::learning::handeye
