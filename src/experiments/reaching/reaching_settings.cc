#include "experiments/reaching/reaching_settings.h"

#include "experiments/experiment.h"

namespace ontogeny::experiments::reaching {

void ReachingSettings::bind(core::Keys& k) {
  bind_seed(k, seed);
  k.integer("lcas.first_stage", first_stage, 1, 10, "first of paper 000's ten stages")
      .integer("lcas.last_stage", last_stage, 1, 10, "last stage")
      .integer("reaching.requests_per_toy", requests_per_toy, 0, 100,
               "reach requests per toy per stage (the experimenter shows it within reach)");
  bind_arms(k);
}

void ReachingSettings::bind_arms(core::Keys& k) {
  bind_icub_body(k, robot);
  k.choice("objects.dir", objects_dir, {},
           "folder of toy object files (sim/object_file.h format) the experimenter shows; "
           "empty: models/icub/toys (ball, cube, hammer)")
      .choice("objects.platform_toys", platform_toys, {"away", "table"},
              "the platform's four saccade toys: away (off the table; the only toys are those "
              "the experimenter shows) or table (ours before: standing in view on the table)")
      .choice("study.advance", advance, {"saturation", "protocol"},
              "saturation: hand regard until both reach maps saturate or study.max_hand_regard_s "
              "(LCAS, Alg. 1's K_stop); protocol: study.hand_regard_s of it (Table III); the reach "
              "requests follow")
      .number("study.hand_regard_s", hand_regard_s, 1.0, 3600.0,
              "hand regard per stage, s of robot time (Table III: 120)")
      .number("study.max_hand_regard_s", max_hand_regard_s, 1.0, 36000.0,
              "saturation mode: the most hand regard per stage, s (ours)")
      .integer("study.arm_turns", arm_turns, 1, 100000,
               "hand regard: movements of one arm before the other's turn (1: they alternate)")
      .integer("study.saturation_window", saturation_window, 1, 1000,
               "an arm's reach map is saturated after this many of its movements without a new "
               "K field, or at reach.k_stop (ours)")
      .choice("study.saturation_maps", saturation_maps, {"k_and_v", "k"},
              "saturation mode: which of an arm's maps must saturate, k_and_v (ours: V too, no "
              "new V field over the window) or k (Alg. 1: K_pop = K_stop)")
      .integer("reaching.corrections", corrections, 0, 10,
               "corrective reaches after a reach that ends without a touch, each from a look at "
               "the hand and at the toy (ours: 2; 0 for the spec's single open-loop reach)")
      .number("reaching.success_m", success_m, 0.005, 0.5,
              "a reach succeeds when the hand ends this near the toy's centre, m (ours)")
      .choice("reaching.score_at", score_at, {"reach_end", "after_looks"},
              "when a reach's touch and error are read: reach_end (ours: as its last movement "
              "stops) or after_looks (before: after the looks that follow it)")
      .number("reflexes.atnr_probability", atnr_probability, 0.0, 1.0,
              "share of reflexes that are the ATNR while the head is turned > 10 deg (ours)")
      .choice("reflexes.draw", movement_draw, {"deck", "independent"},
              "each movement's kind from Table II's row: deck (ours: the shares exact over every "
              "20 movements) or independent (a draw per movement)")
      .choice("reflexes.hand_posture", hand_posture, {"table", "open"},
              "Table II's hand posture: table (its open/closed/open stages 2-5 close the hand to "
              "reflexes.fist_* and open it again during R and E movements; spec reading) or open "
              "(the hand open at every stage)")
      .number("reflexes.fist_lo", reflexes.fist_lo, 0.0, 1.0,
              "an open/closed/open movement's fist closes at least this share of the range")
      .number("reflexes.fist_hi", reflexes.fist_hi, 0.0, 1.0,
              "and at most this share (the spec: U(50, 100) %)")
      .number("reach.hand_point_m", hand_point, 0.0, 0.12,
              "the learner's hand point, m from the wrist along the hand (0.03: the hand's "
              "centre, as the spec)")
      .number("reach.k_radius_m", reach.k_radius, 0.005, 0.2, "K field radius, m (ours)")
      .number("reach.m_radius_deg", reach.m_radius_deg, 1.0, 45.0, "M field radius, deg (ours)")
      .integer("reach.k_stop", reach.k_stop, 1, 10000, "K_pop that saturates an arm (paper: 200)")
      .number("reach.babble_share", reach.babble_share, 0.0, 1.0,
              "share of steps that babble even with samples near (ours)")
      .integer("reach.max_steps", reach.max_steps, 1, 1000, "steps of a movement at most (ours)")
      .number("reach.tolerance_m", reach.tolerance, 0.001, 0.1,
              "a movement ends this near its target, m (the paper's figure is lost; ours)")
      .number("reach.speed_m_s", reach.speed, 0.005, 1.0, "the hand's speed, m/s (ours)")
      .choice("reach.limit_rule", reach.limit_rule, {"zero", "resolve"},
              "a local_jacobian step that pushes a joint at its limit: zero that joint's velocity "
              "(zero, before) or solve again without it, so the other joints make up the motion "
              "(resolve, ours)")
      .choice("reach.velocity_rule", reach.velocity_rule, {"average", "local_jacobian"},
              "a step's velocity from the samples near the hand: average (the paper's weighted "
              "vector averaging) or local_jacobian (ours: their fitted Jacobian, inverted)")
      .choice("reaching.first_move", first_move, {"none", "remembered_posture"},
              "a reach to a seen toy starts with none (Alg. 1's loop from where the arm is) or "
              "remembered_posture (the spec's: a position move to the learned posture whose hand "
              "point lies nearest the estimate)")
      .choice("gaze.link_point", link_point, {"fixated", "hand_centre"},
              "what a V link records in K: fixated (ours: the point of the hand's axis nearest "
              "the left eye's line of sight) or hand_centre (the spec's: the hand point)")
      .number("gaze.sight_miss_m", sight_miss_m, 0.0, 1e9,
              "a look whose line of sight misses the hand's axis by more than this, m, learns no "
              "V link (ours: 0.03; 1e9 for the spec's form, every converged look)")
      .number("gaze.v_radius_deg", gaze.v_radius_deg, 0.1, 30.0, "V field radius, deg (ours)")
      .number("gaze.vergence_tolerance_deg", gaze.vergence_tolerance_deg, 0.1, 30.0,
              "V links this far in vergence from a fixated toy take part, deg (ours)")
      .integer("gaze.min_samples", gaze.min_samples, 1, 100,
               "V links needed for a toy to be within reach (ours)")
      .number("eyes.fovea_px", eyes.fovea_px, 0.5, 50.0, "a target this near the centre is fixated")
      .flag("eyes.head_follows", eyes.head_follows,
            "after a fixation the neck takes over the eyes' turn, so that a place is fixated "
            "with one head configuration (ours; false: the eyes stay where the saccade left "
            "them)")
      .number("eyes.neck_share", eyes.neck_share, -1.0, 1.0,
              "a saccade's turn: -1 the eyes first and the neck what their range cannot (ours), "
              "or the neck this share of the whole gaze, the eyes the rest")
      .choice("eyes.vergence_match", eyes.vergence_match,
              {"detector", "correlation", "motion_correlation"},
              "what the right eye converges on: detector (the left's detector kind: the largest "
              "moving target for the hand, the left's colour on its row for a toy), "
              "correlation (ours: the left eye's foveal patch, found on its row in the right "
              "image) or motion_correlation (ours: for the hand, the left's foveal patch of the "
              "wiggle's change found in the right's change; a toy as detector)")
      .number("eyes.wiggle_deg", eyes.wiggle_deg, 1.0, 30.0,
              "the wrist wiggle that shows the hand to the motion detector, deg (ours)");
}

}  // namespace ontogeny::experiments::reaching
