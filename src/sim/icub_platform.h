#pragma once
// The iCub platform of paper 000: an iCub-like infant humanoid's upper body seated at a table,
// with a 3-DOF neck, eyes with common tilt, version and vergence, two eye cameras, two 7-DOF arms
// and two 9-DOF hands with touch on the fingertips and palms; four mocap toys (coloured,
// two-coloured, bright, edged) the experimenter places in view. models/icub/icub_platform.xml
// documents frames, joint signs, the public iCub facts it uses and the eye coupling.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "sim/mujoco_body.h"
#include "sim/object_file.h"

namespace ontogeny::sim {

namespace icub_names {
// Body joint groups.
inline constexpr const char* kNeck = "neck";           // {neck_pitch, neck_roll, neck_yaw}
inline constexpr const char* kEyes = "eyes";           // {eyes_tilt, eyes_version, eyes_vergence}
inline constexpr const char* kLeftArm = "left_arm";    // {l_shoulder_pitch .. l_wrist_yaw}
inline constexpr const char* kRightArm = "right_arm";  // {r_shoulder_pitch .. r_wrist_yaw}
inline constexpr const char* kLeftHand = "left_hand";  // {l_hand_finger .. l_pinky}
inline constexpr const char* kRightHand = "right_hand";
inline constexpr int kGroupCount = 6;
inline constexpr const char* kGroups[kGroupCount] = {kNeck,     kEyes,     kLeftArm,
                                                     kRightArm, kLeftHand, kRightHand};
// Cameras, one per eye, at the eye centres.
inline constexpr const char* kLeftCamera = "left_camera";
inline constexpr const char* kRightCamera = "right_camera";
// Eye joints (group "eyes", in order).
inline constexpr const char* kEyesTilt = "eyes_tilt";
inline constexpr const char* kEyesVersion = "eyes_version";
inline constexpr const char* kEyesVergence = "eyes_vergence";
// Touch sensors: per hand the five fingertips and the palm (Body::touch, newtons).
inline constexpr int kTouchSensorCount = 12;
inline constexpr const char* kTouchSensors[kTouchSensorCount] = {
    "left_thumb_tip",   "left_index_tip", "left_middle_tip",  "left_ring_tip",
    "left_little_tip",  "left_palm",      "right_thumb_tip",  "right_index_tip",
    "right_middle_tip", "right_ring_tip", "right_little_tip", "right_palm"};
// The left eye's centre, a Body frame (head kinematics): its +x is the camera's line of sight.
inline constexpr const char* kLeftEyeSite = "left_eye_centre";
// Ground truth for scoring and scripted actors (world access only).
inline constexpr const char* kRightEyeSite = "right_eye_centre";
inline constexpr const char* kLeftShoulderSite = "l_shoulder";
inline constexpr const char* kRightShoulderSite = "r_shoulder";
inline constexpr const char* kLeftWristSite = "l_wrist";
inline constexpr const char* kRightWristSite = "r_wrist";
inline constexpr const char* kLeftPalmSite = "l_palm_centre";  // centre of the palm face
inline constexpr const char* kRightPalmSite = "r_palm_centre";
inline constexpr const char* kLeftHandSite = "l_hand_centre";  // palm centre inside the hand
inline constexpr const char* kRightHandSite = "r_hand_centre";
// Where a held object's centre sits: 25 mm out from the palm face along its normal.
inline constexpr const char* kLeftGraspSite = "l_grasp_point";
inline constexpr const char* kRightGraspSite = "r_grasp_point";
// Object files join the platform parked here, out of every view, until an experimenter holds
// them out (WorldProbe::set_mocap_pose): object i of IcubPlatformParams::objects at
// parked_object_position(i).
inline constexpr double kParkedObjectX = -2.0;
// A fingertip's touch site has the sensor's name (e.g. "left_index_tip").
// Mocap toys (WorldProbe::set_mocap_position) and what they are.
inline constexpr int kToyCount = 4;
inline constexpr const char* kToyBodies[kToyCount] = {"toy_0", "toy_1", "toy_2", "toy_3"};
// toy_0: red ball, radius 0.025 m. toy_1: cube 0.04 m, yellow bottom half, blue top half.
// toy_2: bright white (emissive) cylinder, radius 0.02 m, 0.04 m tall. toy_3: black cube 0.05 m
// with two white bands on each side face, stopping 7 mm short of its vertical edges (strong edges
// inside, a black outline against any background).
inline constexpr const char* kTable = "table";  // geom; its top at kIcubTableTop
}  // namespace icub_names

// One Body joint: its group, its range (the iCub's, degrees; see models/icub/icub_platform.xml
// for sources and the few simplified hand joints) and the angle reset() starts it at and a locked
// joint is held at. The home pose: head bent down 30 deg to look at the table, eyes straight,
// arms forward with the elbows bent so the hands hover over the table's near edge, hands open.
struct IcubJoint {
  const char* joint;
  const char* group;
  double lower_deg;
  double upper_deg;
  double home_deg;
};
// In group order (icub_names::kGroups), each group's joints in the iCub's own order.
inline constexpr IcubJoint kIcubJoints[] = {
    // neck [K]
    {"neck_pitch", "neck", -40.0, 30.0, -30.0},
    {"neck_roll", "neck", -70.0, 60.0, 0.0},
    {"neck_yaw", "neck", -55.0, 55.0, 0.0},
    // eyes [K]; the eyes start at zero (the yaw copies are relative to the model's zero)
    {"eyes_tilt", "eyes", -35.0, 15.0, 0.0},
    {"eyes_version", "eyes", -50.0, 50.0, 0.0},
    {"eyes_vergence", "eyes", 0.0, 90.0, 0.0},
    // arms [K]
    {"l_shoulder_pitch", "left_arm", -95.5, 5.0, -30.0},
    {"l_shoulder_roll", "left_arm", 0.0, 160.8, 15.0},
    {"l_shoulder_yaw", "left_arm", -37.0, 100.0, 0.0},
    {"l_elbow", "left_arm", 5.5, 106.0, 60.0},
    {"l_wrist_prosup", "left_arm", -50.0, 50.0, 0.0},
    {"l_wrist_pitch", "left_arm", -65.0, 10.0, 0.0},
    {"l_wrist_yaw", "left_arm", -25.0, 25.0, 0.0},
    {"r_shoulder_pitch", "right_arm", -95.5, 5.0, -30.0},
    {"r_shoulder_roll", "right_arm", 0.0, 160.8, 15.0},
    {"r_shoulder_yaw", "right_arm", -37.0, 100.0, 0.0},
    {"r_elbow", "right_arm", 5.5, 106.0, 60.0},
    {"r_wrist_prosup", "right_arm", -50.0, 50.0, 0.0},
    {"r_wrist_pitch", "right_arm", -65.0, 10.0, 0.0},
    {"r_wrist_yaw", "right_arm", -25.0, 25.0, 0.0},
    // hands [H]; distal joints and pinky are the model's hinge, a half / a third of the motor's
    {"l_hand_finger", "left_hand", 0.0, 60.0, 0.0},
    {"l_thumb_oppose", "left_hand", 10.0, 90.0, 10.0},
    {"l_thumb_proximal", "left_hand", 0.0, 90.0, 0.0},
    {"l_thumb_distal", "left_hand", 0.0, 90.0, 0.0},
    {"l_index_proximal", "left_hand", 0.0, 90.0, 0.0},
    {"l_index_distal", "left_hand", 0.0, 90.0, 0.0},
    {"l_middle_proximal", "left_hand", 0.0, 90.0, 0.0},
    {"l_middle_distal", "left_hand", 0.0, 90.0, 0.0},
    {"l_pinky", "left_hand", 0.0, 90.0, 0.0},
    {"r_hand_finger", "right_hand", 0.0, 60.0, 0.0},
    {"r_thumb_oppose", "right_hand", 10.0, 90.0, 10.0},
    {"r_thumb_proximal", "right_hand", 0.0, 90.0, 0.0},
    {"r_thumb_distal", "right_hand", 0.0, 90.0, 0.0},
    {"r_index_proximal", "right_hand", 0.0, 90.0, 0.0},
    {"r_index_distal", "right_hand", 0.0, 90.0, 0.0},
    {"r_middle_proximal", "right_hand", 0.0, 90.0, 0.0},
    {"r_middle_distal", "right_hand", 0.0, 90.0, 0.0},
    {"r_pinky", "right_hand", 0.0, 90.0, 0.0},
};

// iCub dimensions [K], metres, before arm_link_scale. Frames as in the model: world z up, the
// robot faces +x, its left is +y.
inline constexpr double kIcubWaistHeight = 0.6;        // the torso frame above the floor
inline constexpr double kIcubTableTop = 0.55;          // table top above the floor
inline constexpr double kIcubNeckHeight = 0.1933;      // base of the neck above the waist
inline constexpr double kIcubEyeForward = 0.054;       // eye centres ahead of the neck axes
inline constexpr double kIcubEyeUp = 0.0825;           // eye centres above the neck axes
inline constexpr double kIcubEyeBaseline = 0.068;      // between the eye centres
inline constexpr double kIcubShoulderHeight = 0.1433;  // shoulders above the waist
inline constexpr double kIcubShoulderOffset = 0.108;   // shoulders either side of the midline
inline constexpr double kIcubUpperArmLength = 0.15228;
inline constexpr double kIcubForearmLength = 0.1373;
inline constexpr double kIcubCameraFovyDeg = 50.0;  // [C]: fy ~ 257 px at 240 rows

// Morphology and cameras of the platform. Config keys, as experiments expose them:
// robot.upper_arm_length, robot.forearm_length, robot.arm_link_scale, robot.locked_joints,
// robot.image_width, robot.image_height, robot.camera_fovy, robot.timestep, robot.contacts.
struct IcubPlatformParams {
  // The arms' link lengths, metres (both arms; the iCub's by default), and a scale on both (not
  // the hand), so the shoulder -> wrist distance scales by exactly this at the same joint angles.
  double upper_arm_length = kIcubUpperArmLength;
  double forearm_length = kIcubForearmLength;
  double arm_link_scale = 1.0;
  // Joints held at their home angle by their servo and left out of their group: the learner
  // cannot see or move them (LCAS constraints). Names as in kIcubJoints (e.g. "l_elbow").
  std::vector<std::string> locked_joints;
  int image_width = 320;  // both eye cameras, pixels (the iCub grabbers' 320x240)
  int image_height = 240;
  double camera_fovy = kIcubCameraFovyDeg;  // vertical field of view, degrees
  double control_period = 0.01;             // s, a multiple of the timestep
  // Physics step, s. 2 ms holds contact-rich grasps; the servos alone (head, eyes, free arms)
  // follow a 0.5 ms reference within 0.05-0.15 deg at 2 ms and 0.15-0.42 deg at 5 ms mid-move,
  // and settle to the same angle (sim/tests/icub_platform_test.cc, docs/performance.md).
  double timestep = 0.002;
  // Collision detection. Off only in a world where nothing touches (saccades: hanging arms, mocap
  // toys), where it changes nothing and costs a third of each step: the table's box is tested
  // against every finger under it at every step.
  bool contacts = true;
  // The hands' look: "plain" (the skin-grey hand) or "bright" (spec 4.1: a white, emissive cover,
  // visual only, over the back of each hand and its thumb-side edge, as the real iCub's white
  // plastic covers; what a brightness detector catches).
  std::string hand_cover = "plain";
  // Object files (sim/object_file.h) spliced in as mocap bodies named like their files, parked
  // at x = kParkedObjectX a metre apart in y: things an experimenter holds (paper 000's toys).
  std::vector<ObjectModel> objects;

