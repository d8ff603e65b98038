#pragma once
// Experiment `grasping`: paper 000's reflexive power grasp (Alg. 2) and Table IV.
//
// The experimenter holds each toy (an object file; by default the paper's hammer, ball and cube,
// models/icub/toys) against the iCub's open palm, centred on it, its graspable part (geoms named
// handle*, else the whole toy) across the palm, a little off and turned each time. The palm's
// touch sets off the reflex: the hand closes joint by joint until every joint has stopped on a
// touch, against a surface or at its limit. Per toy: the hand closure's mean and standard
// deviation over grasping.grasps_per_toy grasps, beside Table IV's.
#include "experiments/experiment.h"

namespace ontogeny::experiments {

class GraspingExperiment final : public Experiment {
 public:
  std::string name() const override { return "grasping"; }
  std::string description() const override {
    return "paper 000: the infant iCub's reflexive power grasp (Alg. 2) on toys the experimenter "
           "holds in its palm; hand closure per toy beside Table IV";
  }
  core::ConfigSchema schema() const override;
  void validate(const core::Config& config) const override;
  std::unique_ptr<Results> make_results(const core::Config& config) const override;
  bool run(const RunContext& ctx, Results& results) const override;
};

}  // namespace ontogeny::experiments
