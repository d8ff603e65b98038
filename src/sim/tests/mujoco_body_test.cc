// MujocoBody on small inline models: loading errors, names, commands, stepping, instability.

#include "sim/mujoco_body.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>

#include "core/check.h"

namespace ontogeny::sim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// Position tolerance for a servo that has settled, rad.
constexpr double kSettledTol = 1e-3;

// One hinge with a position servo (range +-1 rad), one unactuated-by-servo hinge, a camera
// looking down at a floor, a touch sensor, and a mocap box.
const char* kModel = R"(
<mujoco>
  <compiler angle="radian"/>
  <option timestep="0.002"/>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1" rgba="1 1 1 1"/>
    <camera name="top" pos="0 0 1"/>
    <body name="link" pos="0 0 0.2">
      <joint name="hinge" type="hinge" axis="0 0 1" range="-1 1" limited="true" damping="1"
             armature="0.01"/>
      <geom name="bar" type="capsule" fromto="0 0 0 0.2 0 0" size="0.02" rgba="1 0 0 1"
            contype="0" conaffinity="0"/>
      <body name="link2" pos="0.2 0 0">
        <joint name="loose" type="hinge" axis="0 0 1" range="-1 1" limited="true" damping="1"/>
        <geom type="sphere" size="0.02" contype="0" conaffinity="0"/>
        <site name="tip_site" pos="0 0 0" size="0.03"/>
      </body>
    </body>
    <body name="box" mocap="true" pos="0.5 0.5 0.05">
      <geom name="box_geom" type="box" size="0.05 0.05 0.05" rgba="0 0 1 1"/>
    </body>
  </worldbody>
  <actuator>
    <position name="servo" joint="hinge" kp="4"/>
    <motor name="motor" joint="loose"/>
  </actuator>
  <sensor>
    <touch name="tip_touch" site="tip_site"/>
    <jointpos name="hinge_pos" joint="hinge"/>
  </sensor>
</mujoco>)";

BodySpec good_spec() {
  BodySpec spec;
  spec.groups = {{"arm", {"hinge"}}};
  spec.cameras = {{"top", 64, 48}};
  spec.touch_sensors = {"tip_touch"};
  return spec;
}

template <class E, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "(expected exception not thrown)";
}

TEST(MujocoBody, LoadsInlineModel) {
  auto body = MujocoBody::from_xml(kModel, good_spec());
  EXPECT_EQ(body->joint_group_names(), std::vector<std::string>{"arm"});
  EXPECT_EQ(body->joint_group("arm").lower[0], -1.0);
  EXPECT_EQ(body->joint_group("arm").upper[0], 1.0);
  EXPECT_EQ(body->timestep(), 0.002);
  EXPECT_EQ(body->time(), 0.0);
}

TEST(MujocoBody, BadXmlCarriesMuJoCoMessage) {
  EXPECT_THAT(message_of<ModelError>([] { MujocoBody::from_xml("<mujoco><bogus/></mujoco>", {}); }),
              AllOf(HasSubstr("MuJoCo"), HasSubstr("bogus")));
}

TEST(MujocoBody, MissingNamesAreNamedWithWhatExists) {
  BodySpec spec = good_spec();
  spec.groups[0].joints = {"elbow"};
  EXPECT_THAT(message_of<ModelError>([&] { MujocoBody::from_xml(kModel, spec); }),
              AllOf(HasSubstr("'elbow'"), HasSubstr("hinge"), HasSubstr("loose")));
  spec = good_spec();
  spec.cameras[0].name = "side";
  EXPECT_THAT(message_of<ModelError>([&] { MujocoBody::from_xml(kModel, spec); }),
              AllOf(HasSubstr("'side'"), HasSubstr("top")));
  spec = good_spec();
  spec.touch_sensors = {"palm"};
  EXPECT_THAT(message_of<ModelError>([&] { MujocoBody::from_xml(kModel, spec); }),
              AllOf(HasSubstr("'palm'"), HasSubstr("tip_touch")));
  spec = good_spec();
  spec.touch_sensors = {"hinge_pos"};
  EXPECT_THAT(message_of<ModelError>([&] { MujocoBody::from_xml(kModel, spec); }),
              HasSubstr("not a <touch>"));
}

