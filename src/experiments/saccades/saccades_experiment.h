#pragma once
// Experiment `saccades`: paper 000's saccade learning (Sec. II-D) across the ten stages of
// developing vision (Sec. II-C, Fig. 2) under LCAS (Sec. II-A), on the iCub platform.
//
//  0. The arms hang at the sides, out of view. A developed image of one scene (all four toys in
//     view) per stage for the report.
//  1. For each stage of the schedule (lcas.first_stage .. lcas.last_stage): the vision stage's
//     field and acuity apply to the left eye's images, and the learner's field of view is the
//     developed field (its bounding box, within the image), so its maps may grow only there. A
//     scripted experimenter shows one toy at a time (red ball: colour; bright cylinder:
//     brightness; banded box: edges; shaken two-coloured cube: motion) at a random place in the
//     field; the learner fixates it by the detector of its kind, babbling where its maps do not
//     know the way. Every `stimuli.look_around_every` fixations the robot looks elsewhere (a
//     random posture). After each fixation the learner's progress measure (rolling median error
//     after one movement) goes to LCAS; the stage ends when it saturates, or after
//     lcas.max_fixations (a forced transition, logged as such).
//  2. At the end of every stage, a test with learning frozen: test.stage_targets held-out
//     targets, each from a random posture: one learned saccade (its error by ground truth, the
//     projection of the toy), then a full fixation from the same posture.
//  3. After the last stage, the final test (test.final_targets targets) the same way:
//     fixation_success_rate_final is the share of targets fixated within two saccades.
//  4. summary.json, series.csv (one row per fixation and test trial) and report.html, drawn by
//     SaccadesResults (saccades_results.h); the keys are SaccadesSettings (saccades_settings.h).

#include "experiments/experiment.h"

namespace ontogeny::experiments {

class SaccadesExperiment final : public Experiment {
 public:
  std::string name() const override { return "saccades"; }
  std::string description() const override {
    return "paper 000: eye and neck saccades learned across ten stages of developing vision "
           "under LCAS, on the infant iCub, with coloured, bright, edged and moving toys";
  }
  core::ConfigSchema schema() const override;
  void validate(const core::Config& config) const override;
  std::unique_ptr<Results> make_results(const core::Config& config) const override;
  bool run(const RunContext& ctx, Results& results) const override;
};

}  // namespace ontogeny::experiments
