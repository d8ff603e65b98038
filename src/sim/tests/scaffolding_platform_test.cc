// The scaffolding platform (paper 003): conformance, the wrist force/torque sensor against the
// closed form of the hand's weight plus the cable wrench, objects that rest on the table, a
// scripted grasp that lifts a mug (the physics the experiment's lifts depend on), the range
// camera's size, resolution, noise and confidence, and object files good and bad.

#include "sim/scaffolding_platform.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include "core/check.h"
#include "sim/model_template.h"
#include "sim/testing/conformance.h"

namespace ontogeny::sim {
namespace {

namespace n = scaffolding_names;
using ::testing::HasSubstr;

constexpr double kDeg = M_PI / 180.0;
constexpr double kForceTol = 0.05;       // N, a settled sensor vs the closed form
constexpr double kMomentTol = 0.005;     // N m
constexpr double kRestTol = 0.01;        // m, an object left on the table for 2 s
constexpr double kNoiseStdTol = 0.0015;  // m, measured depth noise vs the 1 cm asked for
constexpr double kIkTol = 1e-4;          // m and rad, the test's kinematic solver

testing::ConformanceExpectations scaffolding_expectations() {
  testing::ConformanceExpectations e;
  e.groups = {{n::kArm, n::kArmJointCount}, {n::kHand, n::kHandJointCount}};
  e.cameras = {n::kRangeCamera};
  e.frames = {n::kWristFtSite, n::kPalmSite};
  e.frames.insert(e.frames.end(), std::begin(n::kFingerSites), std::end(n::kFingerSites));
  return e;
}

PlacedObject placed(const std::string& name, Eigen::Vector3d p_W = kDefaultObjectPosition,
                    double yaw_deg = 0.0) {
  return {load_object_file(objects_dir() / (name + ".xml")), p_W, yaw_deg};
}

ScaffoldingPlatformParams with_mug() {
  ScaffoldingPlatformParams p;
  p.objects = {placed("mug_medium")};
  return p;
}

ONTOGENY_SIM_CONFORMANCE(ScaffoldingDefault, scaffolding_expectations(),
                         [] { return make_scaffolding_platform(); })
ONTOGENY_SIM_CONFORMANCE(ScaffoldingWithMug, scaffolding_expectations(),
                         [] { return make_scaffolding_platform(with_mug()); })

Eigen::VectorXd deg(std::initializer_list<double> values) {
  Eigen::VectorXd q(static_cast<int>(values.size()));
  int i = 0;
  for (double v : values) q[i++] = v * kDeg;
  return q;
}

TEST(ScaffoldingPlatform, ValidateNamesTheField) {
  ScaffoldingPlatformParams p;
  EXPECT_EQ(p.validate(), "");
  p.image_width = 2;
  EXPECT_THAT(p.validate(), HasSubstr("image_width"));
  p = {};
  p.timestep = 0.005;
  EXPECT_THAT(p.validate(), HasSubstr("timestep"));
  p = {};
  p.cable_force_W.x() = NAN;
  EXPECT_THAT(p.validate(), HasSubstr("cable_force"));
  p = {};
  p.range.depth_noise_std = -1;
  EXPECT_THAT(p.validate(), HasSubstr("range.depth_noise_std"));
  p = with_mug();
  p.objects.push_back(p.objects[0]);
  EXPECT_THAT(p.validate(), HasSubstr("placed twice"));
  EXPECT_THROW(make_scaffolding_platform(p), core::InternalError);  // the caller's bug
}

TEST(ScaffoldingPlatform, JointsGroupsAndScanPosture) {
  auto body = make_scaffolding_platform();
  const auto& arm = body->joint_group(n::kArm);
  for (int j = 0; j < n::kArmJointCount; ++j) EXPECT_EQ(arm.joints[j], n::kArmJoints[j]);
  // The scan's ranges fit inside the joints' (q5, q6 +-60, q7 +-180).
  EXPECT_LT(arm.lower[4], -60 * kDeg);
  EXPECT_LT(arm.lower[5], -60 * kDeg);
  EXPECT_LE(arm.lower[6], -180 * kDeg);
  EXPECT_GE(arm.upper[6], 180 * kDeg);
  // The paper's initial posture: upper arm forward, forearm up, the hand up in the air.
  body->world().set_joint_positions(n::kArm, deg({90, 0, 0, -90, 0, 0, -80}));
  const Eigen::Vector3d shoulder = body->world().site_position(n::kShoulderSite);
  const Eigen::Vector3d elbow = body->world().site_position(n::kElbowSite);
  const Eigen::Vector3d wrist = body->world().site_position(n::kWristSite);
  EXPECT_NEAR((elbow - shoulder - Eigen::Vector3d(kUpperArmLength, 0, 0)).norm(), 0, 1e-9);
  EXPECT_NEAR((wrist - elbow - Eigen::Vector3d(0, 0, kForearmLength)).norm(), 0, 1e-9);
  // q7's axis is h_z, the finger direction (up here).
  const Eigen::Matrix3d R = body->world().site_rotation(n::kWristFtSite);
  EXPECT_NEAR(R.col(2).z(), 1.0, 1e-9);
  const Eigen::MatrixXd J = body->world().site_jacobian(n::kWristFtSite, n::kArm);
  EXPECT_NEAR((J.block<3, 1>(3, 6) - R.col(2)).norm(), 0, 1e-9);
}

// At rest the sensor carries the hand (below it) and the cables: f = -R^T (m g + f_cable) and
// the moment of both about the sensor plus the cable's bending moment (closed form from the
// hand's mass and centre of mass), at two wrist orientations.
TEST(ScaffoldingPlatform, ForceTorqueReadsHandWeightPlusCable) {
  // The constant cable alone: no tension spring, no drift (those have their closed forms in
  // MujocoBodyForceTorque).
  ScaffoldingPlatformParams p;
  p.cable_stiffness = 0.0;
  p.ft_drift_force_per_hour = 0.0;
  p.ft_drift_moment_per_hour = 0.0;
  auto body = make_scaffolding_platform(p);
  for (const Eigen::VectorXd& q :
       {deg({90, 0, 0, -90, 0, 0, -80}), deg({90, 0, 0, -90, 40, -50, 30})}) {
    body->world().set_joint_positions(n::kArm, q);
    body->advance(1.5);
    const body::ForceTorqueReading r = body->force_torque(n::kWristForceTorque);
    const Eigen::Matrix3d R_WS = body->world().site_rotation(n::kWristFtSite);
    const Eigen::Vector3d p_WS = body->world().site_position(n::kWristFtSite);
    const double m = body->world().subtree_mass(n::kHandBody);
    const Eigen::Vector3d c_W = body->world().subtree_com(n::kHandBody);
    const Eigen::Vector3d weight = m * Eigen::Vector3d(0, 0, -9.81);
    const Eigen::Vector3d cable_at = p_WS + R_WS * p.cable_point_S;
    const Eigen::Vector3d load = weight + p.cable_force_W;
    const Eigen::Vector3d moment =
        (c_W - p_WS).cross(weight) + (cable_at - p_WS).cross(p.cable_force_W) + p.cable_moment_W;
    EXPECT_EQ(r.R_BS, R_WS);
    EXPECT_NEAR((r.force - (-R_WS.transpose() * load)).norm(), 0, kForceTol)
        << "force " << r.force.transpose() << " expected "
        << (-R_WS.transpose() * load).transpose();
    EXPECT_NEAR((r.moment - (-R_WS.transpose() * moment)).norm(), 0, kMomentTol)
        << "moment " << r.moment.transpose() << " expected "
        << (-R_WS.transpose() * moment).transpose();
  }
  // The hand weighs about what the paper's Gifu hand does (1.4 kg), the cables a third of it.
  EXPECT_GT(body->world().subtree_mass(n::kHandBody), 0.8);
  // A caregiver's push shows up on the sensor at once, on top of the weight.
  const Eigen::Vector3d before = body->force_torque(n::kWristForceTorque).force;
  set_caregiver_wrench(*body, Eigen::Vector3d(0, 0, 5), Eigen::Vector3d::Zero());
  body->advance(0.02);
  const Eigen::Vector3d push = body->force_torque(n::kWristForceTorque).force - before;
  EXPECT_GT(push.norm(), 3.0);
  clear_caregiver_wrench(*body);
}

// Each object file: loads, stands on the table for 2 s without moving or blowing up.
TEST(ScaffoldingPlatform, EveryObjectFileLoadsAndRests) {
  const auto files = list_object_files(objects_dir());
  ASSERT_GE(files.size(), 8u);
  int with_handle = 0;
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    ScaffoldingPlatformParams p;
    p.objects = {{load_object_file(file), kDefaultObjectPosition, 30.0}};
    const std::string name = p.objects[0].model.name;
    with_handle += p.objects[0].model.has_handle();
    for (const auto& g : p.objects[0].model.handle_geoms) EXPECT_THAT(g, HasSubstr("/handle"));
    auto body = make_scaffolding_platform(p);
    const Eigen::Isometry3d X0 = body->world().free_body_pose(name);
    ASSERT_NO_THROW(body->advance(2.0));
    const Eigen::Isometry3d X1 = body->world().free_body_pose(name);
    EXPECT_LT((X1.translation() - X0.translation()).norm(), kRestTol) << name;
    EXPECT_NEAR(X1.translation().z(), kTableTop, kRestTol) << name;
    EXPECT_GT(X1.linear().col(2).z(), 0.999) << name << " tipped over";
  }
  EXPECT_GE(with_handle, 6);  // three mugs, jug, pan, bucket
}

// The test's kinematic solver: teleports the arm to put the palm centre at p and the sensor frame
// at R (damped least squares on the site Jacobian). Returns the arm angles.
Eigen::VectorXd solve_arm(MujocoBody& body, const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                          Eigen::VectorXd q) {
  for (int it = 0; it < 400; ++it) {
    body.world().set_joint_positions(n::kArm, q);
    q = body.joint_positions(n::kArm);
    const Eigen::Matrix3d R_now = body.world().site_rotation(n::kWristFtSite);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = p - body.world().site_position(n::kPalmSite);
    e.tail<3>() = 0.5 * (R_now.col(0).cross(R.col(0)) + R_now.col(1).cross(R.col(1)) +
                         R_now.col(2).cross(R.col(2)));
    if (e.norm() < kIkTol) break;
    const Eigen::MatrixXd J = body.world().site_jacobian(n::kPalmSite, n::kArm);
    const Eigen::MatrixXd A = J * J.transpose() + 1e-4 * Eigen::MatrixXd::Identity(6, 6);
    q += J.transpose() * A.ldlt().solve(e);
  }
  return q;
}

struct LiftResult {
  double rise = 0.0;         // m, object height gained
  double slip = 0.0;         // m, object drift in the hand's frame during the hold
  double load_change = 0.0;  // N, the sensor's force magnitude gained
  int contacts = 0;          // hand-object contacts when closed
};

// Side power grasp: the hand horizontal pointing +x, palm facing the mug's side (+y), thumb up;
// the mug is set beside the palm, the fingers close around its body, the arm lifts 0.15 m.
// With `handle`, the palm goes instead beside the handle's bar (the mug turned so that the handle
// points at the palm, -y): 16 mm outside it, 45 mm back along the fingers and 3 mm below its
// middle, so that the fingers wrap the bar through the handle's opening. Chosen from a grid of
// 3 x 3 x 3 placements (back 35-75 mm, out 12-22 mm, height -10..+5 mm): the middle of the region
// where every offset below lifts. (The experiment's caregiver aims elsewhere by default, 60 / 22
// / 0 mm: it reaches its target only within its aim noise and deadband, and aiming here lifted
// fewer of its guided trials; see README, scaffolding.)
LiftResult grasp_and_lift(const std::string& object, double yaw_deg, double timestep,
                          const Eigen::Vector3d& offset = Eigen::Vector3d::Zero(),
                          bool handle = false) {
  ScaffoldingPlatformParams p;
  p.timestep = timestep;
  const Eigen::Vector3d mug_at(0.55, 0.0, kTableTop);
  p.objects = {placed(object, mug_at + Eigen::Vector3d(0, 0.3, 0), yaw_deg)};
  auto body = make_scaffolding_platform(p);
  const ObjectModel& model = p.objects[0].model;

  // Palm normal +y, fingers +x, so h_x = y x z points down and the thumb (on -h_x) up.
  Eigen::Matrix3d R;
  R.col(0) = -Eigen::Vector3d::UnitZ();
  R.col(1) = Eigen::Vector3d::UnitY();
  R.col(2) = Eigen::Vector3d::UnitX();
  const double radius = object == "mug_large" ? 0.047 : 0.04;
  const double height = object == "mug_large" ? 0.115 : 0.1;
  // The palm is 0.08 m across with the thumb on top: its centre 0.05 m below the rim, so the
  // thumb closes on the mug's side rather than over the rim (which pins the mug to the table).
  Eigen::Vector3d palm =
      mug_at + Eigen::Vector3d(-0.03, -(radius + 0.006), std::max(0.05, height - 0.05)) + offset;
  if (handle) {
    Eigen::Vector3d bar = Eigen::Vector3d::Zero();
    for (const auto& g : model.handle_geoms) bar += body->world().geom_position(g);
    bar = bar / static_cast<double>(model.handle_geoms.size()) - Eigen::Vector3d(0, 0.3, 0);
    palm = bar + Eigen::Vector3d(-0.045, -0.016, -0.003) + offset;
  }
  const Eigen::VectorXd seed = deg({40, 0, 0, -50, 0, 0, 90});
  const Eigen::VectorXd q_lift = solve_arm(*body, palm + Eigen::Vector3d(0, 0, 0.15), R, seed);
  const Eigen::VectorXd q_grasp = solve_arm(*body, palm, R, q_lift);
  EXPECT_LT((body->world().site_position(n::kPalmSite) - palm).norm(), 1e-3);

  // The mug beside the open hand, then a moment to settle on the table.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = mug_at;
  X.linear() = Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  body->world().set_free_body_pose(model.name, X);
  body->advance(0.5);
  // The sensor's load in the world frame, vertical component: grows by the object's weight.
  auto vertical_load = [&] {
    const body::ForceTorqueReading r = body->force_torque(n::kWristForceTorque);
    return (r.R_BS * r.force).z();
  };
  const double load_before = vertical_load();

  // Close: thumb into opposition and curled, fingers curled, over 0.8 s.
  const Eigen::VectorXd closed = deg({90, 10, 50, 50, 0, 90, 95, 0, 90, 95, 0, 90, 95, 0, 90, 95});
  const Eigen::VectorXd open = body->joint_positions(n::kHand);
  for (int i = 1; i <= 80; ++i) {
    body->command_positions(n::kHand, open + (closed - open) * (i / 80.0));
    body->advance(0.01);
  }
  body->advance(0.3);
  LiftResult out;
  out.contacts = static_cast<int>(hand_object_contacts(*body, model.name).size());
  if (std::getenv("ONTOGENY_GRASP_DEBUG")) {
    for (const auto& c : hand_object_contacts(*body, model.name)) {
      std::cout << "  closed " << c.geom1 << " - " << c.geom2 << " " << c.normal_force << " N\n";
    }
    std::cout << "  hand " << body->joint_positions(n::kHand).transpose() / kDeg << "\n";
    for (const auto& c : body->world().contacts()) {
      std::cout << "  all " << c.geom1 << " - " << c.geom2 << " " << c.normal_force << " N\n";
    }
  }
  const double z0 = body->world().free_body_pose(model.name).translation().z();

  // Lift over 1.5 s, then hold for 1 s.
  for (int i = 1; i <= 150; ++i) {
    body->command_positions(n::kArm, q_grasp + (q_lift - q_grasp) * (i / 150.0));
    body->advance(0.01);
  }
  body->advance(0.2);
  const Eigen::Vector3d rel0 = body->world().site_rotation(n::kWristFtSite).transpose() *
                               (body->world().free_body_pose(model.name).translation() -
                                body->world().site_position(n::kPalmSite));
  body->advance(1.0);
  const Eigen::Vector3d rel1 = body->world().site_rotation(n::kWristFtSite).transpose() *
                               (body->world().free_body_pose(model.name).translation() -
                                body->world().site_position(n::kPalmSite));
  out.rise = body->world().free_body_pose(model.name).translation().z() - z0;
  out.slip = (rel1 - rel0).norm();
  out.load_change = vertical_load() - load_before;
  if (std::getenv("ONTOGENY_GRASP_DEBUG")) {
    for (const auto& c : hand_object_contacts(*body, model.name)) {
      std::cout << "  contact " << c.geom1 << " - " << c.geom2 << " " << c.normal_force << " N\n";
    }
    for (const auto& c : body->world().contacts()) {
      std::cout << "  after " << c.geom1 << " - " << c.geom2 << " " << c.normal_force << " N\n";
    }
    std::cout << "  mug " << body->world().free_body_pose(model.name).translation().transpose()
              << " up " << body->world().free_body_pose(model.name).linear().col(2).transpose()
              << " palm " << body->world().site_position(n::kPalmSite).transpose() << "\n";
  }
  return out;
}

constexpr double kLiftHeight = 0.15;  // m, the arm's lift
constexpr double kMinRise = 0.12;     // m, the object must follow most of it
constexpr double kMaxSlip = 0.01;     // m in the 1 s hold

TEST(ScaffoldingGrasp, ClosingAroundTheMugAndLiftingRaisesIt) {
  // mug_small (0.085 m tall) is lower than this hand is wide: the side grasp puts the thumb over
  // its rim; it needs another grasp (the handle, or a tilted hand), not tested here.
  // The grasp must not hinge on millimetres: the palm is placed off the nominal point by up to
  // 5 mm along each axis (x along the fingers, y away from the mug, z up).
  const std::vector<Eigen::Vector3d> offsets = {{0, 0, 0},     {0, 0, 0.005},  {0, 0, -0.005},
                                                {0.005, 0, 0}, {-0.005, 0, 0}, {0, -0.003, 0},
                                                {0, 0, 0.01}};
  for (const char* object : {"mug_medium", "mug_large"}) {
    for (double timestep : {0.002, 0.001}) {
      for (const Eigen::Vector3d& offset : offsets) {
        if (timestep == 0.001 && offset.norm() > 0) continue;  // offsets at the default dt
        std::ostringstream trace;
        trace << object << " dt " << timestep << " offset " << offset.transpose();
        SCOPED_TRACE(trace.str());
        const LiftResult r = grasp_and_lift(object, 90.0, timestep, offset);
        std::cout << "[grasp] " << trace.str() << " contacts=" << r.contacts << " rise=" << r.rise
                  << " m (arm lift " << kLiftHeight << ") slip=" << r.slip
                  << " m load change=" << r.load_change << " N\n";
        EXPECT_GE(r.contacts, 3);
        EXPECT_GT(r.rise, kMinRise);
        EXPECT_LT(r.slip, kMaxSlip);
        EXPECT_GT(r.load_change, 1.0);  // N: a 0.15-0.4 kg mug
      }
    }
  }
}

TEST(ScaffoldingGrasp, FingersAroundTheHandleLiftTheMug) {
  // The handle grasp the guided trials aim for, placed exactly (the experiment's caregiver gets
  // there only within its aim noise and deadband): offsets of a few mm along each axis.
  const std::vector<Eigen::Vector3d> offsets = {{0, 0, 0},     {0, 0, 0.005},  {0, 0, -0.005},
                                                {0.005, 0, 0}, {-0.005, 0, 0}, {0, -0.004, 0}};
  for (const char* object : {"mug_medium", "mug_large"}) {
    for (const Eigen::Vector3d& offset : offsets) {
      std::ostringstream trace;
      trace << object << " handle offset " << offset.transpose();
      SCOPED_TRACE(trace.str());
      const LiftResult r = grasp_and_lift(object, -90.0, 0.002, offset, true);
      std::cout << "[grasp] " << trace.str() << " contacts=" << r.contacts << " rise=" << r.rise
                << " m slip=" << r.slip << " m load change=" << r.load_change << " N\n";
      EXPECT_GE(r.contacts, 2);
      EXPECT_GT(r.rise, kMinRise);
      EXPECT_LT(r.slip, kMaxSlip);
      EXPECT_GT(r.load_change, 1.0);
    }
  }
}

// --- the range camera ---------------------------------------------------------------------------

TEST(ScaffoldingRangeCamera, SizeAndAngularResolution) {
  auto body = make_scaffolding_platform();
  const auto k = body->camera_intrinsics(n::kRangeCamera);
  EXPECT_EQ(k.width, 176);
  EXPECT_EQ(k.height, 144);
  // Field of view / pixels = 0.23 deg (the SR-4000's), vertically and about so horizontally.
  EXPECT_NEAR(2 * std::atan(0.5 * k.height / k.fy) / kDeg / k.height, 0.23, 1e-9);
  EXPECT_NEAR(2 * std::atan(0.5 * k.width / k.fx) / kDeg / k.width, 0.23, 0.01);
  std::mt19937_64 rng(1);
  const body::RangeFrame f = capture_range(*body, n::kRangeCamera, {}, rng);
  EXPECT_EQ(f.depth.width, 176);
  EXPECT_EQ(f.depth.height, 144);
  EXPECT_EQ(f.confidence.size(), 176u * 144u);
  EXPECT_EQ(f.amplitude.size(), 176u * 144u);
  // Seeded: the same seed gives the same frame.
  std::mt19937_64 again(1);
  EXPECT_EQ(capture_range(*body, n::kRangeCamera, {}, again).depth.metres, f.depth.metres);
}

// The table is black and the mug white: on the table, noise ~1 cm and low confidence.
TEST(ScaffoldingRangeCamera, NoiseAndConfidenceOnDarkAndBright) {
  auto body = make_scaffolding_platform(with_mug());
  const body::DepthImage truth = body->capture_depth(n::kRangeCamera);
  std::mt19937_64 rng(7);
  const body::RangeFrame f = capture_range(*body, n::kRangeCamera, {}, rng);
  double sum = 0, sum2 = 0, table_conf = 0, mug_conf = 0;
  int table = 0, mug = 0;
  for (std::size_t i = 0; i < f.amplitude.size(); ++i) {
    if (truth.metres[i] <= 0) continue;
    if (f.amplitude[i] < 0.1) {  // the black table
      const double e = f.depth.metres[i] - truth.metres[i];
      sum += e;
      sum2 += e * e;
      table_conf += f.confidence[i];
      ++table;
    } else if (f.amplitude[i] > 0.5) {  // the white mug
      mug_conf += f.confidence[i];
      ++mug;
    }
  }
  ASSERT_GT(table, 5000);
  ASSERT_GT(mug, 100);
  const double std = std::sqrt(sum2 / table - (sum / table) * (sum / table));
  std::cout << "[range] table pixels " << table << " noise std " << std << " m, mean confidence "
            << table_conf / table << "; mug pixels " << mug << " mean confidence " << mug_conf / mug
            << "\n";
  EXPECT_NEAR(std, 0.01, kNoiseStdTol);
  EXPECT_LT(table_conf / table, 0.5);
  EXPECT_GT(mug_conf / mug, 0.6);
}

// Why the experiment's lifts carry the object back towards the body before the robot looks at
// the table again: from the camera at the top right, a mug held 0.15 m straight above its place
// still hides part of that place (the mug alone ~8 %; in a trial the hand beside it, on the
// camera's side, hides much more); carried 0.15 m back as well it hides none of it. Oracle: the
// noise-free depth of the empty table at the mug's former pixels.
TEST(ScaffoldingRangeCamera, ALiftedMugCarriedBackUncoversItsPlace) {
  const body::DepthImage table = make_scaffolding_platform()->capture_depth(n::kRangeCamera);
  auto body = make_scaffolding_platform(with_mug());
  const body::DepthImage before = body->capture_depth(n::kRangeCamera);
  std::vector<std::size_t> place;  // the mug's pixels
  for (std::size_t i = 0; i < before.metres.size(); ++i) {
    if (table.metres[i] - before.metres[i] > 0.01) place.push_back(i);
  }
  ASSERT_GT(place.size(), 200u);
  auto uncovered_after_moving_by = [&](const Eigen::Vector3d& by) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = kDefaultObjectPosition + by;
    body->world().set_free_body_pose("mug_medium", X);
    const body::DepthImage after = body->capture_depth(n::kRangeCamera);
    int seen = 0;
    for (std::size_t i : place) seen += std::abs(after.metres[i] - table.metres[i]) < 0.005;
    return double(seen) / place.size();
  };
  const double up = uncovered_after_moving_by({0, 0, 0.15});
  const double carried = uncovered_after_moving_by({-0.15, 0, 0.15});
  std::cout << "[range] mug place uncovered: lifted " << up << ", lifted and carried back "
            << carried << "\n";
  EXPECT_LT(up, 1.0);
  EXPECT_EQ(carried, 1.0);
}

