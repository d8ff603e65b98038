#pragma once
// The task-relevant feature predictor (TRFP) of paper 002: an MTRNN that learns how an external
// object's visual feature moves, so the PAS can act on a predicted v_f while the object is hidden
// (occluded, or out of view).
//
// It is trained on observed feature trajectories, each with its own initial context. To predict,
// it takes the recent observations, picks the learned context whose open-loop predictions fit
// them best, and continues that context closed loop past the last observation.

#include <Eigen/Core>
#include <random>
#include <vector>

#include "learning/mtrnn/mtrnn.h"

namespace ontogeny::learning::pas {

class FeaturePredictor {
 public:
  FeaturePredictor(const std::vector<mtrnn::Sequence>& trajectories,
                   const mtrnn::MtrnnConfig& config, const mtrnn::TrainingOptions& training,
                   std::mt19937_64& rng);

  // The feature 1..steps steps after the last pattern of `history` (oldest first, >= 2 patterns).
  std::vector<Eigen::VectorXd> predict(const mtrnn::Sequence& history, int steps) const;
  const mtrnn::TrainingResult& training() const { return training_; }

 private:
  mtrnn::Mtrnn net_;
  mtrnn::TrainingResult training_;
};

}  // namespace ontogeny::learning::pas
