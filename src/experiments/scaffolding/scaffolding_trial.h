#pragma once
// One reach-grasp-lift trial of experiment `scaffolding` (paper 003, Sec. II and III-A, C): the
// robot perceives the object in its range image, reaches for it (its default: the object's centre
// with a fixed hand orientation), yields to the wrist force/torque sensor's gravity-compensated
// reading (force-guided motion, Sec. II-B.1; both learning/scaffolding/reach_controller.h, on the
// robot's Body alone), closes the fingers on the first touch (Sec. II-C)
// and lifts, then carries the object back towards its body (so that hand and object leave the
// camera's view of the object's place); success is judged by perception (the table is seen
// again where the object stood) and the sensor's load. A simulated caregiver (scripted, sim
// side: it knows where the handle is) pushes and twists the wrist towards a handle grasp, only
// at some moments and with a noisy aim, and holds the wrist there once the hand has arrived.
// A stored trajectory can be replayed instead of reaching (the autonomous lifts, Sec. III-C).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <random>
#include <functional>
#include <string>
#include <vector>

#include "body/image.h"
#include "learning/scaffolding/first_touch.h"
#include "learning/scaffolding/force_guidance.h"
#include "learning/scaffolding/gravity_compensation.h"
#include "learning/scaffolding/reach_controller.h"
#include "perception/neighbourhood_truncation.h"
#include "perception/range_image.h"
#include "sim/object_file.h"
#include "sim/range_camera.h"
#include "sim/scaffolding_platform.h"

