// The iCub platform (paper 000) against closed forms: the joint table, the home pose, servos that
// hold poses, eye version / vergence / tilt semantics seen through both cameras, arm scaling,
// touch sensors, and the toys rendered where they project; plus the conformance kit at two
// morphologies.

#include "sim/icub_platform.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <iostream>
#include <optional>
#include <random>

#include "core/check.h"
#include "sim/model_template.h"
#include "sim/testing/conformance.h"
#include "sim/testing/pixels.h"

namespace ontogeny::sim {
namespace {

namespace n = icub_names;
using ::testing::HasSubstr;

constexpr double kDeg = M_PI / 180.0;
constexpr double kLimitTol = 1e-12;     // rad, joint limits vs the table's degrees converted
constexpr double kFkTol = 1e-9;         // m, sites vs closed-form kinematics
constexpr double kStillTol = 1e-12;     // m, drift of a body left alone
constexpr double kServoTol = 2e-3;      // rad, a settled servo vs its set-point
constexpr double kGazePixelTol = 0.05;  // px, a point on the closed-form gaze line vs the centre
constexpr double kPixelTol = 3.0;       // px, projection vs centroid of rendered colour pixels

testing::ConformanceExpectations icub_expectations(int arm_joints = 7) {
  testing::ConformanceExpectations e;
  e.groups = {
      {n::kNeck, 3},     {n::kEyes, 3},     {n::kLeftArm, arm_joints}, {n::kRightArm, arm_joints},
      {n::kLeftHand, 9}, {n::kRightHand, 9}};
  e.cameras = {n::kLeftCamera, n::kRightCamera};
  e.touch_sensors.assign(std::begin(n::kTouchSensors), std::end(n::kTouchSensors));
  e.frames = {n::kLeftPalmSite, n::kRightPalmSite};
  return e;
}

IcubPlatformParams elbows_locked_long_arms() {
  IcubPlatformParams p;
  p.arm_link_scale = 1.2;
  p.locked_joints = {"l_elbow", "r_elbow"};
  return p;
}

ONTOGENY_SIM_CONFORMANCE(IcubDefault, icub_expectations(), [] { return make_icub_platform(); })
ONTOGENY_SIM_CONFORMANCE(IcubElbowsLockedLongArms, icub_expectations(6),
                         [] { return make_icub_platform(elbows_locked_long_arms()); })

Eigen::Matrix3d rot(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

// Settles the head at neck = 0 and the given eye angles (tilt, version, vergence), radians.
void look(MujocoBody& body, double tilt, double version, double vergence) {
  body.command_positions(n::kNeck, Eigen::Vector3d::Zero());
  body.command_positions(n::kEyes, Eigen::Vector3d(tilt, version, vergence));
  body.advance(1.5);
}

// Eye centre at neck = 0 (closed form from the header's dimensions), side +1 left, -1 right.
Eigen::Vector3d eye_centre(int side) {
  return Eigen::Vector3d(kIcubEyeForward, side * kIcubEyeBaseline / 2,
                         kIcubWaistHeight + kIcubNeckHeight + kIcubEyeUp);
}

// Gaze direction of one eye at neck = 0: the eye yaws (about +z) inside the common tilt (about
// -y, positive up); left yaw = version - vergence/2, right yaw = version + vergence/2.
Eigen::Vector3d gaze(int side, double tilt, double version, double vergence) {
  const double yaw = version - side * vergence / 2;
  return rot(-Eigen::Vector3d::UnitY(), tilt) * rot(Eigen::Vector3d::UnitZ(), yaw) *
         Eigen::Vector3d::UnitX();
}

TEST(IcubPlatform, ValidateNamesTheField) {
  IcubPlatformParams p;
  EXPECT_EQ(p.validate(), "");
  p.camera_fovy = 200;
  EXPECT_THAT(p.validate(), HasSubstr("camera_fovy"));
  EXPECT_THROW(make_icub_platform(p), core::InternalError);  // the caller's bug
  p = {};
  p.image_width = 0;
  EXPECT_THAT(p.validate(), HasSubstr("image_width"));
  p = {};
  p.locked_joints = {"l_elbow", "l_elbow"};
  EXPECT_THAT(p.validate(), HasSubstr("twice"));
}

TEST(IcubPlatform, UnknownLockedJointListsTheJoints) {
  IcubPlatformParams p;
  p.locked_joints = {"LElbowYaw"};
  try {
    make_icub_platform(p);
    FAIL() << "no exception";
  } catch (const core::InternalError& e) {
    const std::string msg = e.what();
    EXPECT_THAT(msg, HasSubstr("'LElbowYaw'"));
    for (const auto& j : kIcubJoints) EXPECT_THAT(msg, HasSubstr(j.joint));
  }
}

TEST(IcubPlatform, TemplateHasExactlyThePlaceholdersWeFill) {
  try {
    render_model_template(models_dir() / "icub" / "icub_platform.xml", {{"camera_fovy", "50"}});
    FAIL() << "no exception";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr("has no value"));
  }
}

// The groups hold the table's joints in its order, with its ranges, starting at its home pose.
TEST(IcubPlatform, JointRangesAndHomePoseMatchTheTable) {
  auto body = make_icub_platform();
  int seen = 0;
  for (const char* group : n::kGroups) {
    const auto& g = body->joint_group(group);
    const Eigen::VectorXd q = body->joint_positions(group);
    int k = 0;
    for (const auto& j : kIcubJoints) {
      if (std::string(j.group) != group) continue;
      ASSERT_LT(k, g.size()) << group;
      EXPECT_EQ(g.joints[k], j.joint);
      EXPECT_NEAR(g.lower[k], j.lower_deg * kDeg, kLimitTol) << j.joint;
      EXPECT_NEAR(g.upper[k], j.upper_deg * kDeg, kLimitTol) << j.joint;
      EXPECT_NEAR(q[k], j.home_deg * kDeg, kLimitTol) << j.joint;
      EXPECT_GE(j.home_deg, j.lower_deg) << j.joint;
      EXPECT_LE(j.home_deg, j.upper_deg) << j.joint;
      ++k;
      ++seen;
    }
    EXPECT_EQ(k, g.size()) << group;
  }
  EXPECT_EQ(seen, 38);
  // The iCub's head and arm ranges [K], spot-checked against the literal numbers.
  EXPECT_NEAR(body->joint_group(n::kEyes).upper[2], 90 * kDeg, kLimitTol);
  EXPECT_NEAR(body->joint_group(n::kLeftArm).upper[1], 160.8 * kDeg, kLimitTol);
  EXPECT_NEAR(body->joint_group(n::kRightArm).lower[3], 5.5 * kDeg, kLimitTol);
}

// Left alone, the body stays exactly at its home pose (no gravity droop, no servo offset).
TEST(IcubPlatform, HomePoseIsStill) {
  auto body = make_icub_platform();
  std::vector<Eigen::Vector3d> before;
  const char* sites[] = {n::kLeftEyeSite,    n::kRightEyeSite, n::kLeftWristSite,
                         n::kRightWristSite, n::kLeftPalmSite, "right_index_tip"};
  for (const char* s : sites) before.push_back(body->world().site_position(s));
  body->advance(1.0);
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_LT((body->world().site_position(sites[i]) - before[i]).norm(), kStillTol) << sites[i];
  }
}

// Arms and hands hold a commanded pose: settled at the set-point, then still.
TEST(IcubPlatform, ArmsAndHandsHoldPoses) {
  auto body = make_icub_platform();
  std::mt19937_64 rng(5);
  for (const char* group : {n::kLeftArm, n::kRightArm, n::kLeftHand, n::kNeck, n::kEyes}) {
    const auto& g = body->joint_group(group);
    Eigen::VectorXd q(g.size());
    for (int j = 0; j < g.size(); ++j) {
      const double margin = 0.1 * (g.upper[j] - g.lower[j]);
      q[j] = std::uniform_real_distribution<>(g.lower[j] + margin, g.upper[j] - margin)(rng);
    }
    body->command_positions(group, q);
    body->advance(1.5);
    EXPECT_TRUE(body->joint_positions(group).isApprox(q, kServoTol))
        << group << ": " << body->joint_positions(group).transpose() << " vs " << q.transpose();
    const Eigen::VectorXd held = body->joint_positions(group);
    body->advance(1.0);
    EXPECT_LT((body->joint_positions(group) - held).norm(), 1e-6) << group;
  }
}

// A 10-degree step of one joint per class settles within ~0.25 s (eyes faster), little overshoot.
TEST(IcubPlatform, TenDegreeStepsSettle) {
  struct Case {
    const char* group;
    int joint;
    double settle_s;
  };
  for (const Case& c : {Case{n::kNeck, 0, 0.3}, Case{n::kEyes, 1, 0.15}, Case{n::kLeftArm, 0, 0.35},
                        Case{n::kRightHand, 4, 0.3}}) {
    auto body = make_icub_platform();
    Eigen::VectorXd q = body->joint_positions(c.group);
    const auto& g = body->joint_group(c.group);
    const double sign = g.upper[c.joint] - q[c.joint] > q[c.joint] - g.lower[c.joint] ? 1 : -1;
    const double target = q[c.joint] + sign * 10 * kDeg;
    q[c.joint] = target;
    body->command_positions(c.group, q);
    double settled_at = -1, overshoot = 0;
    for (int i = 0; i < 300; ++i) {
      body->advance(body->timestep());
      const double x = body->joint_positions(c.group)[c.joint];
      overshoot = std::max(overshoot, sign * (x - target));
      if (std::abs(x - target) > 0.5 * kDeg) {
        settled_at = -1;
      } else if (settled_at < 0) {
        settled_at = body->time();
      }
    }
    const std::string name = g.joints[c.joint];
    std::cout << name << ": 10 deg step settles (0.5 deg band) at " << settled_at << " s\n";
    EXPECT_GT(settled_at, 0) << name;
    EXPECT_LT(settled_at, c.settle_s) << name;
    EXPECT_LT(overshoot, 0.5 * kDeg) << name;
  }
}

// Eye centres sit where the iCub's are, and do not move when the eyes turn (each turns about its
// own centre).
TEST(IcubPlatform, EyeCentresAreTheIcubsAndStayPut) {
  auto body = make_icub_platform();
  look(*body, 0, 0, 0);
  for (int side : {1, -1}) {
    const char* site = side > 0 ? n::kLeftEyeSite : n::kRightEyeSite;
    EXPECT_LT((body->world().site_position(site) - eye_centre(side)).norm(), kFkTol) << site;
  }
  look(*body, -20 * kDeg, 25 * kDeg, 30 * kDeg);
  for (int side : {1, -1}) {
    const char* site = side > 0 ? n::kLeftEyeSite : n::kRightEyeSite;
    EXPECT_LT((body->world().site_position(site) - eye_centre(side)).norm(), kFkTol) << site;
  }
}

// Version turns both eyes the same way, vergence in opposite ways, tilt both up or down: a point
// on each eye's closed-form gaze line projects to that camera's principal point.
TEST(IcubPlatform, VersionVergenceAndTiltAimBothEyes) {
  auto body = make_icub_platform();
  const auto k = body->camera_intrinsics(n::kLeftCamera);
  struct Angles {
    double tilt, version, vergence;
  };
  for (const Angles& a :
       {Angles{0, 0, 0}, Angles{0, 20 * kDeg, 0}, Angles{0, -35 * kDeg, 0}, Angles{0, 0, 30 * kDeg},
        Angles{10 * kDeg, 0, 0}, Angles{-25 * kDeg, 15 * kDeg, 20 * kDeg}}) {
    look(*body, a.tilt, a.version, a.vergence);
    for (int side : {1, -1}) {
      const char* cam = side > 0 ? n::kLeftCamera : n::kRightCamera;
      const Eigen::Vector3d p = eye_centre(side) + 0.8 * gaze(side, a.tilt, a.version, a.vergence);
      const auto uv = body->world().project_to_pixels(cam, p);
      ASSERT_TRUE(uv.has_value());
      EXPECT_NEAR(uv->x(), k.cx, kGazePixelTol)
          << cam << " tilt " << a.tilt << " version " << a.version << " vergence " << a.vergence;
      EXPECT_NEAR(uv->y(), k.cy, kGazePixelTol) << cam;
    }
  }
  // Positive version looks left: a point straight ahead moves right in both images.
  look(*body, 0, 10 * kDeg, 0);
  for (const char* cam : {n::kLeftCamera, n::kRightCamera}) {
    EXPECT_GT(body->world().project_to_pixels(cam, Eigen::Vector3d(2, 0, eye_centre(1).z()))->x(),
              k.cx);
  }
}

// A toy straight ahead: at zero angles it lies right of centre in the left image and left of it
// in the right one by f b / (2 d); converged by 2 atan(b / 2d) it is centred in both.
TEST(IcubPlatform, ToyStraightAheadIsCentredWhenConverged) {
  auto body = make_icub_platform();
  const auto k = body->camera_intrinsics(n::kLeftCamera);
  const double b = kIcubEyeBaseline;
  for (double d : {0.3, 0.5, 1.0}) {
    const Eigen::Vector3d toy = Eigen::Vector3d(kIcubEyeForward + d, 0, eye_centre(1).z());
    body->world().set_mocap_position(n::kToyBodies[0], toy);
    look(*body, 0, 0, 0);
    const double offset = k.fx * (b / 2) / d;
    const auto left = body->world().project_to_pixels(n::kLeftCamera, toy);
    const auto right = body->world().project_to_pixels(n::kRightCamera, toy);
    EXPECT_NEAR(left->x(), k.cx + offset, kGazePixelTol) << d;
    EXPECT_NEAR(right->x(), k.cx - offset, kGazePixelTol) << d;
    EXPECT_NEAR(left->y(), k.cy, kGazePixelTol);
    look(*body, 0, 0, 2 * std::atan(b / 2 / d));
    for (const char* cam : {n::kLeftCamera, n::kRightCamera}) {
      const auto uv = body->world().project_to_pixels(cam, toy);
      EXPECT_NEAR(uv->x(), k.cx, kGazePixelTol) << cam << " at " << d << " m";
      EXPECT_NEAR(uv->y(), k.cy, kGazePixelTol) << cam;
    }
  }
}

TEST(IcubPlatform, CamerasAreIcubLike) {
  auto body = make_icub_platform();
  for (const char* cam : {n::kLeftCamera, n::kRightCamera}) {
    const auto k = body->camera_intrinsics(cam);
    EXPECT_EQ(k.width, 320);
    EXPECT_EQ(k.height, 240);
    EXPECT_NEAR(k.fy, 257.3, 0.1);  // [C]: fovy 50 deg at 240 rows
  }
  IcubPlatformParams p;
  p.image_width = 160;
  p.image_height = 120;
  auto small = make_icub_platform(p);
  EXPECT_EQ(small->capture_rgb(n::kRightCamera).width, 160);
}

// Same joint angles, different arm_link_scale: the shoulder -> wrist distance scales exactly.
TEST(IcubPlatform, ArmLinkScaleScalesShoulderToWrist) {
  auto reach = [](double s) {
    IcubPlatformParams p;
    p.arm_link_scale = s;
    auto body = make_icub_platform(p);
    return (body->world().site_position(n::kLeftWristSite) -
            body->world().site_position(n::kLeftShoulderSite))
        .norm();
  };
  const double d1 = reach(1.0);
  // Home: upper arm and forearm 60 deg apart, so |shoulder -> wrist| follows the cosine rule.
  const double a = kIcubUpperArmLength, c = kIcubForearmLength;
  EXPECT_NEAR(d1, std::sqrt(a * a + c * c + 2 * a * c * std::cos(60 * kDeg)), kFkTol);
  for (double s : {0.8, 1.2}) EXPECT_NEAR(reach(s) / d1, s, 1e-12);
}

// The arms are mirror images: at mirrored commands the wrists mirror in the xz plane.
TEST(IcubPlatform, ArmsMirrorEachOther) {
  auto body = make_icub_platform();
  Eigen::VectorXd q(7);
  q << -50, 40, 30, 70, 20, -30, 10;
  q *= kDeg;
  body->command_positions(n::kLeftArm, q);
  body->command_positions(n::kRightArm, q);
  body->advance(1.5);
  Eigen::Vector3d l = body->world().site_position(n::kLeftPalmSite);
  Eigen::Vector3d r = body->world().site_position(n::kRightPalmSite);
  EXPECT_LT((l - Eigen::Vector3d(r.x(), -r.y(), r.z())).norm(), 1e-6);
  EXPECT_GT(l.y(), 0.1);  // shoulder roll 40 deg lifts the arm sideways, away from the body
}

// A toy pressed onto the palm or a fingertip registers on that sensor only (within its hand).
TEST(IcubPlatform, TouchSensorsRegisterContacts) {
  struct Case {
    const char* sensor;
    const char* site;
  };
  for (const Case& c :
       {Case{"left_palm", n::kLeftPalmSite}, Case{"left_index_tip", "left_index_tip"},
        Case{"right_palm", n::kRightPalmSite}, Case{"right_thumb_tip", "right_thumb_tip"}}) {
    auto body = make_icub_platform();
    const bool left = std::string(c.sensor).rfind("left", 0) == 0;
    // Outward palm normal: from inside the hand to the palm face.
    const Eigen::Vector3d normal =
        (body->world().site_position(left ? n::kLeftPalmSite : n::kRightPalmSite) -
         body->world().site_position(left ? n::kLeftHandSite : n::kRightHandSite))
            .normalized();
    const double ball_radius = 0.025;
    const bool fingertip = std::string(c.sensor).find("tip") != std::string::npos;
    // Overlap 2 mm: the ball's surface reaches 2 mm into the palm face or the 6 mm fingertip.
    const double reach = ball_radius + (fingertip ? 0.006 : 0.0) - 0.002;
    for (const char* s : n::kTouchSensors) EXPECT_EQ(body->touch(s), 0.0) << s;
    body->world().set_mocap_position(n::kToyBodies[0],
                                     body->world().site_position(c.site) + reach * normal);
    body->advance(0.05);
    EXPECT_GT(body->touch(c.sensor), 0.0) << c.sensor;
    for (const char* s : n::kTouchSensors) {
      const bool same_hand = std::string(s).rfind(left ? "left" : "right", 0) == 0;
      if (!same_hand) {
        EXPECT_EQ(body->touch(s), 0.0) << s << " while touching " << c.sensor;
      }
    }
    std::cout << c.sensor << ": " << body->touch(c.sensor) << " N\n";
    // Taken away, the touch ends.
    body->world().set_mocap_position(n::kToyBodies[0], Eigen::Vector3d(0.5, 0.1, 0.575));
    body->advance(0.05);
    EXPECT_EQ(body->touch(c.sensor), 0.0) << c.sensor;
  }
}

// Object files join as mocap bodies parked out of view; set_mocap_pose puts one where it is told,
// its geoms following rigidly (their offsets in the body frame turned by the pose).
TEST(IcubPlatform, ObjectFilesAreParkedMocapBodiesAnExperimenterCanPose) {
  IcubPlatformParams p;
  for (const char* toy : {"ball", "hammer"}) {
    p.objects.push_back(
        load_object_file(models_dir() / "icub" / "toys" / (std::string(toy) + ".xml")));
  }
  auto body = make_icub_platform(p);
  EXPECT_NEAR(body->world().body_position("ball").x(), n::kParkedObjectX, 1e-9);
  EXPECT_NEAR(body->world().body_position("hammer").y(), 1.0, 1e-9);
  const sim::ObjectModel& hammer = p.objects[1];
  EXPECT_NEAR(hammer.handle_hi.x() - hammer.handle_lo.x(), 0.12, 1e-9);  // the handle alone
  EXPECT_GT(hammer.bounds_hi.x(), hammer.handle_hi.x());                 // and the head beyond
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.3, -0.1, 0.7);
  body->world().set_mocap_pose("hammer", X);
  EXPECT_TRUE(body->world().body_position("hammer").isApprox(X.translation(), 1e-12));
  const Eigen::Vector3d head_B(0.0725, 0.0, 0.0125);  // the head's centre in hammer.xml
  EXPECT_TRUE(body->world().geom_position("hammer/head").isApprox(X * head_B, 1e-9));
  p.objects.push_back(p.objects[0]);
  EXPECT_EQ(p.validate(), "objects: 'ball' is listed twice");
}

