#pragma once
// Forward kinematics of one iCub arm (paper 000: "K utilises the kinematics of the iCub to convert
// the joint coordinates from motor space into Cartesian coordinates"; the real robot has it as
// software, iKin, so a learner may use it). ../shared/specs/paper000-rest.md §4.3.
//
// The chain, in the torso frame (origin at the waist, x forward, y left, z up; metres): the
// shoulder at (0, +-shoulder_offset, shoulder_height); shoulder pitch about +y, shoulder roll
// about +x (left) or -x (right), shoulder yaw about +z (left) or -z (right), the upper arm down
// its -z, the elbow about -y, the forearm down, wrist pronosupination about +-z, wrist pitch
// about +-x, wrist yaw about +y, and the hand centre hand_offset further down. At zero angles
// the arm hangs straight down (models/icub/icub_platform.xml documents the signs). The hand
// point is the hand centre (l_hand_centre / r_hand_centre in the model).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ontogeny::learning::reaching {

struct ArmGeometry {
  bool left = true;
  double shoulder_offset = 0.108;   // m either side of the midline
  double shoulder_height = 0.1433;  // m above the waist
  double upper_arm = 0.15228;       // m (the iCub's; scaled by the platform's arm_link_scale)
  double forearm = 0.1373;          // m
  double hand_offset = 0.03;        // m from the wrist to the hand centre
  double hand_length = 0.11;        // m from the wrist to the middle fingertip, fingers straight
};

// What of its hand a look fixates.
struct FixatedHandPoint {
  Eigen::Vector3d point;  // on the hand's axis, torso frame
  double miss_m = 0.0;    // how far the line of sight passes from it
};

class ArmKinematics {
 public:
  explicit ArmKinematics(ArmGeometry geometry) : g_(geometry) {}

  // The hand point for the arm's 7 joints (shoulder pitch, roll, yaw, elbow, wrist prosup, pitch,
  // yaw; radians). A vector of another size is a failed check (core::InternalError).
  Eigen::Vector3d hand_point(const Eigen::VectorXd& q) const;
  // The same from the 4 reach joints, the wrist at `wrist` (3 angles, radians).
  Eigen::Vector3d hand_point(const Eigen::Vector4d& reach, const Eigen::Vector3d& wrist) const;
  // The wrist's frame (the hand runs down its -z) for the arm's 7 joints.
  Eigen::Isometry3d wrist_frame(const Eigen::VectorXd& q) const;
  // The point of the hand's axis (wrist to hand_length along it) nearest the line of sight from
  // `eye` along `sight` (torso frame): which part of its hand the robot fixates, from its arm's
  // and its head's kinematics; a large miss says the look was not on the hand.
  FixatedHandPoint fixated_hand_point(const Eigen::VectorXd& q, const Eigen::Vector3d& eye,
                                      const Eigen::Vector3d& sight) const;

  const ArmGeometry& geometry() const { return g_; }

 private:
  ArmGeometry g_;
};

}  // namespace ontogeny::learning::reaching
