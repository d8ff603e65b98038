#pragma once
// MuJoCo implementation of body::Body, plus a few simulator controls (reset, the physics step) and
// the world access that scripted actors and scoring need, world() (sim/world_probe.h; never handed
// to learners). Does not expose MuJoCo: the engine lives behind a pimpl.
//
// Units: radians, metres, seconds, newtons. Positions named p_W are in the MuJoCo world frame W
// (for the hand-eye platform: z up, table top at z = 0).
//
// The base frame. body::Body reports its poses, orientations and Jacobians in the body's base
// frame B; a MujocoBody's B is the MuJoCo world frame W (X_WB = identity). Every platform in this
// repository fixes the robot's base to the world (no free joint above its joint groups), so B
// stays put and the robot's own kinematics (frame_pose, frame_jacobian, force_torque's R_BS) are
// MuJoCo's world-frame quantities copied unchanged: what the robot knows of itself and what the
// world probe reports agree bit for bit. A robot whose base moves in the world would need its base
// named in BodySpec; that is not supported.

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
#include "sim/world_probe.h"

struct mjModel_;
struct mjData_;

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
// A slow zero drift may be added to its reading: drift per second times the body's time, in the
// sensor's frame (a strain-gauge sensor's zero wanders as it warms).
struct ForceTorqueSpec {
  std::string name;
  std::string force_sensor;
  std::string torque_sensor;
  Eigen::Vector3d force_drift_per_s = Eigen::Vector3d::Zero();   // N/s
  Eigen::Vector3d torque_drift_per_s = Eigen::Vector3d::Zero();  // N m/s
};

// What of the MJCF model the Body exposes.
struct BodySpec {
  std::vector<JointGroupSpec> groups;
  std::vector<CameraSpec> cameras;
  std::vector<std::string> touch_sensors;  // MJCF <touch> sensor names
  std::vector<ForceTorqueSpec> force_torque_sensors;
  // MJCF sites that are Body frames (frame_pose, frame_jacobian), under the site's name: the
  // points of its links whose pose the robot knows from its own kinematics.
  std::vector<std::string> frames;
  double control_period = 0.01;  // s; a multiple of the model's timestep
};

class MujocoBody;

// Watches a body's control periods: the video recorder and the viewer (sim/body_watch.h).
class ControlObserver {
 public:
  virtual ~ControlObserver() = default;
  // Called after each whole control period that advance() simulates (every control_period() of
  // steps since construction), once the step's checks have passed. It may render the body
  // (sim/scene_view.h) but must not change its state, so that a watched run is the same run; it
  // may throw to end the run (the viewer's quit).
  virtual void after_control_period(MujocoBody& body) = 0;
};

class MujocoBody final : public body::Body {
 public:
  // Compiles `mjcf` (MJCF text; it may not reference other files) and checks it against `spec`.
  // Throws ModelError with MuJoCo's message, or naming the group joint / camera / sensor / frame
  // site the model lacks (listing what it has), or a joint without a position actuator.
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
  // A wrong size or a non-finite value is a failed check (core::InternalError).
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
  // MuJoCo's interaction force and torque between the site's body and its parent (the parent's on
  // the site's body, body::ForceTorqueReading's sign), in the site frame S; R_BS is the site's
  // orientation in B (= W). Throws UnknownNameError.
  body::ForceTorqueReading force_torque(std::string_view sensor) const override;

  // The frames are the spec's sites: X_BF is the site's pose (MuJoCo's site_xpos, site_xmat) and
  // the Jacobian MuJoCo's mj_jacSite, both in B (= W), as of the last step or probe change.
  // Throws UnknownNameError for a frame not in the spec or an unknown group.
  std::vector<std::string> frame_names() const override;
  Eigen::Isometry3d frame_pose(std::string_view frame) const override;
  Eigen::MatrixXd frame_jacobian(std::string_view frame, std::string_view group) const override;

  double time() const override;
  // Steps round(seconds / timestep()) times. Throws body::PhysicsError (with the time and step)
  // on NaN/Inf in qpos/qvel/qacc, a MuJoCo warning, or a joint speed above 1e3; after that the
  // state is meaningless until reset(). Negative or non-finite seconds are a failed check
  // (core::InternalError).
  void advance(double seconds) override;
  double control_period() const override;

  // --- simulator controls (not part of Body) ---------------------------------------------------
  // Back to the model's initial state (mj_resetData + mj_forward), set-points at the initial
  // joint positions, velocity commands cleared, mocap bodies at their MJCF positions; the world
  // probe's persistent wrenches stay. Deterministic: the same commands after reset() give
  // bit-identical results.
  void reset();
  // One render that yields both the RGB image and the metric depth of capture_depth().
  void capture_rgb_depth(std::string_view camera, body::ImageRGB* rgb, body::DepthImage* depth);
  // Physics steps taken since construction (not reset by reset()).
  std::uint64_t physics_steps() const;
  // The MuJoCo timestep, s.
  double timestep() const;
  // Adds an observer of this body's control periods, owned by the body from now on.
  void add_observer(std::unique_ptr<ControlObserver> observer);

  // --- the world around the robot ---------------------------------------------------------------
  // Ground truth and the scripted actors' hands (sim/world_probe.h); never for learners. Owned by
  // this body and sharing its state.
  WorldProbe& world() { return world_; }
  const WorldProbe& world() const { return world_; }

 private:
  friend class WorldProbe;
  friend class SceneView;
  // The engine's model and state, for SceneView (which reads them only).
  const mjModel_* mj_model() const;
  mjData_* mj_data() const;
  struct Impl;
  explicit MujocoBody(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  WorldProbe world_{*this};
};

}  // namespace ontogeny::sim
