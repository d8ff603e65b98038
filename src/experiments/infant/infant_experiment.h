#pragma once
// Experiment `infant`: paper 000's whole study (spec §4.14, Table III). One infant iCub develops
// over ten stages under LCAS. At every stage, in a fresh world with the robot at rest at its home
// pose:
//   1. hand regard, study.hand_regard_s (120 s): `reaching`'s hand regard (Alg. 1, Table II),
//      with proto-objects learned from the left eye's valid frames (10 Hz);
//   2. an object session per toy, study.object_s (60 s) each: the experimenter moves and turns
//      the toy in view; every proto-object generated or triggered that is not the hand's and not
//      habituated may become a reach request (Table II's kinds); a visually elicited reach that
//      touches the toy sets off the power grasp (Alg. 2), whose posture is remembered for it;
//   3. recognition trials, study.trials_per_object per toy, learning frozen: the toy held still,
//      near a hand or far, seen through microsaccades; eq. 5 decides ambiguity, and an ambiguous
//      guess is resolved by a reach and grasp (Alg. 3) when the arm carries one out.
// The learned state persists across stages. After every stage a checkpoint (checkpoint.cbor)
// holds it all, the RNG states and the results so far; `ontogeny run infant --resume DIR` goes on
// from the last one and ends with the summary an uninterrupted study writes.
#include "experiments/experiment.h"

namespace ontogeny::experiments {

class InfantExperiment final : public Experiment {
 public:
  std::string name() const override { return "infant"; }
  std::string description() const override {
    return "paper 000's whole study: ten stages of hand regard, proto-objects of three toys and "
           "recognition that grasps to resolve ambiguity, under LCAS; resumable (--resume)";
  }
  core::ConfigSchema schema() const override;
  void validate(const core::Config& config) const override;
  std::unique_ptr<Results> make_results(const core::Config& config) const override;
  bool run(const RunContext& ctx, Results& results) const override;
  bool resumable() const override { return true; }
};

}  // namespace ontogeny::experiments
