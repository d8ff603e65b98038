#pragma once
// How the infant iCub looks in `reaching` (paper 000 Alg. 1, "saccade to the hand"): both eyes'
// images developed for the stage (perception/developing_vision.h) and run through the feature
// detectors; the hand found by the motion it makes when it wiggles its wrist (hand regard: the
// infant watches its moving hand), a toy by its colour; and a binocular fixation.
//
// The fixation centres the target in the left eye by the camera's geometry (a target at pixel
// offset d needs the eye turned by atan(d / f); the neck takes what the eyes' range cannot) and
// then turns the right eye onto it by vergence (learning/saccades/vergence.h). The paper's
// saccades are learned (the `saccades` experiment); here they are geometric, a departure that
// `reaching`'s docs page lists: reaching by hand regard is what this experiment measures.

#include <Eigen/Core>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "learning/reaching/gaze_reach.h"
#include "learning/saccades/vergence.h"
#include "perception/developing_vision.h"
#include "perception/feature_detectors.h"
#include "perception/stereo_match.h"
#include "sim/mujoco_body.h"

namespace ontogeny::experiments::reaching {

// The infant eyes' developed vision: VisionTable::infant() scaled relative to the mature eye, as
// `saccades` develops it. IcubEyes and the study's proto-object eye both use it.
perception::DevelopingVisionOptions infant_vision_options();

struct EyesOptions {
  double fovea_px = 4.0;        // a target this near the left image's centre is fixated
  int max_saccades = 4;         // movements before a fixation gives up
  double eye_margin_deg = 3.0;  // the eyes stay this far inside their range; the neck does more
  double wiggle_deg = 8.0;      // the wrist pitch's wiggle that shows where the hand is
  double wiggle_seconds = 0.1;
  double row_tolerance_px = 10.0;  // the right eye's target lies within this of the left's row
  // What the right eye converges on: "detector" (the left's detector kind: the hand's largest
  // moving target, a toy's colour on the left's row) or "correlation" (the left eye's foveal
  // patch found on its row in the right image, perception/stereo_match.h) or
  // "motion_correlation" (for the hand, the left eye's foveal patch of its wiggle's change found
  // on its row in the right eye's change, as change_match says; a toy as "detector").
  std::string vergence_match = "motion_correlation";
  perception::StereoMatchOptions change_match{
      .patch_px = 61, .min_score = 0.5, .smoothing_px = 2.0};
  // After a fixation the head turns to where the left eye looks and the eyes turn back by as
  // much (twice at most, re-centring the target each time), so that one place is fixated with
  // one head configuration wherever the gaze came from (ours, off by default: on held-out seeds
  // 11-12 it did not raise reach success and cost V fields; reaching.md has the figures).
  bool head_follows = false;
  // A saccade's turn: the eyes first, the neck what their range cannot (negative, ours), or the
  // neck this share of the whole gaze and the eyes the rest (0-1), one head per gaze.
  double neck_share = 0.5;
  learning::saccades::VergenceOptions vergence;  // the right eye's convergence on the target
};

// Where a target is in one camera's image, pixels (top-left origin); nullopt if not seen.
using Finder = std::function<std::optional<Eigen::Vector2d>(const char* camera)>;

struct Look {
  bool fixated = false;    // the left eye has it in its fovea
  bool converged = false;  // and the right eye too (the vergence converged)
  int saccades = 0;
  learning::reaching::Gaze gaze;
  Eigen::VectorXd head;  // neck (3) and eyes (3) joints, rad
};

class IcubEyes {
 public:
  IcubEyes(sim::MujocoBody& body, perception::FeatureOptions detectors, EyesOptions options);

  void set_stage(int stage) { stage_ = stage; }

  // The hand of `arm_group` (a 7-joint iCub arm) in `camera`: the largest motion target while
  // the wrist pitch wiggles and comes back; in the right eye under motion_correlation, where the
  // left eye's last change is found in the right's.
  std::optional<Eigen::Vector2d> find_hand(const char* camera, const std::string& arm_group);
  // The largest colour target in `camera`; in the right eye, the largest of the colour the left
  // eye last found within the row tolerance of the left image's centre row (where the left
  // eye's fixated target is).
  std::optional<Eigen::Vector2d> find_toy(const char* camera);

  // A binocular fixation of what `find` finds.
  Look fixate(const Finder& find);
  learning::reaching::Gaze gaze() const;
  Eigen::VectorXd head() const;
  // The neck and eyes to `head` (6 joints), as a remembered look (saccadeVfield).
  void look_to(const Eigen::VectorXd& head);
  // Where to look for a hand not in view, in turn: the head (6 joints) turned down and towards
  // the arm's side in a few steps, the eyes centred.
  std::vector<Eigen::VectorXd> search_postures(bool left_side) const;

  int frames() const { return frames_; }
  // From now on each developed image is also copied into `views` by camera (the viewer's
  // insets); nullptr stops it. `views` must outlive the eyes or the next call.
  void keep_views(std::map<std::string, body::ImageRGB>* views) { views_ = views; }
  // The current stage's developed field radius, px (infinite when it covers the image).
  double field_radius_px() const { return left_vision_.filter(stage_).field_radius_px; }

 private:
  perception::DevelopedImage developed(const char* camera);
  bool centre_once(const Eigen::Vector2d& pixel);  // false if the head cannot turn further
  // Saccades until the target is in the left fovea (true) or lost or the head is stuck.
  bool centre(const Finder& find, int& saccades);
  Finder right_finder(const Finder& find);
  // The neck takes over the left eye's turn in the head; false if it moved (almost) nothing.
  bool head_follows();

  sim::MujocoBody& body_;
  EyesOptions options_;
  perception::DevelopingVision left_vision_, right_vision_;
  perception::FeatureDetectors left_detectors_, right_detectors_;
  body::CameraIntrinsics camera_;
  int stage_ = 1;
  int frames_ = 0;
  std::optional<int> left_toy_colour_;  // the colour class of the left eye's last toy
  body::ImageRGB left_change_;          // the left eye's last wiggle's change (motion_correlation)
  std::map<std::string, body::ImageRGB>* views_ = nullptr;
};

}  // namespace ontogeny::experiments::reaching
