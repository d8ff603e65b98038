#pragma once
// The study's saccade phase (spec §4.14 step 1): at the start of every stage the `saccades` loop
// runs at the stage's vision, in its own world (the iCub with the `saccades` stimuli, arms hung
// out of view), until the saccade learner saturates (`saccades`' LCAS rule: no fall of 0.25 px
// in its rolling first-saccade error over 100 fixations) or after 300 fixations; then a test of
// held-out targets with learning frozen, scored as `saccades` scores it (fixated within two
// saccades, by ground truth, at the fovea). The learner's maps carry over from stage to stage,
// and into the study's checkpoints. Every setting is `saccades`' default; the study's own
// fixations stay geometric (reaching's IcubEyes).

#include <cstdint>
#include <nlohmann/json.hpp>

#include "core/stage_controller.h"
#include "experiments/saccades/saccades_settings.h"

namespace ontogeny::experiments::infant {

struct SaccadePhaseResult {
  int fixations = 0;  // learning fixations made
  bool saturated = false;
  int targets = 0;  // test targets presented and seen
  int fixated_within_two = 0;
  double sim_seconds = 0.0;  // body time of the phase's own world
};

class SaccadePhase {
 public:
  // `seed`: the study's; each stage's world and draws come from it and the stage alone, so a
  // resumed study repeats them exactly.
  explicit SaccadePhase(std::uint64_t seed, int test_targets = 20);

  // One stage's phase under `k` (its vision stage and locked joints); `stop` ends it early (the
  // result then says so by fewer fixations; the maps are kept only when it ran to the end).
  SaccadePhaseResult run(int stage, const core::Constraints& k, const std::function<bool()>& stop);

  // The learner's maps so far (null before the first stage), and back.
  const nlohmann::json& maps() const { return maps_; }
  void restore(const nlohmann::json& maps) { maps_ = maps; }

 private:
  saccades::SaccadesSettings settings_;
  std::uint64_t seed_;
  int test_targets_;
  nlohmann::json maps_;
};

}  // namespace ontogeny::experiments::infant