TEST(MujocoBody, JointWithoutPositionServoIsRejected) {
  BodySpec spec = good_spec();
  spec.groups[0].joints = {"loose"};
  EXPECT_THAT(message_of<ModelError>([&] { MujocoBody::from_xml(kModel, spec); }),
              AllOf(HasSubstr("'loose'"), HasSubstr("<position>")));
}

TEST(MujocoBody, ControlPeriodMustBeWholeSteps) {
  BodySpec spec = good_spec();
  spec.control_period = 0.003;
  EXPECT_THAT(message_of<ModelError>([&] { MujocoBody::from_xml(kModel, spec); }),
              HasSubstr("control_period"));
}

TEST(MujocoBody, UnknownNamesListWhatExists) {
  auto body = MujocoBody::from_xml(kModel, good_spec());
  EXPECT_THAT(message_of<body::UnknownNameError>([&] { body->joint_positions("leg"); }),
              AllOf(HasSubstr("'leg'"), HasSubstr("arm")));
  EXPECT_THAT(message_of<body::UnknownNameError>([&] { body->touch("palm"); }),
              HasSubstr("tip_touch"));
  EXPECT_THAT(message_of<body::UnknownNameError>([&] { body->capture_rgb("side"); }),
              HasSubstr("top"));
  EXPECT_THAT(message_of<body::UnknownNameError>([&] { body->world().site_position("nose"); }),
              HasSubstr("tip_site"));
}

TEST(MujocoBody, BadCommandsAreRejected) {
  auto body = MujocoBody::from_xml(kModel, good_spec());
  // The caller's bugs: failed checks (core::InternalError).
  using core::InternalError;
  EXPECT_THAT(
      message_of<InternalError>([&] { body->command_positions("arm", Eigen::VectorXd::Zero(2)); }),
      HasSubstr("position command for joint group 'arm': expected 1 values, got 2"));
  EXPECT_THAT(message_of<InternalError>(
                  [&] { body->command_positions("arm", Eigen::VectorXd::Constant(1, NAN)); }),
              HasSubstr("position command for joint group 'arm' contains a non-finite value"));
  EXPECT_THAT(message_of<InternalError>(
                  [&] { body->command_velocities("arm", Eigen::VectorXd::Constant(1, INFINITY)); }),
              HasSubstr("velocity command for joint group 'arm' contains a non-finite value"));
  EXPECT_THAT(message_of<InternalError>([&] { body->advance(-1); }),
              HasSubstr("advance: seconds must be finite and >= 0, got -1"));
}

TEST(MujocoBody, PositionCommandIsReachedAndClamped) {
  auto body = MujocoBody::from_xml(kModel, good_spec());
  body->command_positions("arm", Eigen::VectorXd::Constant(1, 0.6));
  body->advance(3.0);
  EXPECT_NEAR(body->joint_positions("arm")[0], 0.6, kSettledTol);
  body->command_positions("arm", Eigen::VectorXd::Constant(1, 7.0));  // beyond the +1 limit
  body->advance(3.0);
  EXPECT_NEAR(body->joint_positions("arm")[0], 1.0, 5 * kSettledTol);
  EXPECT_LE(body->joint_positions("arm")[0], 1.0 + 5 * kSettledTol);
}

TEST(MujocoBody, VelocityCommandMovesSetPointAndStopsAtLimit) {
  auto body = MujocoBody::from_xml(kModel, good_spec());
  body->command_velocities("arm", Eigen::VectorXd::Constant(1, -0.5));
  body->advance(1.0);
  // The set-point is at -0.5 now; the servo lags it by a steady amount, so move on and stop.
  body->command_velocities("arm", Eigen::VectorXd::Zero(1));
  body->advance(3.0);
  EXPECT_NEAR(body->joint_positions("arm")[0], -0.5, kSettledTol);
  body->command_velocities("arm", Eigen::VectorXd::Constant(1, -2.0));
  body->advance(4.0);
  EXPECT_NEAR(body->joint_positions("arm")[0], -1.0, 5 * kSettledTol);
  // From the limit, reversing takes effect immediately (no wind-up beyond the limit).
  body->command_velocities("arm", Eigen::VectorXd::Constant(1, 1.0));
  body->advance(0.5);
  body->command_velocities("arm", Eigen::VectorXd::Zero(1));
  body->advance(3.0);
  EXPECT_NEAR(body->joint_positions("arm")[0], -0.5, kSettledTol);
}

