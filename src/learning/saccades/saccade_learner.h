#pragma once
// Learned saccades with the eyes and the neck: paper 000 Sec. II-D ("Learning saccades"; the
// algorithms are those of its ref. [18], Law et al.'s eye/head coordination).
//
// By eye and neck motor babbling the learner fixates stimuli, and it builds three maps:
//  - a retina map: a retina-like polar field layout over the image (small fields at the centre,
//    large ones in the periphery). Each field keeps two learned motor values: the eye movement
//    (version, tilt) and the neck movement (pitch, yaw) that bring a stimulus at that retinal
//    position to the centre. Only fields inside the current field of view are created (learned)
//    or used, so the map grows as vision develops (set_field_of_view);
//  - an eye motor map over relative eye movements (delta version, delta tilt) and a neck motor map
//    over relative neck movements (delta pitch, delta yaw). "When a target is centred, the
//    relative motor values responsible for the successful saccade are used to activate the
//    corresponding receptive fields for the eyes and the neck", and the retina field is linked to
//    them, "to allow future saccades between learned areas in the retina".
//
// A saccade to a stimulus in a learned area of the retina uses the eye motor value there; when the
// eyes would go past their range, the neck joins and takes the share of the shift the eyes cannot
// make (by the neck motor value of the same retina area); eyes already near a limit are brought
// back inside it by the margin (the neck takes more than the whole shift on that axis). A stimulus
// in an unlearned area gets a saccade extrapolated from the learned fields (extrapolated_motor),
// or, before any are learned, a babbling movement. Every movement teaches: a stimulus seen at b
// before a movement m and at a after it says that m would centre a stimulus at b - a, the more
// exactly the nearer a is to the centre (|a| is the sample's error estimate, as in handeye's
// VisualSystem); learned saccades teach so too, and a learned saccade that leaves a residual r is
// also corrected by the map's value at r.
//
// Frames and units. The caller (a feature detector) supplies the target's pixel in an image of
// known size, (0,0) the top-left corner, x right, y down. The learner works in "retina px":
// pixels of a reference image (default 320x240, the iCub's cameras) relative to its centre, so
// detectors may run on images of any size. Joint values are radians, read and commanded through
// the Body interface only.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "body/body.h"
#include "core/field_map.h"

namespace ontogeny::learning::saccades {

// Where a feature detector sees the target now: a pixel in an image of width x height.
struct RetinaTarget {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // (0,0) is the top-left corner; px
  int width = 320;
  int height = 240;
};
// The caller's view of the target: where it is now, or nullopt when it is not in view.
using TargetLocator = std::function<std::optional<RetinaTarget>()>;

struct SaccadeOptions {
  // Body names. The eye group's other joints (vergence) and the neck's (roll) are held.
  std::string eye_group = "eyes";
  std::string eye_version_joint = "eyes_version";
  std::string eye_tilt_joint = "eyes_tilt";
  std::string neck_group = "neck";
  std::string neck_pitch_joint = "neck_pitch";
  std::string neck_yaw_joint = "neck_yaw";

  // Retina: the reference image and its polar field layout, reaching the image corners.
  int retina_width = 320;  // px
  int retina_height = 240;
  int retina_rings = 16;
  int retina_sectors = 20;
  double retina_overlap = 1.2;  // field radius relative to the gap between fields
  double merge_reach = 2.0;     // a saccade merges learned fields within this many radii

  // Motor maps over relative movements: fields per dimension across +-(joint span).
  int motor_fields = 21;
  double motor_radius_cells = 0.75;

  double fovea_radius_px = 4.0;  // a target this near the centre is fixated
  int max_saccades = 4;          // movements before fixate() gives up
  // Babbling: movement sizes log-uniform in [min, max] rad, in a uniform direction. The largest
  // should span the whole field of view, so that every retina field can be sampled: the iCub's
  // 320x240 cameras see about 0.8 rad corner to corner (f ~ 257 px), hence 0.9.
  double babble_min_step = 0.01;
  double babble_max_step = 0.9;
  double neck_babble_share = 0.3;      // share of babbling movements made by the neck
  double eye_range_margin = 0.02;      // rad from the eye limits at which the neck joins
  double neck_recentre_margin = 0.15;  // rad inside the eye limits the neck's share aims for
  double move_tolerance = 0.002;       // rad
  double move_timeout = 2.0;           // s of body time per movement
  bool learn_online = true;            // every movement teaches the maps
  // A target in an area without learned fields (the rim, learned least) gets a saccade
  // extrapolated from the learned fields (extrapolated_motor) instead of a babbling movement,
  // when at least this many are learned; 0 babbles there instead.
  int extrapolate_min_fields = 3;
  double extrapolate_scale_px = 40.0;  // fields this far from the target weigh half as much
  int progress_window = 30;            // fixations in the rolling error of progress_measure()

