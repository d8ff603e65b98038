#pragma once
// Experiment `pas-arm`: paper 002's arm protocol (Sec. III-D) on the NAO-like robot.
//
//  1. With the head resting, facing the arm, constrained exploration of the free arm DOF while
//     the robot watches the green arm-tip marker (2N+1 sequences at 20 Hz); the feature is the
//     marker's image position and its contour size (the distance cue). The SMP (an MTRNN,
//     Table I arm sizes 8/15/5) learns them.
//  2. Reaching: a person moves the blue marker on a stick to varied places and distances within
//     the arm's reach and holds it there; the PAS (kappa = 8, a_f = a_s = -1) drives the arm-tip
//     feature to the marker's feature. While the tip is out of view, or hidden, the PAS acts on
//     its own prediction of the tip (eq. 9-10), as the paper does.
//  3. Measures: per-trial final visual error and success (error <= reaching.success_error), and
//     how far ahead the PAS's tip prediction is best (tip_prediction_horizon_ms).

#include "experiments/experiment.h"

namespace ontogeny::experiments {

class PasArmExperiment final : public Experiment {
 public:
  std::string name() const override { return "pas-arm"; }
  std::string description() const override {
    return "paper 002: the Predictive Action Selector learns to reach with a 5-DOF arm from a "
           "constrained exploration, predicting the arm tip while it is out of view";
  }
  core::ConfigSchema schema() const override;
  void validate(const core::Config& config) const override;
  std::unique_ptr<Results> make_results(const core::Config& config) const override;
  bool run(const RunContext& ctx, Results& results) const override;
};

}  // namespace ontogeny::experiments
