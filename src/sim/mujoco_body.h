#pragma once
// MuJoCo implementation of body::Body, plus the world access that scripted actors and scoring
// need (never handed to learners). Does not expose MuJoCo: the engine lives behind a pimpl.
//
// Units: radians, metres, seconds, newtons. Positions named p_W are in the MuJoCo world frame
// (for the hand-eye platform: z up, table top at z = 0).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "body/body.h"
#include "sim/errors.h"

namespace ontogeny::sim {

// A Body joint group: its name and the MJCF joints in it, in order. Every joint must be a hinge
// or slide joint driven by a <position> actuator.
struct JointGroupSpec {
  std::string name;
  std::vector<std::string> joints;
};

// An MJCF camera and the image size it delivers, pixels.
struct CameraSpec {
  std::string name;
  int width = 320;
  int height = 240;
};

// A Body force/torque sensor: an MJCF <force> and a <torque> sensor on the same site.
struct ForceTorqueSpec {
  std::string name;
  std::string force_sensor;
  std::string torque_sensor;
};

// What of the MJCF model the Body exposes.
struct BodySpec {
  std::vector<JointGroupSpec> groups;
  std::vector<CameraSpec> cameras;
  std::vector<std::string> touch_sensors;  // MJCF <touch> sensor names
  std::vector<ForceTorqueSpec> force_torque_sensors;
  double control_period = 0.01;  // s; a multiple of the model's timestep
};

class MujocoBody final : public body::Body {
 public:
  // Compiles `mjcf` (MJCF text; it may not reference other files) and checks it against `spec`.
  // Throws ModelError with MuJoCo's message, or naming the group joint / camera / sensor the
  // model lacks (listing what it has), or a joint without a position actuator.
  static std::unique_ptr<MujocoBody> from_xml(const std::string& mjcf, const BodySpec& spec);
  ~MujocoBody() override;
  MujocoBody(const MujocoBody&) = delete;
  MujocoBody& operator=(const MujocoBody&) = delete;

  // --- body::Body -------------------------------------------------------------------------------
  std::vector<std::string> joint_group_names() const override;
  const body::JointGroupInfo& joint_group(std::string_view group) const override;
  Eigen::VectorXd joint_positions(std::string_view group) const override;
  Eigen::VectorXd joint_velocities(std::string_view group) const override;
  // Sets the servo set-points (clamped to the joint limits) and cancels velocity commands.
  // Throws std::invalid_argument on a wrong size or a non-finite value.
  void command_positions(std::string_view group, const Eigen::VectorXd& q) override;
  // The set-point moves from where it is at `qdot` rad/s during advance(), and stops at limits.
  void command_velocities(std::string_view group, const Eigen::VectorXd& qdot) override;

  std::vector<std::string> camera_names() const override;
  // fy = (h/2) / tan(fovy/2), fx = fy, cx = w/2, cy = h/2. Pixel coordinates are continuous with
  // the top-left corner of the image at (0,0): the centre of pixel (i, j) is (i + 0.5, j + 0.5).
  body::CameraIntrinsics camera_intrinsics(std::string_view camera) const override;
  // Offscreen render (OSMesa, or EGL with ONTOGENY_GL=egl); no shadows, reflections, skybox,
  // fog or haze. The GL context is made on the first capture.
  body::ImageRGB capture_rgb(std::string_view camera) override;
  // Metric depth along the optical axis; 0 where nothing was hit (beyond the far plane).
  body::DepthImage capture_depth(std::string_view camera) override;

  std::vector<std::string> touch_sensor_names() const override;
  double touch(std::string_view sensor) const override;

  std::vector<std::string> force_torque_sensor_names() const override;
  // MuJoCo's interaction force and torque between the site's body and its parent, in the site
  // frame; R_BS is the site's orientation in the world frame. Throws UnknownNameError.
  body::ForceTorqueReading force_torque(std::string_view sensor) const override;

  double time() const override;
  // Steps round(seconds / timestep()) times. Throws body::PhysicsError (with the time and step)
  // on NaN/Inf in qpos/qvel/qacc, a MuJoCo warning, or a joint speed above 1e3; after that the
  // state is meaningless until reset(). Throws std::invalid_argument on negative/non-finite input.
  void advance(double seconds) override;
  double control_period() const override;