TEST(MujocoBody, AdvanceRoundsToWholeStepsAndCountsThem) {
  auto body = MujocoBody::from_xml(kModel, good_spec());
  body->advance(0.01);
  EXPECT_EQ(body->physics_steps(), 5u);
  EXPECT_NEAR(body->time(), 0.01, 1e-12);
  body->advance(0.0029);  // rounds to one step
  EXPECT_EQ(body->physics_steps(), 6u);
  body->reset();
  EXPECT_EQ(body->time(), 0.0);
  EXPECT_EQ(body->physics_steps(), 6u);  // total since construction
}

TEST(MujocoBody, MocapAndWorldAccess) {
  auto body = MujocoBody::from_xml(kModel, good_spec());
  body->world().set_mocap_position("box", Eigen::Vector3d(0.1, -0.2, 0.05));
  EXPECT_EQ(body->world().body_position("box"), Eigen::Vector3d(0.1, -0.2, 0.05));
  EXPECT_FALSE(body->world().in_contact("bar", "floor"));
  EXPECT_THAT(message_of<core::InternalError>(
                  [&] { body->world().set_mocap_position("link", Eigen::Vector3d::Zero()); }),
              HasSubstr("body 'link' is not a mocap body"));
  // Tip site at (0.2, 0, 0.2) at zero angles: closed form.
  EXPECT_TRUE(
      body->world().site_position("tip_site").isApprox(Eigen::Vector3d(0.2, 0, 0.2), 1e-12));
  body->reset();
  EXPECT_EQ(body->world().body_position("box"), Eigen::Vector3d(0.5, 0.5, 0.05));
}

// A servo far too stiff for its timestep: the explicit position feedback is unstable (kp dt^2 / I
// >> 4), so the state diverges within a few steps. This is the kind of trouble advance() must
// report instead of continuing.
TEST(MujocoBody, UnstablePhysicsThrowsPhysicsError) {
  std::string stiff = kModel;
  stiff.replace(stiff.find("kp=\"4\""), 6, "kp=\"1e9\"");
  stiff.replace(stiff.find("timestep=\"0.002\""), 16, "timestep=\"0.01\"");
  auto body = MujocoBody::from_xml(stiff, good_spec());
  body->command_positions("arm", Eigen::VectorXd::Constant(1, 0.5));
  const std::string what = message_of<body::PhysicsError>([&] { body->advance(2.0); });
  EXPECT_THAT(what, AllOf(HasSubstr("physics failure"), HasSubstr("step"), HasSubstr("time")));
  // After reset the body is usable again.
  body->reset();
  body->command_positions("arm", Eigen::VectorXd::Zero(1));
  EXPECT_NO_THROW(body->advance(0.05));
}

// Two bodies each own a GL context; interleaved renders must equal solo renders.
TEST(MujocoBody, TwoBodiesRenderIndependently) {
  auto a = MujocoBody::from_xml(kModel, good_spec());
  a->command_positions("arm", Eigen::VectorXd::Constant(1, 0.8));
  a->advance(2.0);
  const auto solo = a->capture_rgb("top");
  auto b = MujocoBody::from_xml(kModel, good_spec());
  const auto other = b->capture_rgb("top");
  const auto again = a->capture_rgb("top");
  EXPECT_EQ(solo.pixels, again.pixels);
  EXPECT_NE(solo.pixels, other.pixels);  // the arm is elsewhere in b
  b.reset();
  EXPECT_EQ(a->capture_rgb("top").pixels, solo.pixels);
}