  // "" if every field is in range, else a message naming the first bad field and its range; an
  // unknown or repeated name in locked_joints is a problem too (its message lists the joints).
  std::string validate() const;
};

// Where object i of IcubPlatformParams::objects is parked: behind the robot, a metre apart.
inline Eigen::Vector3d parked_object_position(int i) {
  return {icub_names::kParkedObjectX, static_cast<double>(i), 0.5};
}

// Renders models/icub/icub_platform.xml (under models_dir()) with `params` and builds the body:
// the six joint groups of icub_names::kGroups with the joints of kIcubJoints in that order, each
// minus the locked joints (a group left empty is left out); cameras left_camera and right_camera
// at image_width x image_height; the twelve touch sensors of icub_names::kTouchSensors; frames
// l_palm_centre and r_palm_centre (kLeftPalmSite, kRightPalmSite), and left_eye_centre
// (kLeftEyeSite; its +x is the left camera's line of sight).
// Params that fail validate() are a failed check (core::InternalError: callers validate user input
// first); throws ModelError if the model will not load.
std::unique_ptr<MujocoBody> make_icub_platform(const IcubPlatformParams& params = {});

// Puts both arms hanging at the sides (shoulder roll 10 deg, elbow at its lower limit), the hands
// below the table top and behind its near edge, and lets the servos settle there. Teleported, not
// moved: from the home pose the hands are over the table, and a move down rests them on its edge.
// For experiments that keep the arms out of the way (saccades).
void hang_icub_arms(MujocoBody& body);

}  // namespace ontogeny::sim
