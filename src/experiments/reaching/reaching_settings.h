#pragma once
// The keys of `reaching`, each bound once to the field it sets (core/keys.h).

#include <cstdint>
#include <string>

#include "core/keys.h"
#include "experiments/reaching/icub_eyes.h"
#include "learning/reaching/gaze_reach.h"
#include "learning/reaching/reach_learner.h"
#include "learning/reaching/reflexes.h"
#include "sim/icub_platform.h"

namespace ontogeny::experiments::reaching {

struct ReachingSettings {
  std::int64_t seed = 1;
  std::string objects_dir;  // "" is models/icub/toys: the paper's ball, cube and hammer
  // The platform's own four toys (the saccades' red ball, two-coloured cube, bright cylinder and
  // banded box): "away", off the table, so that the only toys in the world are those the
  // experimenter shows (paper: she presents them one by one), or "table", left in view on it.
  std::string platform_toys = "away";
  int first_stage = 1;      // lcas.first_stage .. lcas.last_stage of paper 000's ten
  int last_stage = 10;
  // How a stage ends. "saturation" (LCAS's rule, Alg. 1's "until K_pop = K_stop"; the default,
  // docs/experiments/reaching.md says why): hand regard goes on until both arms' reach maps are
  // saturated, or max_hand_regard_s. "protocol" (Table III's timing): after hand_regard_s of hand
  // regard. The reach requests follow either way.
  std::string advance = "saturation";
  double hand_regard_s = 120.0;      // Table III: 120 s of hand learning per stage
  double max_hand_regard_s = 600.0;  // the saturation reading's cap per stage (ours)
  // Which maps must saturate: "k_and_v" (ours: the gaze half learns on while the hand is seen)
  // or "k" (Alg. 1's K_pop = K_stop alone).
  std::string saturation_maps = "k_and_v";
  int saturation_window = 30;     // hand-regard movements of an arm with no new K field (ours)
  int requests_per_toy = 5;       // reach requests per toy per stage (Table III: 5 tests)
  // Hand regard's movements of one arm before the other's turn (ours: 1, the arms alternate).
  int arm_turns = 1;
  double success_m = 0.05;        // a reach succeeds with the hand this near the toy (ours)
  // When a reach is scored: "reach_end" (ours), when its last movement stops; "after_looks" (the
  // form before), after the looks at the hand and the toy that follow it, whose wiggle can move a
  // touching hand off the toy.
  std::string score_at = "reach_end";
  double atnr_probability = 0.3;  // a reflex is the ATNR when the head is turned (ours)
  // How each movement's kind is drawn from Table II's row: "deck" (ours: the shares exact over
  // every 20 movements) or "independent" (a draw per movement, the literal reading).
  std::string movement_draw = "deck";
  // Table II's hand posture column: "table" (the spec's reading [R]: in the "open/closed/open"
  // stages 2-5 the hand closes and opens again during each reflex and elbow-locked movement) or
  // "open" (the hand held open at every stage, as before it was built).
  std::string hand_posture = "table";
  // The learner's hand point, m from the wrist along the hand: where its K, its reaches and its
  // V links put "the hand". The spec's: the hand's centre, 0.03. The wiggle's fixation falls
  // further out, on the fingers; 0.06 (the hand's middle) did better on held-out seeds 11-12 and
  // worse on seeds 1-5 (docs/experiments/reaching.md), so the spec's value stays.
  double hand_point = 0.03;
  // What a V link records in K: "fixated" (ours), the point of the hand's axis nearest the left
  // eye's line of sight; "hand_centre" (the spec's), the hand point whatever part was looked at.
  std::string link_point = "fixated";
  // A look whose line of sight passes farther than this from the hand's axis is not on the hand
  // and learns no V link (ours; the spec's form: infinite, every converged look is the hand's).
  double sight_miss_m = 0.03;
  // Corrective reaches after a visually elicited reach that ends without a touch (ours; the
  // spec's form: 0, one open-loop reach).
  int corrections = 2;
  // How a reach to a seen toy starts: "none" (Alg. 1's loop from where the arm is) or
  // "remembered_posture" (the spec's: first a position move to the learned posture nearest the
  // estimate).
  std::string first_move = "none";
  learning::reaching::ReachOptions reach;
  learning::reaching::ReflexOptions reflexes;
  learning::reaching::GazeReachOptions gaze;
  EyesOptions eyes;
  sim::IcubPlatformParams robot;

  void bind(core::Keys& keys);
  // Every key but the seed, the stages and the scripted requests: the body, the toys, the
  // learners and hand regard, which the whole study (`infant`) shares.
  void bind_arms(core::Keys& keys);
};

}  // namespace ontogeny::experiments::reaching