TEST(MujocoBody, DepthOfFloorMatchesClosedForm) {
  auto body = MujocoBody::from_xml(kModel, good_spec());
  body->world().set_mocap_position("box", Eigen::Vector3d(5, 5, 0.05));  // out of view
  const auto depth = body->capture_depth("top");
  // Camera 1 m above the floor looking straight down: depth along the axis is 1 everywhere the
  // floor is seen (corners included: depth is along the optical axis, not the ray). The arm at
  // z = 0.2 is at depth 0.8.
  const float corner = depth.metres[0];
  EXPECT_NEAR(corner, 1.0, 1e-3);
  const float centre = depth.metres[(depth.height / 2) * depth.width + depth.width / 2 + 4];
  EXPECT_NEAR(centre, 0.8 - 0.02, 5e-3);  // top of the 0.02-radius capsule
}

// A 1 kg hand (its centre of mass 5 cm off the sensor site) on a vertical hinge below a wrist,
// the hand's frame turned `hand_euler` (degrees) and gravity `gravity`, with a force/torque
// sensor (and a touch sensor, for the wrong-kind check) on its site.
std::string hand_on_a_wrist(const std::string& hand_euler, const std::string& gravity) {
  return R"(
<mujoco>
  <compiler angle="degree"/>
  <option timestep="0.002" gravity=")" + gravity + R"("/>
  <worldbody>
    <body name="wrist" pos="0 0 1">
      <joint name="yaw" type="hinge" axis="0 0 1" range="-90 90" limited="true"
             damping="5"/>
      <geom type="sphere" size="0.01" mass="0.1" contype="0" conaffinity="0"/>
      <body name="hand" pos="0 0 -0.05" euler=")" + hand_euler + R"(">
        <site name="ft" pos="0 0 0"/>
        <geom type="sphere" pos="0.05 0 0" size="0.02" mass="1" contype="0" conaffinity="0"/>
      </body>
    </body>
  </worldbody>
  <actuator><position joint="yaw" kp="50"/></actuator>
  <sensor>
    <force name="ft_force" site="ft"/>
    <torque name="ft_torque" site="ft"/>
    <touch name="ft_touch" site="ft"/>
  </sensor>
</mujoco>)";
}

// A 1 kg hand on a vertical hinge below a tilted wrist site: at rest the force/torque sensor
// carries its weight, m g, and the moment of the weight about the site, c x f (closed form).
TEST(MujocoBodyForceTorque, ReadsTheHandsWeightInTheSensorFrame) {
  const std::string model = hand_on_a_wrist("30 0 0", "0 0 -9.81");
  BodySpec spec;
  spec.groups = {{"arm", {"yaw"}}};
  spec.force_torque_sensors = {{"wrist_ft", "ft_force", "ft_torque"}};
  auto body = MujocoBody::from_xml(model, spec);
  EXPECT_EQ(body->force_torque_sensor_names(), std::vector<std::string>{"wrist_ft"});
  body->advance(0.5);
  const body::ForceTorqueReading r = body->force_torque("wrist_ft");
  const double mg = 1.0 * 9.81;
  // In the world frame the force is vertical with the weight's magnitude.
  const Eigen::Vector3d f_W = r.R_BS * r.force;
  EXPECT_NEAR(f_W.norm(), mg, 1e-3);
  EXPECT_NEAR(std::abs(f_W.z()), mg, 1e-3);
  // The force is the wrist's on the hand: it holds the hand up.
  EXPECT_NEAR(f_W.z(), mg, 1e-3);
  // The site is tilted 30 deg about x, so the sensor sees gravity off its axes.
  EXPECT_NEAR(std::abs(r.force.y()), mg * std::sin(M_PI / 6), 1e-3);
  // The moment of the weight: |c x f| with c = (0.05, 0, 0) perpendicular to gravity.
  EXPECT_NEAR(r.moment.norm(), 0.05 * mg, 1e-3);
  EXPECT_NEAR(r.moment.dot(r.force), 0.0, 1e-6);
  EXPECT_THROW(body->force_torque("nope"), body::UnknownNameError);

  spec.force_torque_sensors = {{"wrist_ft", "ft_touch", "ft_torque"}};
  EXPECT_THAT([&] { MujocoBody::from_xml(model, spec); },
              ::testing::ThrowsMessage<ModelError>(HasSubstr("is not a <force> sensor")));
}