  // "" when the options can be used, else one sentence naming the first bad field, what is
  // allowed and what was found.
  std::string validate() const;
};

// One movement and what it did to the target.
struct SaccadeResult {
  bool made = false;        // a movement was made
  bool learned = false;     // it was a learned saccade (else babbling)
  bool neck_used = false;   // the neck moved
  bool lost = false;        // the target was not in view afterwards
  bool needs_neck = false;  // not made: the eyes cannot make it and the neck does not know how
  Eigen::Vector2d before = Eigen::Vector2d::Zero();      // retina px
  Eigen::Vector2d after = Eigen::Vector2d::Zero();       // retina px; meaningless when lost
  Eigen::Vector2d eye_delta = Eigen::Vector2d::Zero();   // made: version, tilt (rad)
  Eigen::Vector2d neck_delta = Eigen::Vector2d::Zero();  // made: pitch, yaw (rad)
};

struct Fixation {
  bool fixated = false;
  bool lost = false;
  int saccades = 0;             // movements made
  double first_error_px = 0.0;  // distance from the centre after the first movement
  Eigen::Vector2d residual = Eigen::Vector2d::Zero();  // retina px at the end
};

// What an experiment reports, counted since the last reset_measures() (maps: in total).
struct SaccadeMeasures {
  int retina_fields = 0;  // learned retina fields (eye or neck value)
  int eye_fields = 0;     // activated eye motor fields
  int neck_fields = 0;    // activated neck motor fields
  int links = 0;          // retina -> motor links
  int fixations = 0;      // fixate() calls
  int fixated = 0;
  int fixated_within_two = 0;
  double mean_saccades_to_fixate = 0.0;  // over the fixated ones; 0 if none
  double median_first_error_px = 0.0;    // after one movement; 0 if no fixation
};

class SaccadeLearner {
 public:
  // `options` must be valid (validate() == ""; otherwise core::InternalError: callers that take
  // options from user input check them first). Throws UnknownNameError when the body lacks a
  // named group, and fails a check (core::InternalError) when a group lacks a named joint.
  SaccadeLearner(body::Body& body, SaccadeOptions options);

  // --- development ------------------------------------------------------------------------------
  // The visible part of the reference image, centred, in retina px (at most the whole image).
  // Retina fields outside it are neither learned nor used. A size outside (0, retina size] is a
  // failed check (core::InternalError).
  void set_field_of_view(double width_px, double height_px);
  Eigen::Vector2d field_of_view() const { return fov_; }
  // Joints held still (LCAS constraints); names of the four joints the learner moves.
  void set_locked_joints(const std::vector<std::string>& joints);
  void set_online_learning(bool on) { options_.learn_online = on; }

  // --- acting -----------------------------------------------------------------------------------
  // One random movement (eyes, or the neck with neck_babble_share, or the neck if `neck_only`),
  // learning from where the target went. Not made (made = false) when the target is not in view.
  SaccadeResult babble(const TargetLocator& locate, std::mt19937_64& rng, bool neck_only = false);
  // One learned saccade to the target. Not made when the target is out of view, already in the
  // fovea, or in an unlearned area (of the eye map, or of the neck map when the eyes would pass
  // their range: needs_neck).
  SaccadeResult saccade(const TargetLocator& locate);
  // Movements until the target is in the fovea (at most max_saccades): learned saccades where
  // the map knows the area, babbling where not. Updates the measures.
  Fixation fixate(const TargetLocator& locate, std::mt19937_64& rng);
  // Eyes (and the neck if free) back to the middle of their ranges.
  void rest();

