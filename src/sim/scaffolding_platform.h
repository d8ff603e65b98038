#pragma once
// The platform of paper 003 (learning to grasp with parental scaffolding, Sec. II-A): a 7-DOF arm
// on a vertical bar like a human right arm, a five-fingered 16-DOF hand, a 6-axis force/torque
// sensor between wrist and hand, a range camera at the top right looking at a black table, and
// the objects of object files (sim/object_file.h) on it. The hand's heavy cables are an
// unmodelled wrench at the sensor. models/scaffolding/scaffolding_platform.xml documents frames,
// joint signs and ranges (the paper's q1..q7), dimensions, servos and contacts.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "sim/mujoco_body.h"
#include "sim/object_file.h"
#include "sim/range_camera.h"

namespace ontogeny::sim {

namespace scaffolding_names {
// Body joint groups.
inline constexpr const char* kArm = "arm";    // q1..q7
inline constexpr const char* kHand = "hand";  // 16 joints: thumb 4, then each finger 3
inline constexpr int kArmJointCount = 7;
inline constexpr const char* kArmJoints[kArmJointCount] = {
    "shoulder_pitch",  // q1
    "shoulder_roll",   // q2
    "upper_arm_roll",  // q3
    "elbow",           // q4
    "forearm_roll",    // q5  } the gravity scan's joints
    "wrist_pitch",     // q6  }
    "hand_roll",       // q7  } axis = h_z, the middle finger direction
};
inline constexpr int kHandJointCount = 16;
inline constexpr const char* kHandJoints[kHandJointCount] = {
    "thumb_opposition", "thumb_abduction", "thumb_prox",  "thumb_distal",
    "index_spread",     "index_prox",      "index_mid",   "middle_spread",
    "middle_prox",      "middle_mid",      "ring_spread", "ring_prox",
    "ring_mid",         "little_spread",   "little_prox", "little_mid"};
// Cameras and sensors.
inline constexpr const char* kRangeCamera = "range_camera";
inline constexpr const char* kWristForceTorque = "wrist_ft";  // Body force/torque sensor
// Body frames (sites; frame_pose, frame_jacobian: what the robot knows from its own kinematics).
inline constexpr const char* kWristFtSite = "wrist_ft";  // sensor frame: x h_x, y palm normal,
                                                         // z middle finger direction
inline constexpr const char* kPalmSite = "palm_centre";  // centre of the palm face
// Ground truth for scripted actors and scoring (world access only).
inline constexpr const char* kHandBody = "hand";  // everything below the sensor
inline constexpr const char* kShoulderSite = "shoulder";
inline constexpr const char* kElbowSite = "elbow";
inline constexpr const char* kWristSite = "wrist";  // q6's axis, the wrist centre
inline constexpr const char* kTable = "table";      // geom; its top at kTableTop
// Sites at the finger joints and tips (paper 003 Sec. II-C: object points within 2 cm of a finger
// joint are touch points); Body frames too.
inline constexpr int kFingerSiteCount = 15;
inline constexpr const char* kFingerSites[kFingerSiteCount] = {
    "thumb_prox_joint",  "thumb_mid_joint",  "thumb_tip",         "index_prox_joint",
    "index_mid_joint",   "index_tip",        "middle_prox_joint", "middle_mid_joint",
    "middle_tip",        "ring_prox_joint",  "ring_mid_joint",    "ring_tip",
    "little_prox_joint", "little_mid_joint", "little_tip"};
// The hand's collision geoms (palm and phalanges): contacts with these are the hand's touches.
inline constexpr int kHandGeomCount = 12;
inline constexpr const char* kHandGeoms[kHandGeomCount] = {
    "palm",        "thumb_meta",  "thumb_prox", "thumb_dist", "index_prox",  "index_dist",
    "middle_prox", "middle_dist", "ring_prox",  "ring_dist",  "little_prox", "little_dist"};
// Labels of the persistent wrenches on kHandBody (WorldProbe::set_body_wrench).
inline constexpr const char* kCableWrench = "cable";
inline constexpr const char* kCableTension = "cable_tension";
inline constexpr const char* kCaregiverWrench = "caregiver";
}  // namespace scaffolding_names

// Dimensions, metres (models/scaffolding/scaffolding_platform.xml).
inline constexpr double kTableTop = 0.75;  // z of the table top
inline constexpr double kTableMinX = 0.25, kTableMaxX = 0.95;
inline constexpr double kTableHalfWidth = 0.45;  // |y| <= this
inline constexpr double kShoulderHeight = 1.15;  // shoulder at (0, 0, this)
inline constexpr double kUpperArmLength = 0.35;
inline constexpr double kForearmLength = 0.33;  // elbow -> wrist centre
inline constexpr double kWristToSensor = 0.06;  // wrist centre -> wrist_ft along h_z
// Where an object stands by default: on the table in front of the robot, in the camera's view.
inline const Eigen::Vector3d kDefaultObjectPosition{0.55, 0.0, kTableTop};

// The paper's initial posture of the gravity scan, degrees (Sec. II-B.2).
inline constexpr double kScanInitialDeg[7] = {90.0, 0.0, 0.0, -90.0, 0.0, 0.0, -80.0};

// An object file's model and where it starts: its base centre at p_W, turned by yaw about z.
struct PlacedObject {
  ObjectModel model;
  Eigen::Vector3d p_W = kDefaultObjectPosition;
  double yaw_deg = 0.0;
};

// Camera, cables, noise and objects of the platform. Config keys, as the experiment exposes
// them: robot.image_width, robot.image_height, robot.camera_deg_per_pixel,
// robot.camera_position, robot.camera_target, robot.cable_force, robot.cable_point,
// robot.cable_moment, robot.range.* (RangeCameraOptions).
struct ScaffoldingPlatformParams {
  int image_width = 176;  // the SR-4000's 176 x 144
  int image_height = 144;
  // Vertical field of view / image height, degrees (SR-4000: 0.23). Pixels are square.
  double camera_deg_per_pixel = 0.23;
  // Top right of the scene (the robot's right, above the table), looking at the table's middle.
  Eigen::Vector3d camera_position{0.5, -0.6, 1.45};
  Eigen::Vector3d camera_target{0.5, 0.0, kTableTop};
  // The heavy cables of the hand: a constant world-frame pull acting at a point fixed in the
  // sensor frame (the cable exit on the back of the hand) plus a constant world-frame bending
  // moment. Both load the sensor as functions of the hand's orientation alone that no model of
  // the hand's own weight predicts; eq. 1 can learn them (they are linear in R_WS). Ours: about a
  // third of the hand's weight, pulling down and back towards the bar.
  Eigen::Vector3d cable_force_W{-1.5, 0.0, -2.5};   // N
  Eigen::Vector3d cable_point_S{0.0, -0.03, 0.02};  // m, sensor frame
  Eigen::Vector3d cable_moment_W{0.0, -0.1, 0.05};  // N m
  // The cables' tension (issue 15): an elastic cable from a point on the forearm, behind the
  // wrist, to the same cable exit on the hand, bypassing the sensor. Its pull depends on the
  // wrist's angles (q6, q7), not only on the hand's orientation, so eq. 1 cannot learn it
  // exactly, as it could not the paper's "movement of the heavy cables". 0 stiffness: the
  // constant cable alone, which eq. 1 fits exactly (the noise floor).
  double cable_stiffness = 5.0;                         // N/m
  double cable_rest_length = 0.0;                       // m: always taut
  Eigen::Vector3d cable_anchor_F{-0.04, 0.0, -0.25};    // m, forearm frame: 8 cm before the wrist
  // The force/torque sensor's zero drift, per hour of body time, along a fixed sensor-frame
  // direction (1, -1, 1)/sqrt 3. Ours: a strain-gauge sensor's zero moves of the order of
  // 0.05% of its rated load per 10 K (HBM's temperature coefficient of the zero point); on a
  // ~200 N / ~8 N m sensor warming ~5 K over a real scan of hours, about 0.05 N and 0.002 N m,
  // which our scan (0.1 s per posture, ~10 min of body time) compresses into these rates.
  double ft_drift_force_per_hour = 0.3;    // N/h
  double ft_drift_moment_per_hour = 0.012;  // N m/h
  RangeCameraOptions range;
  double timestep = 0.002;       // s; the grasp physics is tested at this and 0.001
  double control_period = 0.01;  // s, a multiple of timestep
  std::vector<PlacedObject> objects;