// The same hand with a spring from a point of the wrist body to a point of the hand, and a
// sensor drift: the spring's pull bypasses the sensor, which reads its tension as a load on the
// hand, k (length - rest) along the spring (closed form from the two points); the drift adds
// rate * time to the reading.
TEST(MujocoBodyForceTorque, ASpringAcrossTheSensorAndItsDriftReadAsTheirClosedForms) {
  const std::string model = hand_on_a_wrist("0 0 0", "0 0 0");
  BodySpec spec;
  spec.groups = {{"arm", {"yaw"}}};
  const Eigen::Vector3d drift(0.01, -0.02, 0.03);
  spec.force_torque_sensors = {{"wrist_ft", "ft_force", "ft_torque", drift, 0.5 * drift}};
  auto body = MujocoBody::from_xml(model, spec);
  const double k = 40.0, rest = 0.02;
  const Eigen::Vector3d anchor_wrist(-0.05, 0.0, 0.0), exit_hand(0.0, 0.0, -0.03);
  body->world().set_body_spring("cable", "hand", "wrist", anchor_wrist, k, rest, exit_hand);
  body->advance(0.5);
  const double t = body->time();
  const body::ForceTorqueReading r = body->force_torque("wrist_ft");
  // Wrist at (0, 0, 1), hand 0.05 below; neither rotates here (the spring's pull is in the
  // hinge's plane), so the points are where the model puts them.
  const Eigen::Vector3d anchor_W = Eigen::Vector3d(0, 0, 1) + anchor_wrist;
  const Eigen::Vector3d exit_W = Eigen::Vector3d(0, 0, 0.95) + exit_hand;
  const Eigen::Vector3d d = anchor_W - exit_W;
  const Eigen::Vector3d pull = k * (d.norm() - rest) * d.normalized();
  // The sensor reads the wrist's force on the hand, which balances the pull: -pull.
  EXPECT_NEAR((r.R_BS * (r.force - t * drift) - (-pull)).norm(), 0.0, 1e-3)
      << r.force.transpose();
  const Eigen::Vector3d site_W(0, 0, 0.95);
  const Eigen::Vector3d moment = (exit_W - site_W).cross(pull);
  EXPECT_NEAR((r.R_BS * (r.moment - t * 0.5 * drift) - (-moment)).norm(), 0.0, 1e-4)
      << r.moment.transpose();
  // Slack (rest length beyond the points' distance): no pull, the drift alone.
  body->world().set_body_spring("cable", "hand", "wrist", anchor_wrist, k, 1.0, exit_hand);
  body->advance(0.5);
  EXPECT_NEAR((body->force_torque("wrist_ft").force - body->time() * drift).norm(), 0.0, 1e-4);
}

// Bodies that have no force/torque sensor still compile and say so.
TEST(MujocoBodyForceTorque, DefaultBodyHasNone) {
  auto body = MujocoBody::from_xml(kModel, good_spec());
  EXPECT_TRUE(body->force_torque_sensor_names().empty());
  EXPECT_THROW(body->force_torque("wrist"), body::UnknownNameError);
}

// --- kinematics: Body frames on MJCF sites ------------------------------------------------------

// A spatial arm off the world origin: a yaw hinge, a pitch hinge on a tilted link, then a slide
// and a twist hinge on the forearm, with a tilted tool site (the frame the tests differentiate)
// and a site on the first link (moved by the yaw only).
const char* kArmModel = R"(
<mujoco>
  <compiler angle="radian"/>
  <option timestep="0.002"/>
  <worldbody>
    <body name="base" pos="0.1 -0.2 0.3" euler="0 0 0.5">
      <joint name="yaw" type="hinge" axis="0 0 1" range="-2 2" limited="true" damping="1"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.2" size="0.02" contype="0" conaffinity="0"/>
      <site name="collar" pos="0.03 0.01 0.1" euler="0.2 0.1 0"/>
      <body name="upper" pos="0 0 0.2" euler="0.3 0 0">
        <joint name="pitch" type="hinge" axis="0 1 0" range="-2 2" limited="true" damping="1"/>
        <geom type="capsule" fromto="0 0 0 0.25 0 0" size="0.02" contype="0" conaffinity="0"/>
        <body name="fore" pos="0.25 0 0">
          <joint name="reach" type="slide" axis="1 0 0" range="-0.05 0.1" limited="true"
                 damping="1"/>
          <joint name="twist" type="hinge" axis="1 0 0" range="-3 3" limited="true" damping="1"/>
          <geom type="capsule" fromto="0 0 0 0.15 0 0" size="0.02" contype="0" conaffinity="0"/>
          <site name="tool" pos="0.15 0.02 -0.03" euler="0.4 -0.2 0.7"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position joint="yaw" kp="20"/>
    <position joint="pitch" kp="20"/>
    <position joint="reach" kp="200"/>
    <position joint="twist" kp="5"/>
  </actuator>
