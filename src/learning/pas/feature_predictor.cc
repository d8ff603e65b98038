#include "learning/pas/feature_predictor.h"

#include <cmath>

#include "core/check.h"
#include "core/profile.h"

namespace ontogeny::learning::pas {

FeaturePredictor::FeaturePredictor(const std::vector<mtrnn::Sequence>& trajectories,
                                   const mtrnn::MtrnnConfig& config,
                                   const mtrnn::TrainingOptions& training, std::mt19937_64& rng)
    : net_(config, rng) {
  const core::ProfileScope scope(core::ProfileSection::kLearner);
  training_ = mtrnn::train(net_, trajectories, training);
}

std::vector<Eigen::VectorXd> FeaturePredictor::predict(const mtrnn::Sequence& history,
                                                       int steps) const {
  const core::ProfileScope scope(core::ProfileSection::kLearner);
  ONTOGENY_CHECK(history.size() >= 2, "TRFP: needs at least 2 observations, got {}",
                 history.size());
  std::size_t best = 0;
  double best_error = INFINITY;
  for (std::size_t c = 0; c < training_.initial_contexts.size(); ++c) {
    const double e = mtrnn::mean_squared_error(net_, history, training_.initial_contexts[c], 1.0);
    if (e < best_error) {
      best_error = e;
      best = c;
    }
  }
  return net_.continue_after(history, training_.initial_contexts[best], steps);
}

}  // namespace ontogeny::learning::pas