// Centroid (pixel-centre convention) of pixels passing `keep`, and their count.
template <class Keep>
std::optional<std::pair<Eigen::Vector2d, int>> centroid(const body::ImageRGB& img, Keep keep) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      double h, s, v;
      sim::testing::hue_sat(img.at(x, y), &h, &s, &v);
      if (keep(h, s, v)) {
        sum += Eigen::Vector2d(x + 0.5, y + 0.5);
        ++count;
      }
    }
  }
  if (count == 0) return std::nullopt;
  return std::make_pair(Eigen::Vector2d(sum / count), count);
}

// Two implementations that must agree: the toys' projections and the centroids of their colours
// in both rendered images, at home and after a head and eye movement; the bright toy is the
// brightest thing in view.
TEST(IcubPlatform, ToysRenderWhereTheyProjectInBothEyes) {
  auto body = make_icub_platform();
  auto red = [](double h, double s, double v) { return s > 0.6 && v > 0.3 && (h < 15 || h > 345); };
  auto bright = [](double, double s, double v) { return s < 0.1 && v > 0.97; };
  for (int pose = 0; pose < 2; ++pose) {
    if (pose == 1) {
      body->command_positions(n::kNeck, Eigen::Vector3d(-20 * kDeg, 5 * kDeg, 10 * kDeg));
      body->command_positions(n::kEyes, Eigen::Vector3d(-10 * kDeg, 5 * kDeg, 8 * kDeg));
      body->advance(1.5);
    }
    for (const char* cam : {n::kLeftCamera, n::kRightCamera}) {
      const auto img = body->capture_rgb(cam);
      struct Target {
        const char* toy;
        bool (*keep)(double, double, double);
      };
      for (const Target& t : {Target{n::kToyBodies[0], +red}, Target{n::kToyBodies[2], +bright}}) {
        const auto uv = body->world().project_to_pixels(cam, body->world().body_position(t.toy));
        ASSERT_TRUE(uv.has_value());
        const auto blob = centroid(img, t.keep);
        ASSERT_TRUE(blob.has_value()) << t.toy << " in " << cam << " pose " << pose;
        std::cout << cam << " pose " << pose << ": " << t.toy << " projects to " << uv->transpose()
                  << ", blob " << blob->first.transpose() << " (" << blob->second << " px)\n";
        EXPECT_LT((blob->first - *uv).norm(), kPixelTol) << t.toy << " in " << cam;
      }
    }
  }
}