  // --- world access (scripted actors, scoring; not part of Body) --------------------------------
  // Back to the model's initial state (mj_resetData + mj_forward), set-points at the initial
  // joint positions, velocity commands cleared, mocap bodies at their MJCF positions.
  // Deterministic: the same commands after reset() give bit-identical results.
  void reset();
  // Moves a mocap body (its MJCF <body mocap="true">) to p_W; kinematics are updated at once.
  void set_mocap_position(std::string_view body_name, const Eigen::Vector3d& p_W);
  Eigen::Vector3d site_position(std::string_view site_name) const;
  Eigen::Vector3d body_position(std::string_view body_name) const;
  // A geom's centre, world frame (ground truth for scripted actors and scoring).
  Eigen::Vector3d geom_position(std::string_view geom_name) const;
  // The name of the first geom the ray from p_W along dir_W hits ("" for an unnamed geom), or
  // nullopt if it hits nothing (MuJoCo's mj_ray over every geom group; site and camera geometry
  // are not geoms). For scoring: which geom a range pixel sees.
  std::optional<std::string> ray_geom(const Eigen::Vector3d& p_W,
                                      const Eigen::Vector3d& dir_W) const;
  // True if the current contact list holds a contact between the two named geoms.
  bool in_contact(std::string_view geom_a, std::string_view geom_b) const;
  // One contact of the current contact list: the two geoms (names, "" for an unnamed geom), their
  // bodies, the contact point p_W and the normal force, newtons (>= 0).
  struct Contact {
    std::string geom1, geom2;
    std::string body1, body2;
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
    double normal_force = 0.0;
  };
  std::vector<Contact> contacts() const;
  // A site's orientation: its axes as the columns of R_WS.
  Eigen::Matrix3d site_rotation(std::string_view site_name) const;
  // The site's Jacobian with respect to the joints of `group`, in the world frame: rows 0-2
  // d p_W / d q, rows 3-5 the angular velocity per joint rate. 6 x group size.
  Eigen::MatrixXd site_jacobian(std::string_view site_name, std::string_view group) const;
  // Teleports the joints of `group` to q (clamped to the limits) with zero velocity, sets their
  // servo set-points there, and updates kinematics at once (mj_forward). For scripted setup (a
  // scan posture, a test), not for control. Throws std::invalid_argument on a wrong size.
  void set_joint_positions(std::string_view group, const Eigen::VectorXd& q);
  // The pose of a body with a free joint (an object): position and orientation in the world.
  // Throws std::invalid_argument if the body has no free joint as its first joint.
  Eigen::Isometry3d free_body_pose(std::string_view body_name) const;
  // Moves a free body to X_WB with zero velocity; kinematics, contacts and sensors are updated.
  void set_free_body_pose(std::string_view body_name, const Eigen::Isometry3d& X_WB);
  // The total mass of a body and its descendants, kg, and their centre of mass, world frame.
  double subtree_mass(std::string_view body_name) const;
  Eigen::Vector3d subtree_com(std::string_view body_name) const;
  // An external wrench that persists across steps until replaced or cleared, under `label` (one
  // wrench per label; e.g. "cable", "caregiver"). Before every physics step the force f_W (N,
  // world frame) acts at the body-fixed point p_B (m, body frame) and the moment m_W (N m, world
  // frame) is added; all labels on a body sum (MuJoCo's xfrc_applied). reset() keeps them.
  void set_body_wrench(std::string_view label, std::string_view body_name,
                       const Eigen::Vector3d& f_W, const Eigen::Vector3d& m_W,
                       const Eigen::Vector3d& p_B = Eigen::Vector3d::Zero());
  void clear_body_wrench(std::string_view label);
  // One render that yields both the RGB image and the metric depth of capture_depth().
  void capture_rgb_depth(std::string_view camera, body::ImageRGB* rgb, body::DepthImage* depth);
  // Where p_W appears in capture_rgb(camera), pixels (top-left origin, y down, convention as in
  // camera_intrinsics); nullopt if p_W is not in front of the camera. May lie outside the image.
  std::optional<Eigen::Vector2d> project_to_pixels(std::string_view camera,
                                                   const Eigen::Vector3d& p_W) const;
  // Physics steps taken since construction (not reset by reset()).
  std::uint64_t physics_steps() const;
  // The MuJoCo timestep, s.
  double timestep() const;
  // Names in the model, for messages and tools.
  std::vector<std::string> model_joint_names() const;

 private:
  struct Impl;
  explicit MujocoBody(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace ontogeny::sim