// The same white box top seen from above and at a grazing angle: confidence falls.
TEST(ScaffoldingRangeCamera, GrazingSurfacesReadLowConfidence) {
  auto confidence_at_box_top = [](const Eigen::Vector3d& camera) {
    ScaffoldingPlatformParams p;
    p.objects = {placed("box")};
    p.camera_position = camera;
    p.camera_target = kDefaultObjectPosition + Eigen::Vector3d(0, 0, 0.08);  // the top's centre
    auto body = make_scaffolding_platform(p);
    std::mt19937_64 rng(3);
    const body::RangeFrame f = capture_range(*body, n::kRangeCamera, {}, rng);
    const auto px = body->world().project_to_pixels(n::kRangeCamera, p.camera_target);
    EXPECT_TRUE(px.has_value());
    const int u = static_cast<int>(px->x()), v = static_cast<int>(px->y());
    return f.confidence[static_cast<std::size_t>(v) * f.depth.width + u];
  };
  const double above = confidence_at_box_top({0.55, -0.3, 1.6});
  const double grazing = confidence_at_box_top({0.55, -1.0, 1.0});  // ~80 deg incidence
  std::cout << "[range] box top confidence from above " << above << ", grazing " << grazing << "\n";
  EXPECT_GT(above, 0.9);
  EXPECT_LT(grazing, 0.5 * above);
}

