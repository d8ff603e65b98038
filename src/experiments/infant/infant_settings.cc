#include "experiments/infant/infant_settings.h"

#include <fmt/format.h>

#include "experiments/experiment.h"

namespace ontogeny::experiments::infant {

std::string ExperimenterOptions::validate() const {
  auto upside_down = [](const char* lo, const char* hi, double a, double b) {
    return fmt::format("{} ({}) is above experimenter.{} ({}); the lower bound must not be", lo, a,
                       hi, b);
  };
  if (leg_min_s > leg_max_s) return upside_down("leg_min_s", "leg_max_s", leg_min_s, leg_max_s);
  if (turn_min_deg > turn_max_deg) {
    return upside_down("turn_min_deg", "turn_max_deg", turn_min_deg, turn_max_deg);
  }
  if (close_min_m > close_max_m) {
    return upside_down("close_min_m", "close_max_m", close_min_m, close_max_m);
  }
  return "";
}

InfantSettings::InfantSettings() {
  arms.advance = "protocol";  // Table III: 120 s of hand regard per stage
  arms.requests_per_toy = 0;  // reach requests come from the proto-objects (spec §4.14)
  arms.robot.hand_cover = "bright";  // spec §4.1: hand POs need a hand vision can pick out
  // Ten movements of one arm, then ten of the other (ours): alternating, the eyes watched the
  // still hand just looked at while the other moved out of view, and no hand PO formed.
  arms.arm_turns = 10;
  // Physics at 5 ms, not 2 (ours, for speed: the study was 13.7x real time): arm and head moves
  // and a grasp follow a 0.5-1 ms reference within 0.33 deg there (the ConvergeInTheTimestep
  // tests); docs/experiments/infant.md gives what it moved.
  arms.robot.timestep = 0.005;
}

bool InfantSettings::grasps_after(bool carried_out, bool hand_feels_toy) const {
  return carried_out && (grasp_after == "reach" || hand_feels_toy);
}

void InfantSettings::bind(core::Keys& k) {
  bind_seed(k, arms.seed);
  k.integer("study.first_stage", arms.first_stage, 1, 10,
            "the study's first stage (ours: 1, the paper's; a later one starts with empty "
            "memories at that stage's constraints)")
      .integer("study.last_stage", arms.last_stage, 1, 10,
               "the study's last stage of paper 000's ten (a shorter study for tests)");
  arms.bind_arms(k);
  k.number("study.object_s", object_s, 1.0, 3600.0,
           "learning time per toy per stage, s of robot time (Table III: 60)")
      .integer("study.trials_per_object", trials_per_object, 0, 100,
               "recognition trials per toy per stage (Table III: 5)")
      .flag("study.saccade_phase", saccade_phase,
            "each stage begins with the saccades loop at its vision, until the saccade learner "
            "saturates or 300 fixations, and a test (spec 4.14 step 1); false skips it")
      .integer("study.saccade_targets", saccade_targets, 1, 1000,
               "held-out targets of each stage's saccade test (ours; saccades' stage tests: 20)")
      .number("po.frame_period_s", frame_period_s, 0.02, 1.0,
              "body time between proto-object frames, s (ours: 10 Hz)")
      .number("po.still_deg", still_deg, 0.0, 10.0,
              "a frame is valid when no eye or neck joint moved more than this since the last, "
              "deg (ours)")
      .number("po.salient_px", po.pairs.salient_px, 1.0, 200.0,
              "d_min: an instance continues within this many pixels (paper: 40)")
      .number("po.relative_floor_px", po.pairs.relative_floor_px, 0.0, 100.0,
              "E^S: a pair's distance is reliable within 0.2 x max(d_mu, this), px (ours: 5)")
      .number("po.disconnect_px", po.pairs.disconnect_px, 0.0, 100.0,
              "E^D: a pair disconnects when its distance leaves its mean by more than "
              "max(0.5 d_mu, this), px (ours: 4)")
      .number("po.move_px", po.pairs.move_px, 0.0, 50.0,
              "E^M: an instance moved when it shifted at least this far, px (ours: 1.5)")
      .number("po.edge_radius", features.radius[3], 1.0, 500.0,
              "the edges map's field radius (paper: 20)")
      .number("po.graph_confidence", po.graph_confidence, 0.0, 1.0,
              "pair confidence from which pairs form graphs (paper: 0.5)")
      .number("po.trigger_threshold", po.proto_objects.trigger_threshold, 0.0, 1.0,
              "M at or above which an observed graph triggers a stored PO (ours)")
      .integer("po.stable_frames", po.proto_objects.stable_frames, 1, 100,
               "consecutive frames of a feature set before a new PO (ours)")
      .flag("po.grow_on_supergraph", po.proto_objects.grow_on_supergraph,
            "a graph with every feature of the best PO and more extends that PO instead of making "
            "a new one (spec 4.9.8's option; false: a PO's graph never changes, the spec's "
            "default)")
      .integer("po.microsaccade_frames", po.microsaccades.frames, 1, 100,
               "simulated frames of a still object's recognition (ours)")
      .number("recognition.ambiguity", recognition.ambiguity, 0.0, 1.0,
              "eq. 5: ambiguous when cPO_2 / cPO_1 is at least this (paper: 0.8)")
      .number("recognition.hand_match_deg", hand.match_deg, 0.1, 45.0,
              "a thing seen this near the hand's predicted gaze is the hand, deg (ours)")
      .choice("grasp.after", grasp_after, {"reach", "touch"},
              "which carried-out reaches a power grasp follows: reach (paper: every visually "
              "elicited reach and grasp) or touch (ours before: those that end with the hand "
              "feeling the toy)")
      .integer("grasp.habituation", postures.habituation_grasps, 1, 100,
               "grasps of a proto-object after which it is no longer reached for (paper: 5)")
      .number("reach.request_refractory_s", request_refractory_s, 0.0, 60.0,
              "body time between reach requests, s (ours)")
      .number("po.retrigger_s", retrigger_s, 0.0, 60.0,
              "a proto-object's trigger asks for a reach after this long without one, s (ours)")
      .number("experimenter.leg_min_s", experimenter.leg_min_s, 0.1, 60.0,
              "a leg of the presented toy's movement lasts at least this long, s (ours)")
      .number("experimenter.leg_max_s", experimenter.leg_max_s, 0.1, 60.0,
              "and at most this long, s (ours)")
      .number("experimenter.turn_max_deg", experimenter.turn_max_deg, 0.0, 360.0,
              "a leg turns the toy by up to this much about a random axis, deg (ours; from "
              "experimenter.turn_min_deg)")
      .number("experimenter.turn_min_deg", experimenter.turn_min_deg, 0.0, 360.0,
              "a leg turns the toy by at least this much, deg (ours)")
      .number("experimenter.max_px", experimenter.max_px, 1.0, 1000.0,
              "the toy's waypoints lie within 0.8 of the developed field's radius of the image "
              "centre, and at most this many pixels from it (ours)")
      .number("experimenter.reach_share", experimenter.reach_share, 0.0, 1.0,
              "share of the toy's waypoints where an arm can reach (spec: 0.6)")
      .number("experimenter.far_m", experimenter.far_m, 0.1, 1.0,
              "a far test toy lies at least this far from both hands, m (ours)")
      .choice("experimenter.close_to", experimenter.close_to, {"hand", "reach"},
              "a close test toy (trials 1, 3, 5): reach (ours: anywhere that arm reaches) or "
              "hand (spec: experimenter.close_min_m..close_max_m from the resting hand's grasp "
              "point, where that arm reaches)")
      .number("experimenter.close_min_m", experimenter.close_min_m, 0.0, 1.0,
              "a close test toy's centre at least this far from the grasp point, m (spec: 0.06)")
      .number("experimenter.close_max_m", experimenter.close_max_m, 0.0, 1.0,
              "and at most this far, m (spec: 0.15)");
}

}  // namespace ontogeny::experiments::infant
