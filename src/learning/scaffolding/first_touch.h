#pragma once
// First-touch detection (paper 003, Sec. II-C): while the hand reaches, the object points (range
// pixels of the object, robot frame) within `closeness` of any finger joint are counted; when
// one finger joint has at least `min_points` of them for `min_duration` without a break, those
// points are the object's first-touch (grasp) points. Paper: 2 cm, 15 pixels, 300 ms.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace ontogeny::learning::scaffolding {

struct FirstTouchOptions {
  double closeness = 0.02;    // m
  int min_points = 15;        // range pixels
  double min_duration = 0.3;  // s
};

class FirstTouchDetector {
 public:
  // closeness not > 0, min_points < 1 or min_duration < 0 is a failed check (core::InternalError).
  explicit FirstTouchDetector(FirstTouchOptions options = {});

  // One time step: `object_points` (robot frame) and the finger joints' positions. Returns true
  // on the step the first touch is established; from then on touched() holds the indices of the
  // object points that were near the touching joint on that step (the caller's indexing).
  bool update(double time, const std::vector<Eigen::Vector3d>& object_points,
              const std::vector<Eigen::Vector3d>& finger_joints);

  bool touched() const { return touched_.has_value(); }
  const std::vector<int>& touched_points() const;
  // When the touch began (the start of the 300 ms run), if touched.
  std::optional<double> touch_time() const { return touch_start_; }
  void reset();

 private:
  FirstTouchOptions options_;
  std::vector<std::optional<double>> near_since_;  // per finger joint: start of its current run
  std::optional<std::vector<int>> touched_;
  std::optional<double> touch_start_;
};

}  // namespace ontogeny::learning::scaffolding