// --- object files -------------------------------------------------------------------------------

class BadObjectFile : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() / "ontogeny_bad_objects";
    std::filesystem::create_directories(dir);
    const auto path = dir / (name + ".xml");
    std::ofstream(path) << text;
    return path;
  }
  void expect_error(const std::filesystem::path& file, const std::string& problem) {
    try {
      load_object_file(file);
      ADD_FAILURE() << "no error for " << file;
    } catch (const ModelError& e) {
      EXPECT_THAT(e.what(), HasSubstr("object file '" + file.string() + "'"));
      EXPECT_THAT(e.what(), HasSubstr(problem));
    }
  }
};

TEST_F(BadObjectFile, MessagesNameTheFileAndTheProblem) {
  expect_error(write("truncated", "<mujoco><worldbody><body name=\"truncated\">"),
               "MuJoCo rejects it");
  expect_error(write("wrong_name",
                     "<mujoco><worldbody><body name=\"cup\"><geom name=\"b\" size=\"0.02\"/>"
                     "</body></worldbody></mujoco>"),
               "must be named like the file, 'wrong_name'");
  expect_error(write("two", R"(<mujoco><worldbody><body name="two"><geom name="a" size="0.02"/>
      </body><body name="other"><geom name="b" size="0.02"/></body></worldbody></mujoco>)"),
               "exactly one <body>, found 2");
  expect_error(write("jointed", R"(<mujoco><worldbody><body name="jointed"><freejoint/>
      <geom name="a" size="0.02"/></body></worldbody></mujoco>)"),
               "joint");
  expect_error(write("assets", R"(<mujoco><asset/><worldbody><body name="assets">
      <geom name="a" size="0.02"/></body></worldbody></mujoco>)"),
               "<asset> is not supported");
  expect_error(std::filesystem::temp_directory_path() / "no_such_object.xml", "cannot be read");
  EXPECT_THROW(list_object_files("/no/such/dir"), ModelError);
}

TEST(ObjectFile, MugHasHandleGeomsAndBoxHasNone) {
  const ObjectModel mug = load_object_file(objects_dir() / "mug_medium.xml");
  EXPECT_EQ(mug.name, "mug_medium");
  EXPECT_THAT(mug.handle_geoms,
              ::testing::ElementsAre("mug_medium/handle_top", "mug_medium/handle_bottom",
                                     "mug_medium/handle_side"));
  EXPECT_EQ(mug.geoms.size(), 4u);
  EXPECT_FALSE(load_object_file(objects_dir() / "box.xml").has_handle());
  EXPECT_FALSE(load_object_file(objects_dir() / "ball.xml").has_handle());
}

}  // namespace
}  // namespace ontogeny::sim
