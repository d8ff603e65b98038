#pragma once
// The experimenter's access to a simulated world: ground truth for scoring, and the hands of the
// scripted actors (the experimenter who moves toys, the person who moves a marker, the caregiver
// who pushes the wrist). Never handed to a learner: learners see only body::Body, which a real
// robot implements too, and a real robot's lab has no WorldProbe.
//
// A WorldProbe belongs to one MujocoBody (MujocoBody::world()) and shares its state: what the
// probe moves, the robot's sensors see at once, and the probe lives exactly as long as its body.
// Implemented in mujoco_body.cc, next to the state it reads. Does not expose MuJoCo.
//
// Frames and units. W is the MuJoCo world frame (for the hand-eye platform: z up, table top at
// z = 0); every position p_W, direction dir_W, force f_W, moment m_W and rotation R_W* here is in
// W. W is also the robot's base frame B (see MujocoBody), so the probe's site_position and
// site_rotation of a site that is a Body frame equal the robot's own frame_pose bit for bit: the
// probe is for what the robot cannot know (an object's pose, contacts, another site), and for
// acting on the world. Radians, metres, seconds, newtons, kilograms. A name the model lacks throws
// body::UnknownNameError listing the names of that kind it has.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ontogeny::sim {

class MujocoBody;

class WorldProbe {
 public:
  WorldProbe(const WorldProbe&) = delete;
  WorldProbe& operator=(const WorldProbe&) = delete;

  // --- ground truth -----------------------------------------------------------------------------
  // Positions, world frame: a site's origin, a body's frame origin, a geom's centre.
  Eigen::Vector3d site_position(std::string_view site_name) const;
  Eigen::Vector3d body_position(std::string_view body_name) const;
  Eigen::Vector3d geom_position(std::string_view geom_name) const;
  // A site's orientation: its axes as the columns of R_WS.
  Eigen::Matrix3d site_rotation(std::string_view site_name) const;
  // The site's Jacobian with respect to the joints of `group`, in the world frame: rows 0-2
  // d p_W / d q, rows 3-5 the angular velocity per joint rate. 6 x group size. (The robot's own
  // counterpart: body::Body::frame_jacobian on the frames its BodySpec declares.)
  Eigen::MatrixXd site_jacobian(std::string_view site_name, std::string_view group) const;
  // The pose of a body with a free joint (an object): position and orientation in the world.
  // A body without a free joint as its first joint is a failed check (core::InternalError).
  Eigen::Isometry3d free_body_pose(std::string_view body_name) const;
  // The total mass of a body and its descendants, kg, and their centre of mass, world frame.
  double subtree_mass(std::string_view body_name) const;
  Eigen::Vector3d subtree_com(std::string_view body_name) const;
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
  // Where p_W appears in capture_rgb(camera), pixels (top-left origin, y down, convention as in
  // MujocoBody::camera_intrinsics); nullopt if p_W is not in front of the camera. May lie outside
  // the image. Throws body::UnknownNameError for a camera the body's spec lacks.
  std::optional<Eigen::Vector2d> project_to_pixels(std::string_view camera,
                                                   const Eigen::Vector3d& p_W) const;
  // Every named joint of the model, for messages and tools (the Body's groups may use fewer).
  std::vector<std::string> model_joint_names() const;

  // --- scripted actors and setup ----------------------------------------------------------------
  // Moves a mocap body (its MJCF <body mocap="true">) to p_W; kinematics are updated at once.
  // A body that is not a mocap body or a non-finite position is a failed check
  // (core::InternalError).
  void set_mocap_position(std::string_view body_name, const Eigen::Vector3d& p_W);
  // The same with an orientation: the mocap body's frame to X_WB (an experimenter turning a toy
  // in its hand). A non-finite pose is a failed check (core::InternalError).
  void set_mocap_pose(std::string_view body_name, const Eigen::Isometry3d& X_WB);
  // Teleports the joints of `group` to q (clamped to the limits) with zero velocity, sets their
  // servo set-points there, and updates kinematics at once (mj_forward). For scripted setup (a
  // scan posture, a test), not for control. A wrong size or a non-finite value is a failed
  // check (core::InternalError).
  void set_joint_positions(std::string_view group, const Eigen::VectorXd& q);
  // Moves a free body to X_WB with zero velocity; kinematics, contacts and sensors are updated.
  // A body without a free joint or a non-finite pose is a failed check (core::InternalError).
  void set_free_body_pose(std::string_view body_name, const Eigen::Isometry3d& X_WB);
  // An external wrench that persists across steps until replaced or cleared, under `label` (one
  // wrench per label; e.g. "cable", "caregiver"). Before every physics step the force f_W (N,
  // world frame) acts at the body-fixed point p_B (m, in the frame of body `body_name`) and the
  // moment m_W (N m, world frame) is added; all labels on a body sum (MuJoCo's xfrc_applied).
  // MujocoBody::reset() keeps them. A non-finite value is a failed check (core::InternalError).
  void set_body_wrench(std::string_view label, std::string_view body_name,
                       const Eigen::Vector3d& f_W, const Eigen::Vector3d& m_W,
                       const Eigen::Vector3d& p_B = Eigen::Vector3d::Zero());
  // A spring, under `label` as a wrench: from `anchor` (a point in the frame of body
  // `anchor_body`, or in the world when that is "") to the point p_B of body `body_name`,
  // pulling both ends together with stiffness (N/m) times its stretch beyond rest_length (m),
  // recomputed from the poses before every step (a cable or hose whose pull depends on
  // posture). A non-finite or negative value is a failed check (core::InternalError).
  void set_body_spring(std::string_view label, std::string_view body_name,
                       std::string_view anchor_body, const Eigen::Vector3d& anchor,
                       double stiffness, double rest_length,
                       const Eigen::Vector3d& p_B = Eigen::Vector3d::Zero());
  void clear_body_wrench(std::string_view label);

 private:
  friend class MujocoBody;
  explicit WorldProbe(MujocoBody& body) : body_(body) {}
  MujocoBody& body_;  // the owner; outlives the probe
};

}  // namespace ontogeny::sim
