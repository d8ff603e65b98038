#pragma once
// Experiment `reaching`: paper 000's reaching by hand regard (Alg. 1) under Table II's timeline
// of arm movements, across the ten stages, on the iCub platform. spec §4.5-4.6.
//
// Each stage (lcas.first_stage .. lcas.last_stage) develops both eyes' vision to the stage and
// takes its row of Table II. Hand regard: the arms move in turn, each movement a reflex (R, the
// extension reflex or the ATNR), an elbow-locked (E) or a visually elicited (V) Alg. 1 movement
// to a random target in the arm's reach space, drawn with the row's shares; the end point is
// learned (a K and an M field per arm) and the robot looks at its hand with both eyes (found by
// the motion of a wrist wiggle), learning a V field linked to where the hand was. Then the
// experimenter holds each toy within reach of one arm, requests_per_toy times: the robot fixates
// it, and a reach request draws a movement type: V reaches for it through the V -> K links when
// they place it within reach (carried out); R and E take over the arm instead ("the request is
// ignored due to reflexes taking over the arm modality"). LCAS ends the stage when its protocol
// is done (study.advance = protocol: Table III's 120 s) or when both reach maps saturate
// (saturation), and logs why.
#include "experiments/experiment.h"

namespace ontogeny::experiments {

class ReachingExperiment final : public Experiment {
 public:
  std::string name() const override { return "reaching"; }
  std::string description() const override {
    return "paper 000: the infant iCub learns to reach by hand regard (Alg. 1) under Table II's "
           "reflex timeline across ten stages, and reaches for toys it sees";
  }
  core::ConfigSchema schema() const override;
  void validate(const core::Config& config) const override;
  std::unique_ptr<Results> make_results(const core::Config& config) const override;
  bool run(const RunContext& ctx, Results& results) const override;
};

}  // namespace ontogeny::experiments
