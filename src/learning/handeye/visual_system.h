#pragma once
// The visual half of paper 001's hand-eye system: the visual sensor (VS), the visual map (VM) that
// drives saccades, and the periphery view sensor (PVS) that places a seen stimulus in eye space.
// The VS has the paper's two parts: a periphery sensor, changes() over the whole image (what
// appeared or moved, and where, Sec. 3.1.5), and a central sensor, in_fovea().
//
// Frames. Retinal positions are pixels relative to the image centre, x right, y down. Eye
// postures are the joint readings of the body's eye group (radians). A "VMM position" is an eye
// posture: the posture that fixates the stimulus (paper 001 Sec. 3.1.4).
//
// The VM is a 20x20 polar receptive-field map over the retina (Sec. 3.1.3): a field's motor value
// is the eye movement that brings a stimulus at its centre to the fovea. Paper 001 takes the VM
// as learned before ([31]); here it is learned first, by saccade babbling (learn_by_babbling).

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "body/body.h"
#include "core/field_map.h"
#include "perception/color_blobs.h"

namespace ontogeny::learning::handeye {

struct VisualSystemOptions {
  std::string camera = "eye";
  std::string eye_group = "eye";
  perception::HsvRange target_colour = perception::green();
  int min_blob_area = 6;           // px: smaller specks are noise
  double fovea_radius_px = 3.0;    // a stimulus this close to the centre is fixated
  double new_blob_match_px = 2.0;  // a blob that moved less than this did not change
  int vm_rings = 20;               // VM capacity: rings x sectors (paper: 20x20)
  int vm_sectors = 20;
  double vm_overlap = 1.2;       // VM field radius relative to the gap between fields
  int max_saccades = 5;          // corrective saccades before giving up on a fixation
  double eye_tolerance = 0.001;  // rad: eye move accuracy
  bool learn_online = true;      // every saccade's residual refines the VM field it used
};

// One stimulus on the retina.
struct Stimulus {
  Eigen::Vector2d retina;  // px from the image centre
  double area = 0.0;       // px
};

struct Fixation {
  bool fixated = false;          // the stimulus ended inside the fovea
  int saccades = 0;              // saccades made
  Eigen::Vector2d eye;           // eye posture at the end (rad)
  Eigen::Vector2d residual;      // retinal position of the stimulus at the end (px)
  Eigen::Vector2d vmm_position;  // PVS estimate of the fixating posture: eye + VM(residual)
};

// The retinal shift that most stimulus pairs between two frames agree on, and the number of
// pairs that agree, when the eye moved and the world did not. Pairs agree within
// 3 px + 15% of the shift (a rotating camera does not shift the image exactly uniformly).
struct Shift {
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();
  int inliers = 0;
};
// Ties (e.g. one pair each when stimuli left the view) go to the shift nearest `expected`.
Shift consensus_shift(const std::vector<Stimulus>& before, const std::vector<Stimulus>& after,
                      const Eigen::Vector2d& expected = Eigen::Vector2d::Zero());
double shift_tolerance(const Eigen::Vector2d& shift);

// What babbling produced, for the report (paper 001 Fig. 4 shows a VM with 94 fields).
struct BabbleStats {
  int movements = 0;
  int samples = 0;
  int fields_learned = 0;
};

class VisualSystem {
 public:
  VisualSystem(body::Body& body, VisualSystemOptions options);

  // --- VS ---------------------------------------------------------------------------------------
  // All stimuli of the target colour now in view, largest first. Empty if the camera gave no frame.
  std::vector<Stimulus> look();
  // Stimuli that appeared or moved since `before` (the periphery sensor's "changes").
  std::vector<Stimulus> changes(const std::vector<Stimulus>& before,
                                const std::vector<Stimulus>& after) const;
  bool in_fovea(const Eigen::Vector2d& retina) const;

  // --- VM ---------------------------------------------------------------------------------------
  // Saccade babbling: random eye movements; every stimulus tracked across a movement is a sample
  // of "this movement brings that retinal position to the centre". Then `refinements` directed
  // saccades correct the learned fields with the residual error they leave.
  // `stop`, if given, is polled between saccades (Ctrl-C).
  BabbleStats learn_by_babbling(int movements, int refinements, std::mt19937_64& rng,
                                const std::function<bool()>& stop = {});
  // Online VM learning from every saccade (options().learn_online) can be paused, so that a test
  // measures the VM without changing it.
  void set_online_learning(bool on) { options_.learn_online = on; }
  // The eye movement (rad) that should centre a stimulus at `retina`: the learned VM fields near
  // it (within twice their radius) merged by eq. 13, corrected to first order with the retinal
  // positions their samples were taken at (core::merge_motor_local_linear), so that a field's
  // value is not applied unchanged across its whole patch. nullopt if no learned field is near.
  std::optional<Eigen::Vector2d> saccade_motor(const Eigen::Vector2d& retina) const;
  // Half-width (rad) of the eye-space area a stimulus at `retina` may occupy: the radius of the VM
  // field that places it, converted to eye units (the PVS widening of eq. 12).
  double pvs_half_width(const Eigen::Vector2d& retina) const;
  const core::FieldMap& vm() const { return vm_.map(); }

  // --- saccades and PVS -------------------------------------------------------------------------
  // Saccades to the stimulus at `retina` until it is in the fovea (or max_saccades). The target
  // is tracked across saccades by the image shift all stimuli share (the eye moved, the world
  // did not), so another stimulus that lands nearer the centre is not mistaken for it. `view` is
  // the frame `retina` was seen in; without it the eye looks first.
  Fixation fixate(const Eigen::Vector2d& retina, const std::vector<Stimulus>& view);
  Fixation fixate(const Eigen::Vector2d& retina);
  // PVS (eq. 10): the eye posture that would fixate a stimulus at `retina` seen from `eye`.
  std::optional<Eigen::Vector2d> pvs(const Eigen::Vector2d& eye,
                                     const Eigen::Vector2d& retina) const;

  Eigen::Vector2d eye_posture() const;
  // Turns the eye back to the middle of its range, where it sees the whole workspace.
  void rest();
  const body::JointGroupInfo& eye_group() const;
  const VisualSystemOptions& options() const { return options_; }
  int frames_captured() const { return frames_; }

 private:
  void move_eye_by(const Eigen::Vector2d& delta);
  void record_sample(const Eigen::Vector2d& retina, const Eigen::Vector2d& motor, double quality);

  body::Body& body_;
  VisualSystemOptions options_;
  Eigen::Vector2d centre_;  // principal point, px
  // Per VM field: its motor value, the retinal position of its sample and its estimated px error.
  core::SampledFieldMap vm_;
  int frames_ = 0;
};

}  // namespace ontogeny::learning::handeye