namespace ontogeny::experiments::scaffolding {

// The caregiver's behaviour. The paper says only that a human guided partially; these are ours.
struct CaregiverOptions {
  double help_probability = 0.6;  // chance that it pushes during each window
  double help_window = 0.2;       // s
  double aim_noise = 0.004;       // m, per axis, drawn once per trial
  double aim_noise_deg = 5.0;     // deg, its idea of the handle's direction
  double force_gain = 250.0;      // N per m of palm error
  double max_force = 8.0;         // N
  double moment_gain = 1.5;       // N m per rad of orientation error
  double max_moment = 0.6;        // N m
  // The handle grasp it aims for: the palm this far outside the handle's bar and this far back
  // along the fingers from it (so the fingers wrap the bar through the handle's opening).
  double grasp_out = 0.012;   // m: the handle's side bar at the finger's palm side
  double grasp_back = 0.052;  // m: the bar just past the palm's end, at the knuckles
  double grasp_height = 0.0;  // m above the handle's middle
  // Holding (hold_radius 0: never): once the palm has come within hold_radius of its grasp, the
  // caregiver keeps hold of the wrist for the rest of the reach. It pushes at every moment, no
  // longer partially, and aims hold_press nearer the object (along the handle's direction from
  // the object's centre), so the fingers rest against the bar while the first touch builds up.
  // A touch needs the bar against a finger at a joint: the joints' sites lie on the fingers'
  // axes, 9 mm inside their surface, and a 7 mm bar touching there is 16-18 mm from the site.
  double hold_radius = 0.015;  // m
  double hold_press = 0.005;   // m
};

// The range segmentation with Sec. II-C's region of interest: the volume over the platform's
// table, from 5 mm to 0.4 m above its top.
perception::RangeSegmentationOptions table_segmentation();

struct TrialOptions {
  // The robot's reach and force-guided motion (its path to the object's perceived centre, the
  // guidance gains, the sensor's filter and deadbands, the safety stop).
  learning::scaffolding::GuidedReachOptions reach;
  double reach_seconds = 8.0;  // the reach gives up (and closes) after this
  double close_seconds = 0.8;
  double lift_height = 0.15;  // m
  double lift_seconds = 1.5;
  // After the lift the hand carries the object this far back towards the body before the robot
  // looks at the table: held over its former place, hand and object hid that place from the
  // range camera at the top right.
  double carry_back = 0.15;    // m
  double carry_seconds = 1.0;  // s
  double hold_seconds = 0.5;
  double min_load = 0.8;        // N of vertical load gained for "lifted" (a mug is 1.5-4 N)
  double min_table_seen = 0.5;  // share of the object's former pixels that now show the table
  learning::scaffolding::FirstTouchOptions touch;
  perception::RangeSegmentationOptions segmentation = table_segmentation();
  // Which perceived points have a neighbourhood the view cut off (TrialResult::occluded, cut);
  // its radius is the handle classifier's delta (ScaffoldingSettings::trial_options()).
  perception::TruncationOptions truncation;
  CaregiverOptions caregiver;
  // The platform's cable and sensor (robot.cable_*, robot.ft_drift_*); its objects are the
  // trial's.
  sim::ScaffoldingPlatformParams platform;
};

// What one trial needs from outside: the object and its placement, the learned gravity model.
struct TrialSetup {
  const sim::ObjectModel* object = nullptr;
  Eigen::Vector3d at = Eigen::Vector3d::Zero();  // base centre on the table
  double yaw_deg = 0.0;
  bool guided = false;
  bool perceive_only = false;  // stop after perception and ground truth (the novel objects)
  // Replayed instead of reaching (autonomous lifts): arm set-points every control period, and the
  // index at which the fingers close.
  const std::vector<Eigen::VectorXd>* replay = nullptr;
  int replay_close_step = -1;
  // Asked every control period of the reach, close, lift and carry; true ends the trial there
  // with TrialResult::stopped set (a trial lasts seconds: a stop should not wait for its end).
  std::function<bool()> stop_requested = nullptr;
};

struct TrialResult {
  bool stopped = false;         // TrialSetup::stop_requested ended it: nothing to count
  bool seen = false;            // the object was found in the range image
  bool aborted = false;         // the caregiver pushed beyond the safety limit
  bool touched = false;         // the first touch was detected before the fingers closed
  bool lifted = false;          // table seen again and load gained
  double table_seen = 0.0;      // share of the object's former pixels now seeing the table
  double load_gain = 0.0;       // N
  double rise_true = 0.0;       // m, the object's true rise (ground truth, for the series)
  double sim_seconds = 0.0;
  // The object as perceived before the reach: points (robot frame), which the fingers touched
  // first, and which lie on a handle geom (ground truth by a ray per pixel).
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2i> pixels;  // each point's range pixel (u, v)
  std::vector<bool> first_touch;
  std::vector<bool> true_handle;
  // Per point: its neighbourhood is cut off by a nearer surface or by the segmentation
  // (perception/neighbourhood_truncation.h).
  std::vector<bool> occluded, cut;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  // The arm's set-points, every control period, and when the fingers closed.
  std::vector<Eigen::VectorXd> trajectory;
  // The arm's joint positions as measured one control period after each set-point (the servos
  // yield to the caregiver's push and to gravity).
  std::vector<Eigen::VectorXd> measured;
  int close_step = -1;
  body::ImageRGB before, after;  // range images, object pixels red, first touch yellow
  std::string note;
};

// Runs one trial on a fresh platform. Throws body::PhysicsError when the simulation fails (or
// the arm's set-points turn non-finite): the run ends there, and what was measured is written.
TrialResult run_trial(const TrialSetup& setup, const TrialOptions& options,
                      const learning::scaffolding::GravityModel& gravity, std::mt19937_64& rng);

// Autonomous lifts, ours (the paper replays the chosen trajectory as it was recorded): the arm
// set-points `q` of a guided lift (the reach before index `close_step`, the lift and carry from
// it on) turned to a new placement of the same object. The palm's pose at each set-point (forward
// kinematics on an empty platform; robot frame, palm site and sensor frame) is turned about the
// vertical axis through the object's centre by `angle` (rad, counter-clockwise seen from above)
// and moved with the centre from `from_centre` to `to_centre` (their horizontal parts; the robot's
// perceived centroids). During the reach the turn and the move grow smoothly from none at the
// first set-point (the start posture, which every trial shares) to all of it at the close, so the
// hand comes round the object instead of jumping; the lift and carry keep the recorded
// displacements from the close in the robot frame, the hand turned by `angle`. Each pose is
// solved by damped least squares, within the joint limits, from the previous solution moved by the
// recorded step. No turn and no move give the recorded set-points back. A close_step outside
// [1, q.size()] is a failed check (core::InternalError).
struct TurnedTrajectory {
  std::vector<Eigen::VectorXd> q;
  double max_position_error = 0.0;     // m: the palm's worst miss of its turned path
  double max_orientation_error = 0.0;  // rad: the hand's worst miss of its turned orientation
};
TurnedTrajectory turn_trajectory(const std::vector<Eigen::VectorXd>& q, int close_step,
                                 const Eigen::Vector3d& from_centre,
                                 const Eigen::Vector3d& to_centre, double angle);

// Autonomous lifts, ours: set-points that make the arm reach as it was measured to move during a
// recorded lift (`measured`: joint positions, rad, one per set-point of `set_points`), rather
// than as it was told to (the set-points, from which the caregiver's push had deflected it). The
// servos' sag under the arm's own weight is measured on an empty platform (the hand open): the arm
// told to go to every `every`-th measured posture (and the last) and left to settle for
// `settle_seconds`; each measured posture gets its sag, interpolated between those samples,
// added. Over the last `blend_steps` before `close_step` the result blends linearly into the
// recorded set-points, and from the close on (the fingers close and the arm lifts, the caregiver
// no longer pushing) it is the recorded set-points: where the arm sprang back to when the
// caregiver let go, and where the fingers closed. Empty or unequal lists, close_step outside
// [0, size], blend_steps < 0, every < 1 or settle_seconds <= 0 are a failed check
// (core::InternalError).
std::vector<Eigen::VectorXd> measured_replay(const std::vector<Eigen::VectorXd>& set_points,
                                             const std::vector<Eigen::VectorXd>& measured,
                                             int close_step, int blend_steps = 20, int every = 10,
                                             double settle_seconds = 0.2);

// The range camera's optical frame in the robot (world) frame for the default platform.
Eigen::Isometry3d range_camera_pose();

// The range image as grey levels by depth, `red` pixels red and `yellow` pixels yellow (pixel
// lists (u, v)).
body::ImageRGB draw_range(const body::RangeFrame& frame, const std::vector<Eigen::Vector2i>& red,
                          const std::vector<Eigen::Vector2i>& yellow);

}  // namespace ontogeny::experiments::scaffolding