// Hung arms (saccades) end beside the body below the table top, behind its near edge (x 0.15 m),
// at the posture asked for. Moved there from the home pose instead, the hands come down on the
// table and stay there, in view of eyes that look down.
TEST(IcubPlatform, HungArmsHangBelowTheTableBesideTheBody) {
  auto body = make_icub_platform();
  const double d = M_PI / 180.0;
  Eigen::VectorXd hanging = Eigen::VectorXd::Zero(body->joint_group(n::kLeftArm).size());
  hanging[1] = 10 * d;
  hanging[3] = 6 * d;
  {
    auto moved = make_icub_platform();
    for (const char* g : {n::kLeftArm, n::kRightArm}) moved->command_positions(g, hanging);
    moved->advance(3.0);
    const Eigen::Vector3d palm = moved->world().site_position(n::kLeftPalmSite);
    std::cout << "arms moved down from home: left palm at " << palm.transpose() << "\n";
    EXPECT_GT(palm.z(), kIcubTableTop);  // resting on the table
  }
  hang_icub_arms(*body);
  for (const char* g : {n::kLeftArm, n::kRightArm}) {
    EXPECT_LT((body->joint_positions(g) - hanging).cwiseAbs().maxCoeff(), 1 * d) << g;
  }
  for (const char* site :
       {n::kLeftPalmSite, n::kRightPalmSite, n::kLeftWristSite, n::kRightWristSite}) {
    const Eigen::Vector3d p = body->world().site_position(site);
    std::cout << "hung: " << site << " at " << p.transpose() << "\n";
    EXPECT_LT(p.z(), kIcubTableTop - 0.05) << site;
    EXPECT_LT(p.x(), 0.15 - 0.05) << site;
  }
}

