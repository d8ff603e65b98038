#pragma once
// Experiment `pas-head`: paper 002's head protocol on the NAO-like robot.
//
//  1. Constrained exploration of the head DOF while the robot looks at a cup (2N+1 sequences at
//     20 Hz); the SMP (an MTRNN, Table I sizes) learns them.
//  2. The person moves the cup in front of the resting head; the TRFP learns those trajectories.
//  3. Tracking: the PAS (kappa = 15) keeps the cup in the middle of the view while the person
//     moves it with pauses, sudden moves, changes of distance and a pass behind an occluder;
//     while hidden, the TRFP's prediction stands in for the cup.
//  4. Evading: the alteration parameter a_s flips to +1 and the PAS keeps the cup away.

#include "experiments/experiment.h"

namespace ontogeny::experiments {

class PasHeadExperiment final : public Experiment {
 public:
  std::string name() const override { return "pas-head"; }
  std::string description() const override {
    return "paper 002: the Predictive Action Selector learns head control from a constrained "
           "exploration, then tracks a cup (through an occlusion) and evades it";
  }
  core::ConfigSchema schema() const override;
  void validate(const core::Config& config) const override;
  std::unique_ptr<Results> make_results(const core::Config& config) const override;
  bool run(const RunContext& ctx, Results& results) const override;
};

}  // namespace ontogeny::experiments
