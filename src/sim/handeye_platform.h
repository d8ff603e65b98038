#pragma once
// The hand-eye platform: two planar 2-DOF arms on a vertical backplane, working a few cm above a
// white table, and a pan/tilt colour camera looking down on them (models/handeye/platform.xml
// documents frames, joint signs and ranges).

#include <memory>
#include <string>

#include "sim/mujoco_body.h"

namespace ontogeny::sim {

namespace handeye_names {
// Body interface names.
inline constexpr const char* kLeftArm = "left_arm";    // {left_shoulder, left_elbow}
inline constexpr const char* kRightArm = "right_arm";  // {right_shoulder, right_elbow}
inline constexpr const char* kEye = "eye";             // group {eye_pan, eye_tilt}
inline constexpr const char* kEyeCamera = "eye";       // camera
inline constexpr const char* kLeftTouch = "left_touch";
inline constexpr const char* kRightTouch = "right_touch";
// MJCF joints.
inline constexpr const char* kLeftShoulder = "left_shoulder";
inline constexpr const char* kLeftElbow = "left_elbow";
inline constexpr const char* kRightShoulder = "right_shoulder";
inline constexpr const char* kRightElbow = "right_elbow";
inline constexpr const char* kEyePan = "eye_pan";
inline constexpr const char* kEyeTilt = "eye_tilt";
// Ground truth for scoring (world access only).
inline constexpr const char* kLeftFingertipSite = "left_fingertip";
inline constexpr const char* kRightFingertipSite = "right_fingertip";
inline constexpr const char* kLeftProbeGeom = "left_probe";
inline constexpr const char* kRightProbeGeom = "right_probe";
inline constexpr const char* kLeftMarkerGeom = "left_marker";
inline constexpr const char* kRightMarkerGeom = "right_marker";
inline constexpr const char* kTableGeom = "table";
inline constexpr int kObjectCount = 3;
inline constexpr const char* kObjectBodies[kObjectCount] = {"object0", "object1", "object2"};
inline constexpr const char* kObjectGeoms[kObjectCount] = {"object0_geom", "object1_geom",
                                                           "object2_geom"};
}  // namespace handeye_names

// Morphology and camera of the platform. Lengths metres, angles degrees.
struct HandEyePlatformParams {
  double upper_arm_length = 0.25;
  double forearm_length = 0.25;
  double arm_separation = 0.5;  // distance between the two shoulders along x
  // Camera above the table top. 1.3 m puts the whole workspace of both arms in the image at rest
  // (paper 001 Sec. 4.1.1: "the camera's vision covers the entire workspace"); at 1.2 m the
  // fingertips of fully outstretched arms leave the image by a few pixels.
  double camera_height = 1.3;
  double camera_y = 0.2;    // camera mount's distance in front of the shoulders
  double camera_fovy = 50;  // vertical field of view
  double object_radius = 0.025;
  double eye_pan_range_deg = 35;   // pan limits are +-this
  double eye_tilt_range_deg = 20;  // tilt limits are +-this
  int image_width = 320;
  int image_height = 240;
  double control_period = 0.01;  // s, a multiple of the 0.002 s timestep

  // "" if every field is in range, else a message naming the first bad field and its range.
  std::string validate() const;
};

// Object height of the platform's cylinders (half-height 0.03 m), metres.
inline constexpr double kHandEyeObjectHeight = 0.06;
// Shoulder and probe height above the table, and the fingertip marker's height, metres.
inline constexpr double kHandEyeArmHeight = 0.04;
inline constexpr double kHandEyeMarkerHeight = 0.07;
// Radius of the fingertip touch probe (models/handeye/platform.xml, class "probe"), metres.
inline constexpr double kHandEyeProbeRadius = 0.012;

// Renders models/handeye/platform.xml (under models_dir()) with `params` and builds the body:
// joint groups left_arm, right_arm, eye; camera eye; touch sensors left_touch, right_touch;
// frames left_fingertip, right_fingertip (the fingertip sites).
// Params that fail validate() are a failed check (core::InternalError: callers validate user input
// first); throws ModelError if the model will not load.
std::unique_ptr<MujocoBody> make_handeye_platform(const HandEyePlatformParams& params = {});

}  // namespace ontogeny::sim