// The physics step (IcubPlatformParams::timestep) against a 0.5 ms reference: a head and eye
// move (neck pitch and yaw, eye tilt and version; arms hung) sampled every control period. Servo
// motion alone converges: 2 ms and 5 ms follow the reference mid-move within a fraction of a
// degree, and both settle where it does. This is the check behind the 5 ms some experiments may
// choose where nothing touches (docs/performance.md); contacts are not part of it.
std::vector<Eigen::VectorXd> head_move(double timestep, bool contacts) {
  IcubPlatformParams p;
  p.timestep = timestep;
  p.contacts = contacts;
  auto body = make_icub_platform(p);
  hang_icub_arms(*body);
  body->command_positions(n::kNeck, Eigen::Vector3d(-15 * kDeg, 0.0, 20 * kDeg));
  body->command_positions(n::kEyes, Eigen::Vector3d(12 * kDeg, -15 * kDeg, 0.0));
  std::vector<Eigen::VectorXd> path;
  for (int i = 0; i < 60; ++i) {
    body->advance(body->control_period());
    Eigen::VectorXd q(6);
    q << body->joint_positions(n::kNeck), body->joint_positions(n::kEyes);
    path.push_back(q);
  }
  return path;
}

double largest_gap_deg(const std::vector<Eigen::VectorXd>& a,
                       const std::vector<Eigen::VectorXd>& b) {
  double gap = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    gap = std::max(gap, (a[i] - b[i]).cwiseAbs().maxCoeff());
  return gap / kDeg;
}

