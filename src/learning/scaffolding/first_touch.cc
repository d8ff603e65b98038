#include "learning/scaffolding/first_touch.h"

#include "core/check.h"
#include "core/profile.h"

namespace ontogeny::learning::scaffolding {

FirstTouchDetector::FirstTouchDetector(FirstTouchOptions options) : options_(options) {
  ONTOGENY_CHECK(options_.closeness > 0 && options_.min_points >= 1 && options_.min_duration >= 0,
                 "first touch: closeness must be > 0, min_points >= 1, min_duration >= 0");
}

const std::vector<int>& FirstTouchDetector::touched_points() const {
  static const std::vector<int> kNone;
  return touched_ ? *touched_ : kNone;
}

void FirstTouchDetector::reset() {
  near_since_.clear();
  touched_.reset();
  touch_start_.reset();
}

bool FirstTouchDetector::update(double time, const std::vector<Eigen::Vector3d>& object_points,
                                const std::vector<Eigen::Vector3d>& finger_joints) {
  const core::ProfileScope scope(core::ProfileSection::kLearner);
  if (touched_) return false;  // the first touch only
  if (near_since_.size() != finger_joints.size()) near_since_.assign(finger_joints.size(), {});
  const double r2 = options_.closeness * options_.closeness;
  for (std::size_t j = 0; j < finger_joints.size(); ++j) {
    std::vector<int> near;
    for (std::size_t i = 0; i < object_points.size(); ++i) {
      if ((object_points[i] - finger_joints[j]).squaredNorm() <= r2) {
        near.push_back(static_cast<int>(i));
      }
    }
    if (static_cast<int>(near.size()) < options_.min_points) {
      near_since_[j].reset();  // the run is broken
      continue;
    }
    if (!near_since_[j]) near_since_[j] = time;
    if (time - *near_since_[j] >= options_.min_duration - 1e-9) {
      touched_ = std::move(near);
      touch_start_ = near_since_[j];
      return true;
    }
  }
  return false;
}

}  // namespace ontogeny::learning::scaffolding
