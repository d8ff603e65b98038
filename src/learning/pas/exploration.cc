#include "learning/pas/exploration.h"

#include <algorithm>
#include <string>

#include "body/motion.h"
#include "core/check.h"

namespace ontogeny::learning::pas {

Eigen::VectorXd JointNormaliser::normalise(const Eigen::VectorXd& q) const {
  return (q - lower).cwiseQuotient(upper - lower);
}

Eigen::VectorXd JointNormaliser::joints(const Eigen::VectorXd& p) const {
  return lower + p.cwiseProduct(upper - lower);
}

ExplorationData explore_constrained(body::Body& body, const std::string& group,
                                    const Eigen::VectorXd& home, const FeatureObserver& observe,
                                    const ExplorationOptions& options) {
  const body::JointGroupInfo& info = body.joint_group(group);
  const int n = info.size();
  ONTOGENY_CHECK(n != 0, "explore_constrained: group '{}' has no joints", group);
  ONTOGENY_CHECK(home.size() == n && !(home.array() < info.lower.array()).any() &&
                     !(home.array() > info.upper.array()).any(),
                 "explore_constrained: home posture outside the limits of '{}'", group);
  ExplorationData data;
  data.normaliser = {info.lower, info.upper};
  std::optional<Eigen::VectorXd> last_feature;

  auto go_home = [&] {
    body::MoveOptions move;
    move.timeout = 2.0;
    body::move_joints(body, group, home, move);
  };
  data.feature_dims = options.feature_dims;
  // An unseen feature keeps its last value (the middle of the view before it was ever seen):
  // the exploration still completes, and feature_missing says how much of it is blind.
  auto sample = [&]() -> Eigen::VectorXd {
    std::optional<Eigen::VectorXd> v = observe();
    ONTOGENY_CHECK(!v || v->size() == options.feature_dims,
                   "explore_constrained: feature of dimension {}, expected {}", v->size(),
                   options.feature_dims);
    if (v) {
      last_feature = v;
      data.feature_ever_seen = true;
    } else {
      ++data.feature_missing;
    }
    if (!last_feature) last_feature = Eigen::VectorXd::Constant(options.feature_dims, 0.5);
    Eigen::VectorXd x(last_feature->size() + n);
    x << *last_feature, data.normaliser.normalise(body.joint_positions(group));
    ++data.samples;
    return x;
  };
  // One recorded excursion: a ramp of set-points from home toward `target`, sampled at 20 Hz.
  auto excursion = [&](const Eigen::VectorXd& target, int dof, int direction) {
    if (data.stopped || (options.stop_requested && options.stop_requested())) {
      data.stopped = true;
      return;
    }
    go_home();
    mtrnn::Sequence seq;
    seq.push_back(sample());
    for (int k = 1; k <= options.steps; ++k) {
      const double s = static_cast<double>(k) / options.steps;
      body.command_positions(group, home + s * (target - home));
      body.advance(options.sample_period);
      seq.push_back(sample());
    }
    data.sequences.push_back(std::move(seq));
    data.dof.push_back(dof);
    data.direction.push_back(direction);
  };

  for (int d = 0; d < n; ++d) {
    for (int direction : {+1, -1}) {
      Eigen::VectorXd target = home;
      target[d] = std::clamp(home[d] + direction * options.amplitude, info.lower[d], info.upper[d]);
      excursion(target, d, direction);
    }
  }
  excursion(home, -1, 0);  // idle
  go_home();
  return data;
}

}  // namespace ontogeny::learning::pas