TEST(IcubPlatform, HeadMovesConvergeInTheTimestep) {
  const auto reference = head_move(0.0005, true);
  const auto at_2ms = head_move(0.002, true);
  const auto at_5ms = head_move(0.005, true);
  const double gap2 = largest_gap_deg(at_2ms, reference), gap5 = largest_gap_deg(at_5ms, reference);
  std::cout << "largest gap to the 0.5 ms path: 2 ms " << gap2 << " deg, 5 ms " << gap5 << " deg\n";
  EXPECT_LT(gap2, 0.25);
  EXPECT_LT(gap5, 0.6);
  EXPECT_LT(gap2, gap5);  // first order: the error grows with the step
  EXPECT_LT((at_5ms.back() - reference.back()).cwiseAbs().maxCoeff(), 0.01 * kDeg);
}

// The same check for an arm: the right arm from its home pose to a reach across the body
// (shoulder pitch, roll and yaw, elbow; the wrist held), sampled every control period, nothing
// touching. This and the grasp's check (IcubPowerGrasp.TheGraspOfABallConvergesInTheTimestep) are
// what the study's 5 ms step rests on.
std::vector<Eigen::VectorXd> arm_move(double timestep) {
  IcubPlatformParams p;
  p.timestep = timestep;
  auto body = make_icub_platform(p);
  Eigen::VectorXd target = body->joint_positions(n::kRightArm);
  target.head(4) += Eigen::Vector4d(-20, 15, 20, -25) * kDeg;
  body->command_positions(n::kRightArm, target);
  std::vector<Eigen::VectorXd> path;
  for (int i = 0; i < 80; ++i) {
    body->advance(body->control_period());
    path.push_back(body->joint_positions(n::kRightArm));
  }
  return path;
}

