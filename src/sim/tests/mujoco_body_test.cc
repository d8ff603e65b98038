// MujocoBody on small inline models: loading errors, names, commands, stepping, instability.

#include "sim/mujoco_body.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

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
  EXPECT_THROW(body->command_positions("arm", Eigen::VectorXd::Zero(2)), std::invalid_argument);
  EXPECT_THROW(body->command_positions("arm", Eigen::VectorXd::Constant(1, NAN)),
               std::invalid_argument);
  EXPECT_THROW(body->command_velocities("arm", Eigen::VectorXd::Constant(1, INFINITY)),
               std::invalid_argument);
  EXPECT_THROW(body->advance(-1), std::invalid_argument);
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
  EXPECT_THROW(body->world().set_mocap_position("link", Eigen::Vector3d::Zero()),
               std::invalid_argument);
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

// A 1 kg hand on a vertical hinge below a tilted wrist site: at rest the force/torque sensor
// carries its weight, m g, and the moment of the weight about the site, c x f (closed form).
TEST(MujocoBodyForceTorque, ReadsTheHandsWeightInTheSensorFrame) {
  const char* model = R"(
<mujoco>
  <compiler angle="degree"/>
  <option timestep="0.002"/>
  <worldbody>
    <body name="wrist" pos="0 0 1">
      <joint name="yaw" type="hinge" axis="0 0 1" range="-90 90" limited="true"
             damping="5"/>
      <geom type="sphere" size="0.01" mass="0.1" contype="0" conaffinity="0"/>
      <body name="hand" pos="0 0 -0.05" euler="30 0 0">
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

// Bodies that have no force/torque sensor still compile and say so.
TEST(MujocoBodyForceTorque, DefaultBodyHasNone) {
  auto body = MujocoBody::from_xml(kModel, good_spec());
  EXPECT_TRUE(body->force_torque_sensor_names().empty());
  EXPECT_THROW(body->force_torque("wrist"), body::UnknownNameError);
}

}  // namespace
}  // namespace ontogeny::sim