</mujoco>)";

// Finite differences against the Jacobian: per unit joint rate.
constexpr double kFdStep = 1e-6;        // rad or m
constexpr double kJacobianTol = 1e-7;   // Jacobian vs central differences
constexpr double kRotationTol = 1e-12;  // |R^T R - I| of a frame's rotation

BodySpec arm_spec() {
  BodySpec spec;
  spec.groups = {{"arm", {"yaw", "pitch", "reach", "twist"}}, {"wrist", {"twist"}}};
  spec.frames = {"tool", "collar"};
  return spec;
}

Eigen::VectorXd random_posture(const body::JointGroupInfo& g, std::mt19937_64& rng) {
  Eigen::VectorXd q(g.size());
  for (int j = 0; j < g.size(); ++j) {
    // Inside the limits by more than the finite-difference step, so no step is clamped.
    q[j] = std::uniform_real_distribution<double>(0.9 * g.lower[j], 0.9 * g.upper[j])(rng);
  }
  return q;
}

TEST(MujocoBodyKinematics, FramePoseIsTheSitesPose) {
  auto body = MujocoBody::from_xml(kArmModel, arm_spec());
  EXPECT_EQ(body->frame_names(), (std::vector<std::string>{"tool", "collar"}));
  auto expect_sites = [&] {
    for (const char* f : {"tool", "collar"}) {
      const Eigen::Isometry3d X_BF = body->frame_pose(f);
      // B is the world frame: bit for bit the probe's site.
      EXPECT_EQ(Eigen::Vector3d(X_BF.translation()), body->world().site_position(f)) << f;
      EXPECT_EQ(Eigen::Matrix3d(X_BF.linear()), body->world().site_rotation(f)) << f;
      EXPECT_LT((X_BF.linear().transpose() * X_BF.linear() - Eigen::Matrix3d::Identity()).norm(),
                kRotationTol);
      EXPECT_EQ(X_BF.matrix().row(3), Eigen::RowVector4d(0, 0, 0, 1));
    }
  };
  expect_sites();
  // After stepping under commands, and after a teleport.
  Eigen::VectorXd q(4);
  q << 0.7, -0.4, 0.05, 1.2;
  body->command_positions("arm", q);
  body->advance(0.3);
  expect_sites();
  body->world().set_joint_positions("arm", -q);
  expect_sites();
  // The yaw hinge's axis passes through the base's origin: the collar stays at its distance.
  EXPECT_NEAR((body->frame_pose("collar").translation() - Eigen::Vector3d(0.1, -0.2, 0.3)).norm(),
              Eigen::Vector3d(0.03, 0.01, 0.1).norm(), 1e-12);
}

