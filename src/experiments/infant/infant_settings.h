#pragma once
// The keys of `infant`, paper 000's whole study, each bound once to the field it sets
// (core/keys.h). The body, the toys, the reach learners and hand regard are `reaching`'s keys
// (ReachingSettings::bind_arms); the rest is the study's own: its protocol (Table III), the
// proto-objects (spec §4.8-4.10), recognition (§4.11-4.12) and the experimenter (§4.13).

#include <cstdint>
#include <string>

#include "core/keys.h"
#include "experiments/reaching/reaching_settings.h"
#include "learning/grasping/power_grasp.h"
#include "learning/proto_objects/feature_maps.h"
#include "learning/proto_objects/proto_object_builder.h"
#include "learning/recognition/hand_association.h"
#include "learning/recognition/posture_memory.h"
#include "learning/recognition/recogniser.h"

namespace ontogeny::experiments::infant {

// The experimenter's parameters [O], spec §4.13.
struct ExperimenterOptions {
  double leg_min_s = 0.8;  // a leg of the presented toy's movement lasts U(min, max) s
  double leg_max_s = 2.0;
  double turn_min_deg = 20.0;  // and turns it by U(min, max) about a random axis
  double turn_max_deg = 60.0;
  double pause_probability = 0.2;  // a pause of U(min, max) s after a leg
  double pause_min_s = 0.2;
  double pause_max_s = 0.8;
  double far_m = 0.25;  // a far test toy is at least this far from both hands
  // A close test toy (trials 1, 3, 5): "reach" (ours) at a waypoint where the presented side's
  // arm can reach; "hand" (spec §4.13) its centre close_min..close_max m from the grasp point of
  // that side's resting hand, where the arm reaches, in the field. On held-out seeds 11-12 "hand"
  // recognised less (0.21 / 0.20 against 0.28 / 0.31), so it is not the default.
  std::string close_to = "reach";
  double close_min_m = 0.06;
  double close_max_m = 0.15;
  // Waypoints [O, spec §4.13]: a pixel within field_share of the developed field's radius (at
  // most max_px) of the left image's centre, at depth_min..depth_max m from the left eye, a
  // share reach_share of them where an arm can reach, none nearer a hand than hand_clearance_m.
  double field_share = 0.8;
  double max_px = 100.0;
  double depth_min_m = 0.22;
  double depth_max_m = 0.50;
  double reach_share = 0.6;
  double hand_clearance_m = 0.06;
  std::string validate() const;  // "" or a message naming the key whose range is upside down
};

struct InfantSettings {
  InfantSettings();  // the study's defaults where they differ from `reaching`'s

  reaching::ReachingSettings arms;    // seed, stages, body, toys, learners, hand regard
  double object_s = 60.0;             // Table III: 60 s of learning per toy per stage
  int trials_per_object = 5;          // Table III: 5 recognitions per toy per stage
  double frame_period_s = 0.1;        // proto-object frames: 10 Hz of body time [O]
  double still_deg = 0.05;            // a frame is valid when no eye or neck joint moved more [O]
  double request_refractory_s = 2.0;  // between reach requests [O]
  double retrigger_s = 1.0;  // a PO's trigger asks for a reach after this long without one [O]
  double label_px = 40.0;    // scoring: a graph is a thing's within this of its projection
  // Spec §4.14 step 1: each stage begins with `saccades`' loop (experiments/infant/
  // saccade_phase.h) and its test of saccade_targets held-out targets; false skips it.
  bool saccade_phase = true;
  int saccade_targets = 20;
  // Which carried-out reaches Alg. 2 follows: "reach", every one (paper: a power grasp "is
  // performed on any touch (reflex) or when a visually elicited reach and grasp is required"),
  // or "touch", only those that end with the hand feeling the toy (before).
  std::string grasp_after = "reach";
  learning::proto_objects::FeatureMapOptions features;
  learning::proto_objects::ProtoObjectBuilderOptions po;
  learning::recognition::RecognitionOptions recognition;
  learning::recognition::HandAssociationOptions hand;
  learning::recognition::PostureMemoryOptions postures;
  learning::grasping::PowerGraspOptions grasp;
  ExperimenterOptions experimenter;

  void bind(core::Keys& keys);
  // Whether Alg. 2 follows a reach request, by grasp_after: never when it was not carried out.
  bool grasps_after(bool carried_out, bool hand_feels_toy) const;
};

}  // namespace ontogeny::experiments::infant
