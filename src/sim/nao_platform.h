#pragma once
// The NAO platform of paper 002 (Sec. III-A): a NAO-like humanoid sitting on a low seat, with a
// 2-DOF head carrying the top camera and a 5-DOF right arm with a green arm-tip marker; in front
// of it an orange-red cup, a grey occluder and a blue marker on a stick that a scripted person
// moves (sim/scripted_person.h). models/nao/nao_platform.xml documents frames, joint signs and
// ranges (NAO's own conventions) and the servo design.

#include <memory>
#include <string>
#include <vector>

#include "sim/mujoco_body.h"

namespace ontogeny::sim {

namespace nao_names {
// Body interface names.
inline constexpr const char* kHead = "head";             // group {HeadYaw, HeadPitch}
inline constexpr const char* kRightArm = "right_arm";    // group {RShoulderPitch .. RWristYaw}
inline constexpr const char* kTopCamera = "top_camera";  // camera
// MJCF joints, in group order.
inline constexpr const char* kHeadYaw = "HeadYaw";
inline constexpr const char* kHeadPitch = "HeadPitch";
inline constexpr const char* kRShoulderPitch = "RShoulderPitch";
inline constexpr const char* kRShoulderRoll = "RShoulderRoll";
inline constexpr const char* kRElbowYaw = "RElbowYaw";
inline constexpr const char* kRElbowRoll = "RElbowRoll";
inline constexpr const char* kRWristYaw = "RWristYaw";
inline constexpr int kHeadJointCount = 2;
inline constexpr const char* kHeadJoints[kHeadJointCount] = {kHeadYaw, kHeadPitch};
inline constexpr int kArmJointCount = 5;
inline constexpr const char* kArmJoints[kArmJointCount] = {kRShoulderPitch, kRShoulderRoll,
                                                           kRElbowYaw, kRElbowRoll, kRWristYaw};
// Ground truth for scoring and scripted actors (world access only).
inline constexpr const char* kArmTipSite = "arm_tip";       // centre of the green marker
inline constexpr const char* kShoulderSite = "r_shoulder";  // RShoulderPitch/Roll axes' meeting
inline constexpr const char* kWristSite = "r_wrist";        // RWristYaw's origin
inline constexpr const char* kTopCameraSite = "top_camera_lens";  // camera position
inline constexpr const char* kArmTipGeom = "arm_tip_marker";
// Mocap bodies (sim::WorldProbe::set_mocap_position) and their geoms.
inline constexpr const char* kCupBody = "cup";
inline constexpr const char* kOccluderBody = "occluder";
inline constexpr const char* kPersonMarkerBody = "person_marker";  // blue marker on a stick
inline constexpr const char* kCupGeom = "cup_geom";
inline constexpr const char* kOccluderGeom = "occluder_geom";
inline constexpr const char* kPersonMarkerGeom = "person_marker_geom";
inline constexpr const char* kPersonMarkerStickGeom = "person_marker_stick";
}  // namespace nao_names

// The joint angles the model starts in (reset()) and a locked joint is held at, degrees. The head
// looks down and to the right, at the arm's workspace ("the head was in a resting position facing
// the arm", Sec. III-C); the arm is held bent in front of the camera, its tip in view, every joint
// at least 10 deg from its limits. Chosen here; the paper gives no numbers.
struct NaoJointHome {
  const char* joint;
  double home_deg;
};
inline constexpr NaoJointHome kNaoHomeDeg[] = {
    {nao_names::kHeadYaw, -15.0},       {nao_names::kHeadPitch, 20.0},
    {nao_names::kRShoulderPitch, 10.0}, {nao_names::kRShoulderRoll, -5.0},
    {nao_names::kRElbowYaw, 60.0},      {nao_names::kRElbowRoll, 30.0},
    {nao_names::kRWristYaw, 0.0},
};

// NAO V5 link lengths (public documentation), metres, before arm_link_scale.
inline constexpr double kNaoUpperArmLength = 0.105;     // shoulder -> elbow along x
inline constexpr double kNaoElbowOffsetY = -0.015;      // shoulder -> elbow along y (right arm)
inline constexpr double kNaoForearmLength = 0.05595;    // elbow -> wrist
inline constexpr double kNaoHandLength = 0.05775;       // wrist -> fingers
inline constexpr double kNaoArmTipOffset = 0.03;        // wrist -> green marker (site arm_tip)
inline constexpr double kNaoArmTipMarkerRadius = 0.02;  // green marker, metres
inline constexpr double kNaoPersonMarkerRadius = 0.02;  // blue marker, metres
inline constexpr double kNaoCupRadius = 0.035;          // cup cylinder: radius, half height
inline constexpr double kNaoCupHalfHeight = 0.045;
// Occluder box half sizes along world x, y, z, metres.
inline constexpr double kNaoOccluderHalfSize[3] = {0.02, 0.05, 0.06};

// Morphology (robot.arm_link_scale, robot.locked_joints) and camera of the platform.
struct NaoPlatformParams {
  // Scales every arm link vector (shoulder -> elbow -> wrist -> marker -> fingers), so the
  // shoulder -> arm-tip distance scales by exactly this at the same joint angles.
  double arm_link_scale = 1.0;
  // Joints held at their home angle by their servo and left out of their group: the learner
  // cannot see or move them. Names as in nao_names (e.g. "RElbowYaw").
  std::vector<std::string> locked_joints;
  // false paints the green arm-tip marker over in the robot's white: the arm's feature is never
  // seen (the fault case of a marker that stays hidden).
  bool arm_tip_marker_visible = true;
  int image_width = 320;  // top_camera image, pixels (NAO top camera at 320x240)
  int image_height = 240;
  double control_period = 0.01;  // s, a multiple of the 0.002 s timestep

  // "" if every field is in range, else a message naming the first bad field and its range.
  // An unknown or repeated name in locked_joints is a problem here too; its message lists the
  // joints that exist.
  std::string validate() const;
};

// Renders models/nao/nao_platform.xml (under models_dir()) with `params` and builds the body:
// joint groups head {HeadYaw, HeadPitch} and right_arm {RShoulderPitch, RShoulderRoll, RElbowYaw,
// RElbowRoll, RWristYaw}, each minus the locked joints (a group left empty is left out); camera
// top_camera; no touch sensors; frame arm_tip (kArmTipSite). Params that fail validate() are a
// failed check (core::InternalError: callers validate user input first); throws ModelError if the
// model will not load.
std::unique_ptr<MujocoBody> make_nao_platform(const NaoPlatformParams& params = {});

}  // namespace ontogeny::sim