TEST(MujocoBodyKinematics, JacobianMatchesFiniteDifferencesOfThePose) {
  auto body = MujocoBody::from_xml(kArmModel, arm_spec());
  const auto& arm = body->joint_group("arm");
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = random_posture(arm, rng);
    for (const char* f : {"tool", "collar"}) {
      body->world().set_joint_positions("arm", q);
      const Eigen::MatrixXd J = body->frame_jacobian(f, "arm");
      ASSERT_EQ(J.rows(), 6);
      ASSERT_EQ(J.cols(), 4);
      // The one-joint group's column is the arm's column of that joint, bit for bit.
      const Eigen::MatrixXd J_wrist = body->frame_jacobian(f, "wrist");
      ASSERT_EQ(J_wrist.cols(), 1);
      EXPECT_EQ(J_wrist.col(0), J.col(3)) << f;
      for (int j = 0; j < arm.size(); ++j) {
        auto pose_at = [&](double dq) {
          Eigen::VectorXd qj = q;
          qj[j] += dq;
          body->world().set_joint_positions("arm", qj);
          return body->frame_pose(f);
        };
        const Eigen::Isometry3d plus = pose_at(kFdStep), minus = pose_at(-kFdStep);
        // Position: d p_BF / d q_j. Orientation: the rotation vector of R(q+h) R(q-h)^T over 2h,
        // the angular velocity in B per unit rate.
        const Eigen::Vector3d v = (plus.translation() - minus.translation()) / (2 * kFdStep);
        const Eigen::AngleAxisd turn(plus.linear() * minus.linear().transpose());
        const Eigen::Vector3d w = turn.axis() * turn.angle() / (2 * kFdStep);
        EXPECT_LT((J.col(j).head<3>() - v).norm(), kJacobianTol)
            << f << " joint " << arm.joints[j] << ": " << J.col(j).head<3>().transpose() << " vs "
            << v.transpose();
        EXPECT_LT((J.col(j).tail<3>() - w).norm(), kJacobianTol)
            << f << " joint " << arm.joints[j] << ": " << J.col(j).tail<3>().transpose() << " vs "
            << w.transpose();
      }
    }
  }
  // Closed form where it is plain: the slide moves the tool along its axis without turning it;
  // only the yaw moves the collar, about the world's z.
  body->world().set_joint_positions("arm", random_posture(arm, rng));
  const Eigen::MatrixXd J_tool = body->frame_jacobian("tool", "arm");
  EXPECT_NEAR(J_tool.col(2).head<3>().norm(), 1.0, 1e-12);
  EXPECT_EQ(J_tool.col(2).tail<3>(), Eigen::Vector3d::Zero());
  const Eigen::MatrixXd J_collar = body->frame_jacobian("collar", "arm");
  EXPECT_EQ(J_collar.rightCols(3), Eigen::MatrixXd::Zero(6, 3));
  EXPECT_TRUE(J_collar.col(0).tail<3>().isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

TEST(MujocoBodyKinematics, UnknownNamesListWhatExists) {
  auto body = MujocoBody::from_xml(kArmModel, arm_spec());
  EXPECT_THAT(message_of<body::UnknownNameError>([&] { body->frame_pose("nose"); }),
              AllOf(HasSubstr("'nose'"), HasSubstr("tool"), HasSubstr("collar")));
  EXPECT_THAT(message_of<body::UnknownNameError>([&] { body->frame_jacobian("nose", "arm"); }),
              AllOf(HasSubstr("'nose'"), HasSubstr("tool")));
  EXPECT_THAT(message_of<body::UnknownNameError>([&] { body->frame_jacobian("tool", "leg"); }),
              AllOf(HasSubstr("'leg'"), HasSubstr("arm"), HasSubstr("wrist")));
  // A spec frame the model lacks: named, with the model's sites.
  BodySpec spec = arm_spec();
  spec.frames = {"tool", "palm"};
  EXPECT_THAT(message_of<ModelError>([&] { MujocoBody::from_xml(kArmModel, spec); }),
              AllOf(HasSubstr("'palm'"), HasSubstr("tool"), HasSubstr("collar")));
}

// A body whose spec declares no frames has none, and says so.
TEST(MujocoBodyKinematics, BodyWithoutFramesHasNone) {
  auto body = MujocoBody::from_xml(kModel, good_spec());
  EXPECT_TRUE(body->frame_names().empty());
  EXPECT_THAT(message_of<body::UnknownNameError>([&] { body->frame_pose("tip_site"); }),
              HasSubstr("'tip_site'"));
  EXPECT_THROW(body->frame_jacobian("tip_site", "arm"), body::UnknownNameError);
  // The site is still there for the world probe.
  EXPECT_NO_THROW(body->world().site_position("tip_site"));
}

}  // namespace
}  // namespace ontogeny::sim