TEST(IcubPlatform, ArmMovesConvergeInTheTimestep) {
  const auto reference = arm_move(0.0005);
  const auto at_2ms = arm_move(0.002);
  const auto at_5ms = arm_move(0.005);
  const double gap2 = largest_gap_deg(at_2ms, reference), gap5 = largest_gap_deg(at_5ms, reference);
  std::cout << "arm: largest gap to the 0.5 ms path: 2 ms " << gap2 << " deg, 5 ms " << gap5
            << " deg\n";
  EXPECT_LT(gap5, 0.6);
  EXPECT_LT(gap2, gap5);
  EXPECT_LT((at_5ms.back() - reference.back()).cwiseAbs().maxCoeff(), 0.05 * kDeg);
}

// With the arms hung and no toy near, nothing touches: turning collision detection off leaves
// every joint where it would have been, to the bit.
TEST(IcubPlatform, ContactsOffChangesNothingWhereNothingTouches) {
  const auto with = head_move(0.002, true);
  const auto without = head_move(0.002, false);
  EXPECT_EQ(largest_gap_deg(with, without), 0.0);
}

TEST(IcubPlatform, TimestepMustDivideTheControlPeriod) {
  IcubPlatformParams p;
  p.timestep = 0.004;  // 0.01 s is not a multiple
  EXPECT_THROW(make_icub_platform(p), ModelError);
}

}  // namespace
}  // namespace ontogeny::sim
