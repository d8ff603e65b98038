#pragma once
// Experiment `handeye`: paper 001's protocol on the simulated two-arm platform.
//
//  0. Saccade babbling learns the VM (the paper assumes it learned; its ref. [31] did it so),
//     with a few green toys on the table and both arms parked.
//  1. For each arm in turn (each arm learns separately): the hand moves at random over the
//     workspace and learning runs as in Fig. 5; every `handeye.test_every` movements a reaching
//     test places one green object at each of `handeye.test_positions` fixed positions; contact
//     of the fingertip touch probe with the object is a success (Fig. 16).
//  2. summary.json, series.csv, reach_trials.csv, memory.json and report.html (Fig. 4, 9, 10,
//     11-16 counterparts), drawn by HandEyeResults (handeye_results.h).

#include "experiments/experiment.h"

namespace ontogeny::experiments {

class HandEyeExperiment final : public Experiment {
 public:
  std::string name() const override { return "handeye"; }
  std::string description() const override {
    return "paper 001: hand-eye coordination from linked sensory-motor maps and the repeat "
           "movement, on two planar arms under a pan/tilt camera";
  }
  core::ConfigSchema schema() const override;
  void validate(const core::Config& config) const override;
  std::unique_ptr<Results> make_results(const core::Config& config) const override;
  bool run(const RunContext& ctx, Results& results) const override;
};

}  // namespace ontogeny::experiments
