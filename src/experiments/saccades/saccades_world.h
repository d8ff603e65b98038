#pragma once
// The world of the `saccades` experiment (paper 000, Sec. II-C, II-D): a scripted experimenter
// who shows the iCub one toy at a time at a random place in its current field of view, and the
// robot's vision as the saccade learner sees it: the left eye's camera image, developed to the
// current vision stage (perception/developing_vision.h) and run through the four feature
// detectors (perception/feature_detectors.h). The learner's target comes from the detectors
// only; the toy's true position (its projection) is used for scoring, never for learning.
//
// Stimuli, one per detector: the red ball (a colour target), the bright cylinder (a brightness
// target), the banded black box (an edge shape) and the two-coloured cube shaken by the
// experimenter (a motion target: between two frames it moves by motion_step_m across the line of
// sight; the eyes are still while the frames are taken).
//
// Camera faults: with dropout_rate > 0 the camera delivers no frame, now and then, for
// dropout_frames frames in a row. The world waits for a frame up to retry_frames frame periods
// (body time passes) and otherwise reports the target as not in view; both are counted.

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <string>

#include "learning/saccades/saccade_learner.h"
#include "perception/developing_vision.h"
#include "perception/feature_detectors.h"
#include "sim/mujoco_body.h"

namespace ontogeny::experiments::saccades {

enum class StimulusKind { kColour = 0, kBright = 1, kEdge = 2, kMotion = 3 };
inline constexpr int kStimulusKindCount = 4;
// "colour", "bright", "edge", "motion" (config values and report labels).
const char* stimulus_name(StimulusKind kind);
// The kind of that name; nullopt for an unknown name (the settings report it as bad input).
std::optional<StimulusKind> stimulus_from_name(const std::string& name);

struct WorldOptions {
  double min_depth = 0.35;           // m from the eye: where the experimenter holds a toy
  double max_depth = 0.75;           // m
  double rim_margin_px = 10.0;       // toys are placed this far inside the field's rim (image px)
  double motion_step_m = 0.012;      // the shaken toy's displacement between two frames
  double frame_period = 1.0 / 30.0;  // s between frames (the iCub's 30 Hz)
  double dropout_rate = 0.0;         // chance per frame that an outage starts
  int dropout_frames = 10;           // frames an outage lasts
  int retry_frames = 15;             // frames to wait for a frame before giving up
};

// What the camera and the detectors did, for summary.json.
struct WorldCounters {
  std::int64_t frames = 0;          // frames asked for
  std::int64_t frames_dropped = 0;  // asked for, none delivered
  std::int64_t outages = 0;         // runs of dropped frames
  std::int64_t gave_up = 0;         // looks that found no frame within retry_frames
  std::int64_t looks = 0;           // target look-ups
  std::int64_t looks_seen = 0;      // ... that found the stimulus
};

class SaccadeWorld {
 public:
  // `body` is the iCub platform; `vision` develops its left camera's images. The dropout stream
  // has its own seed, so camera faults never change the experimenter's choices.
  SaccadeWorld(sim::MujocoBody& body, const perception::DevelopingVision& vision,
               perception::FeatureOptions detectors, WorldOptions options,
               std::uint64_t dropout_seed);

  void set_stage(int stage);
  int stage() const { return stage_; }

  // The experimenter shows the toy of `kind` (all others away) at a random pixel within
  // `radius_px` of the image centre (and inside the image), at a random depth, never inside the
  // table. Returns false if no such place was found (the toy is then away).
  bool present(StimulusKind kind, double radius_px, std::mt19937_64& rng);
  // Every toy away, out of view.
  void clear();
  // The experimenter's scene for the report: every toy at once, at fixed places in view.
  void show_all_toys();

  // What the learner sees: the shown stimulus as the detector of its kind finds it in the
  // developed image (the largest target of that kind), or nullopt. A second look while body time
  // and the scene stand still sees the same frame, and is answered from the first.
  std::optional<learning::saccades::RetinaTarget> locate();
  // The learner's locator (calls locate()).
  learning::saccades::TargetLocator locator();

  // Ground truth for scoring: where the shown toy's centre projects now, in retina px (320x240
  // reference pixels from the image centre, as the learner's retina); nullopt if behind.
  std::optional<Eigen::Vector2d> true_retina() const;

  // One frame of the left camera as it is (camera faults aside) and as the stage sees it.
  body::ImageRGB capture_raw();
  perception::DevelopedImage develop(const body::ImageRGB& raw) const;

  // The developed field's radius in image px (infinite when it covers the whole image).
  double field_radius_px() const;
  const WorldCounters& counters() const { return counters_; }
  // From now on each developed image is also copied into `views` by camera (the viewer's
  // insets); nullptr stops it. `views` must outlive the world or the next call.
  void keep_views(std::map<std::string, body::ImageRGB>* views) { views_ = views; }

 private:
  std::optional<learning::saccades::RetinaTarget> look(StimulusKind kind);
  // A frame, or an empty image while the camera is in an outage.
  body::ImageRGB frame();
  // A frame, waiting up to retry_frames frame periods; empty if none came.
  body::ImageRGB wait_for_frame();
  Eigen::Vector3d point_at_pixel(const Eigen::Vector2d& pixel, double depth) const;

  sim::MujocoBody& body_;
  const perception::DevelopingVision& vision_;
  perception::FeatureDetectors detectors_;
  WorldOptions options_;
  std::mt19937_64 dropout_rng_;
  int stage_ = 1;
  int outage_left_ = 0;
  std::optional<StimulusKind> shown_;
  Eigen::Vector3d toy_centre_ = Eigen::Vector3d::Zero();  // where the shown toy is held
  Eigen::Vector3d shake_ = Eigen::Vector3d::Zero();       // motion: the displacement per frame
  int width_ = 0, height_ = 0;
  WorldCounters counters_;
  // The last look, valid while body time and the scene stand still (the same frame again).
  bool cached_ = false;
  double cached_time_ = 0.0;
  std::optional<learning::saccades::RetinaTarget> cached_target_;
  std::map<std::string, body::ImageRGB>* views_ = nullptr;
};

// The infant looks elsewhere: the eyes anywhere in their range, the neck (if free) within a
// range that keeps the gaze about the table.
void look_around(sim::MujocoBody& body, bool neck_free, std::mt19937_64& rng);

// The eyes' and the neck's joints, to come back to.
struct Posture {
  Eigen::VectorXd eyes, neck;
};
Posture posture(const sim::MujocoBody& body);
void restore(sim::MujocoBody& body, const Posture& p);

// The learner's field of view for a stage: the developed field's bounding box within the image,
// in retina px.
Eigen::Vector2d learner_field_of_view(const perception::StageFilter& f, int width, int height,
                                      const learning::saccades::SaccadeOptions& o);

}  // namespace ontogeny::experiments::saccades