  // "" if every field is in range, else a message naming the first bad field and its range.
  std::string validate() const;
};

// Renders the model template with `params` and builds the body: joint groups arm (kArmJoints)
// and hand (kHandJoints), camera range_camera at image_width x image_height, force/torque sensor
// wrist_ft, no touch sensors, frames kWristFtSite, kPalmSite and kFingerSites; the cable wrench is
// set (label kCableWrench). The body starts (and reset() returns) with every joint at 0: the arm
// hanging beside the table's front edge, the hand open. Going straight to a posture over the table
// would sweep the hand through the table: use WorldProbe::set_joint_positions for setup (e.g. the
// scan posture kScanInitialDeg). Params that fail validate() are a failed check
// (core::InternalError: callers validate user input first); throws ModelError if the model will
// not load (e.g. two objects of one name).
std::unique_ptr<MujocoBody> make_scaffolding_platform(const ScaffoldingPlatformParams& params = {});

// The caregiver's push and twist on the hand, just below the sensor (so the sensor feels it):
// force f_W and moment m_W, world frame, held until changed or cleared. Scripted actors only.
void set_caregiver_wrench(MujocoBody& body, const Eigen::Vector3d& f_W, const Eigen::Vector3d& m_W);
void clear_caregiver_wrench(MujocoBody& body);

// Contacts between the hand's geoms (kHandGeoms) and any geom of `object` (an object's name):
// per contact the hand geom, the object geom, p_W and the normal force. First-touch ground truth.
std::vector<WorldProbe::Contact> hand_object_contacts(const MujocoBody& body,
                                                      const std::string& object);

}  // namespace ontogeny::sim
