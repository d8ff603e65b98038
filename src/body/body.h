#pragma once
// The Body interface: everything a learner may know about, and do with, its robot.
//
// Learners see only this. A MuJoCo robot (sim/) implements it, and so could a real robot: nothing
// here speaks of physics engines or simulation models. What the body reports of its own geometry
// (force/torque sensor orientations, frame poses and Jacobians) is what a real robot knows from its
// encoders and its own kinematic model, never ground truth about the world around it. Angles are
// radians, lengths metres, forces newtons, time seconds.
//
// Frames. B is the body's base frame: fixed to the part of the robot that no joint group moves (a
// torso, a table mount); each implementation says where it lies. Every pose, orientation and
// Jacobian the body reports is in B, and frame-aware names say so: X_BF is the pose of frame F in
// B, R_BS the orientation of a sensor frame S in B (its axes as columns), p_BF the position of F's
// origin in B.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "body/image.h"

namespace ontogeny::body {

// A named set of joints that move together (an arm, the eyes). Limits are per joint, radians.
struct JointGroupInfo {
  std::string name;
  std::vector<std::string> joints;
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
  int size() const { return static_cast<int>(joints.size()); }
};

// Thrown when the body can no longer be trusted: a simulator that produced NaN or blew up, a
// robot that reported a hardware fault. Never silently continued.
class PhysicsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown for a name (group, camera, sensor, frame) the body does not have; the message lists the
// names that exist.
class UnknownNameError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// A six-axis force/torque reading: what the sensor reports, in its own frame S, and S's
// orientation in the base frame B as forward kinematics gives it (a real arm knows it from its
// encoders). Paper 003's wrist sensor between arm and hand. Sign: the force and moment that the
// sensor's base side (the arm) exerts on its far side (the hand); so a hand at rest reads the
// support of its own weight, and a push on a hand held still reads as its opposite.
struct ForceTorqueReading {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();     // N, sensor frame S
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();    // N m, sensor frame S, about S's origin
  Eigen::Matrix3d R_BS = Eigen::Matrix3d::Identity();  // S's axes as columns in B
};

class Body {
 public:
  virtual ~Body() = default;

  // --- joints -----------------------------------------------------------------------------------
  virtual std::vector<std::string> joint_group_names() const = 0;
  virtual const JointGroupInfo& joint_group(std::string_view group) const = 0;
  // Encoder reads.
  virtual Eigen::VectorXd joint_positions(std::string_view group) const = 0;
  virtual Eigen::VectorXd joint_velocities(std::string_view group) const = 0;
  // Position set-points, clamped to the limits. Held until the next command.
  virtual void command_positions(std::string_view group, const Eigen::VectorXd& q) = 0;
  // Velocity commands, rad/s; the set-point moves at this rate until the next command and stops
  // at the limits.
  virtual void command_velocities(std::string_view group, const Eigen::VectorXd& qdot) = 0;

  // --- cameras ----------------------------------------------------------------------------------
  virtual std::vector<std::string> camera_names() const = 0;
  virtual CameraIntrinsics camera_intrinsics(std::string_view camera) const = 0;
  // The current view. An empty image means the camera delivered no frame (a real camera can
  // drop frames); callers treat that as an expected outcome.
  virtual ImageRGB capture_rgb(std::string_view camera) = 0;
  virtual DepthImage capture_depth(std::string_view camera) = 0;

  // --- touch ------------------------------------------------------------------------------------
  virtual std::vector<std::string> touch_sensor_names() const = 0;
  // Normal contact force on the sensor, newtons; 0 when nothing touches it.
  virtual double touch(std::string_view sensor) const = 0;

  // --- force/torque ---------------------------------------------------------------------------
  // Bodies without force/torque sensors need not override these.
  virtual std::vector<std::string> force_torque_sensor_names() const { return {}; }
  // Throws UnknownNameError for a sensor the body lacks.
  virtual ForceTorqueReading force_torque(std::string_view sensor) const {
    throw UnknownNameError("no force/torque sensor '" + std::string(sensor) +
                           "'; this body has none");
  }

  // --- kinematics -------------------------------------------------------------------------------
  // Named frames rigidly attached to the body's links (a palm, a wrist sensor), evaluated by the
  // body's own kinematic model at its current encoder readings. Bodies without a kinematic model
  // need not override these.
  virtual std::vector<std::string> frame_names() const { return {}; }
  // X_BF: the pose of frame F in the base frame B; translation p_BF in metres, rotation R_BF with
  // F's axes as columns. Throws UnknownNameError for a frame the body lacks (the message lists the
  // frames it has).
  virtual Eigen::Isometry3d frame_pose(std::string_view frame) const {
    throw UnknownNameError("no frame '" + std::string(frame) + "'; this body has none");
  }
  // The geometric Jacobian of frame F with respect to the joints of `group`, in B: 6 x group size,
  // column j for joint j of the group in joint_group(group).joints order; rows 0-2 the velocity of
  // F's origin, d p_BF / d q_j (m per rad, or per m for a slide joint), rows 3-5 F's angular
  // velocity in B per unit joint rate (rad per rad, 0 for a slide joint). The other joints are
  // held; a joint that does not move F has a zero column. Throws UnknownNameError for an unknown
  // frame or group (the message lists what exists).
  virtual Eigen::MatrixXd frame_jacobian(std::string_view frame, std::string_view /*group*/) const {
    throw UnknownNameError("no frame '" + std::string(frame) + "'; this body has none");
  }

  // --- time -------------------------------------------------------------------------------------
  // Seconds of body time since the last reset.
  virtual double time() const = 0;
  // Let `seconds` of body time pass with the current commands. Throws PhysicsError.
  virtual void advance(double seconds) = 0;
  // The control period: the smallest step advance() honours exactly.
  virtual double control_period() const = 0;
};

}  // namespace ontogeny::body