  // --- maps and measures ------------------------------------------------------------------------
  // The eye (version, tilt) and neck (pitch, yaw) movements that should centre a stimulus at
  // `retina` px; nullopt if no learned field in view is near.
  std::optional<Eigen::Vector2d> eye_motor(const Eigen::Vector2d& retina) const;
  std::optional<Eigen::Vector2d> neck_motor(const Eigen::Vector2d& retina) const;
  // For an area without learned fields: the linear map motor = B retina (no movement centres a
  // target already at the centre) fitted by weighted least squares to the learned fields in view
  // (their sample positions and values), each weighted 1 / (1 + (d / extrapolate_scale_px)^2) by
  // its sample's distance d from `retina`, so the nearest fields dominate. nullopt when fewer
  // than extrapolate_min_fields are learned or their positions do not span the plane.
  std::optional<Eigen::Vector2d> extrapolated_motor(const core::SampledFieldMap& map,
                                                    const Eigen::Vector2d& retina) const;
  const core::FieldMap& retina_eye_map() const { return retina_eye_.map(); }
  const core::FieldMap& retina_neck_map() const { return retina_neck_.map(); }
  const core::FieldMap& eye_motor_map() const { return eye_map_; }
  const core::FieldMap& neck_motor_map() const { return neck_map_; }
  const core::LinkSet& eye_links() const { return eye_links_; }
  const core::LinkSet& neck_links() const { return neck_links_; }
  int retina_field_count() const;
  // Retina fields inside the current field of view: the map's present extent.
  int retina_fields_in_view() const;

  // The learned maps and links (exact, core/exact_json.h), and back onto a learner made with the
  // same options: what a study carries from stage to stage (measures start afresh with
  // reset_measures()). A document of another shape is a failed check (core::InternalError).
  nlohmann::json maps_to_json() const;
  void restore_maps(const nlohmann::json& j);

  SaccadeMeasures measures() const;
  // Starts counting afresh (a new stage), the progress window included.
  void reset_measures();
  // For LCAS (lower is better): the median error after one movement over the last
  // progress_window fixations since reset_measures(), in retina px; 0 before any fixation.
  double progress_measure() const;
  // The progress window is full: progress_measure() is a median over progress_window
  // fixations. Report to LCAS only then, or the first, noisy values make its baseline.
  bool progress_ready() const;

  // Retina px of a detector's target.
  Eigen::Vector2d to_retina(const RetinaTarget& target) const;
  bool in_fovea(const Eigen::Vector2d& retina) const;
  bool in_view(const Eigen::Vector2d& retina) const;
  Eigen::Vector2d eye_posture() const;   // version, tilt
  Eigen::Vector2d neck_posture() const;  // pitch, yaw
  const SaccadeOptions& options() const { return options_; }

 private:
  std::optional<Eigen::Vector2d> observe(const TargetLocator& locate) const;
  // Moves the eyes and neck by these deltas (clamped to the limits, locked joints held) and
  // returns the deltas actually made.
  std::pair<Eigen::Vector2d, Eigen::Vector2d> move_by(const Eigen::Vector2d& eye,
                                                      const Eigen::Vector2d& neck);
  void offer(core::SampledFieldMap& map, const Eigen::Vector2d& at, const Eigen::Vector2d& motor,
             double error);
  void link_success(const Eigen::Vector2d& retina, const Eigen::Vector2d& eye,
                    const Eigen::Vector2d& neck);
  bool neck_free() const;
  double neck_share(const Eigen::Vector2d& eye, double margin) const;
  // The target shift (retina px) the neck's part of a saccade to x should make when the eyes,
  // inside their recentre margin near a limit, would move further out by `eye`; nullopt when
  // they would not (the neck then takes its plain share, `share` = neck_share at that margin,
  // which the other axis keeps).
  std::optional<Eigen::Vector2d> recentring_shift(const Eigen::Vector2d& x,
                                                  const Eigen::Vector2d& eye, double share) const;

  body::Body& body_;
  SaccadeOptions options_;
  int version_ = -1, tilt_ = -1, pitch_ = -1, yaw_ = -1;  // indices in their groups
  Eigen::Vector2d eye_lower_, eye_upper_, neck_lower_, neck_upper_;
  Eigen::Vector2d fov_;
  std::vector<bool> field_in_view_;
  std::vector<std::string> locked_;
  core::SampledFieldMap retina_eye_;
  core::SampledFieldMap retina_neck_;
  core::FieldMap eye_map_;
  core::FieldMap neck_map_;
  core::LinkSet eye_links_;
  core::LinkSet neck_links_;
  std::vector<double> first_errors_;   // per fixation since reset
  std::vector<double> recent_errors_;  // all fixations, for progress_measure()
  int fixations_ = 0, fixated_ = 0, within_two_ = 0, saccades_to_fixate_ = 0;
};

}  // namespace ontogeny::learning::saccades
