// The NAO platform (paper 002) against closed forms: NAO joint ranges, the home pose, servo
// response, right-arm and head forward kinematics at three arm scales, locked joints, camera
// projection vs rendered colour blobs; plus the conformance kit at four morphologies.

#include "sim/nao_platform.h"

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

namespace n = nao_names;
using ::testing::HasSubstr;

constexpr double kDeg = M_PI / 180.0;
constexpr double kLimitTol = 1e-12;       // rad, joint limits vs NAO's degrees converted
constexpr double kFkTol = 1e-9;           // m, site vs closed-form forward kinematics (same qpos)
constexpr double kStillTol = 1e-12;       // m, drift of a body left alone
constexpr double kServoTol = 2e-3;        // rad, a settled servo vs its set-point
constexpr double kPixelTol = 3.0;         // px, projection vs centroid of rendered colour pixels
constexpr double kArmTipPixelTol = 10.0;  // px, the same for the partly covered arm-tip marker

testing::ConformanceExpectations nao_expectations(int arm_joints = 5) {
  testing::ConformanceExpectations e;
  e.groups = {{n::kHead, 2}, {n::kRightArm, arm_joints}};
  e.cameras = {n::kTopCamera};
  e.frames = {n::kArmTipSite};
  return e;
}

NaoPlatformParams scaled(double s) {
  NaoPlatformParams p;
  p.arm_link_scale = s;
  return p;
}

NaoPlatformParams locked(std::vector<std::string> joints) {
  NaoPlatformParams p;
  p.locked_joints = std::move(joints);
  return p;
}

ONTOGENY_SIM_CONFORMANCE(NaoDefault, nao_expectations(), [] { return make_nao_platform(); })
ONTOGENY_SIM_CONFORMANCE(NaoShortArm, nao_expectations(),
                         [] { return make_nao_platform(scaled(0.8)); })
ONTOGENY_SIM_CONFORMANCE(NaoLongArm, nao_expectations(),
                         [] { return make_nao_platform(scaled(1.2)); })
ONTOGENY_SIM_CONFORMANCE(NaoElbowYawLocked, nao_expectations(4),
                         [] { return make_nao_platform(locked({n::kRElbowYaw})); })

double home_rad(const char* joint) {
  for (const auto& h : kNaoHomeDeg) {
    if (std::string(h.joint) == joint) return h.home_deg * kDeg;
  }
  ADD_FAILURE() << "no home for " << joint;
  return 0;
}

Eigen::Matrix3d rot(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

// Right-arm forward kinematics in NAO's convention (models/nao/nao_platform.xml), world frame.
// q = (RShoulderPitch, RShoulderRoll, RElbowYaw, RElbowRoll, RWristYaw).
struct ArmPoints {
  Eigen::Vector3d shoulder, elbow, wrist, tip;
};
ArmPoints arm_fk(double s, const Eigen::Matrix<double, 5, 1>& q) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  ArmPoints a;
  a.shoulder = Eigen::Vector3d(0, -0.098, 0.26 + 0.1);
  const Eigen::Matrix3d r1 = rot(y, q[0]) * rot(z, q[1]);
  a.elbow = a.shoulder + r1 * Eigen::Vector3d(s * kNaoUpperArmLength, s * kNaoElbowOffsetY, 0);
  const Eigen::Matrix3d r2 = r1 * rot(x, q[2]) * rot(z, q[3]);
  a.wrist = a.elbow + r2 * Eigen::Vector3d(s * kNaoForearmLength, 0, 0);
  a.tip = a.wrist + r2 * rot(x, q[4]) * Eigen::Vector3d(s * kNaoArmTipOffset, 0, 0);
  return a;
}

// Lens position for head angles (HeadYaw, HeadPitch), world frame.
Eigen::Vector3d camera_fk(double yaw, double pitch) {
  return Eigen::Vector3d(0, 0, 0.26 + 0.1265) + rot(Eigen::Vector3d::UnitZ(), yaw) *
                                                    rot(Eigen::Vector3d::UnitY(), pitch) *
                                                    Eigen::Vector3d(0.05871, 0, 0.06364);
}

// Centroid (pixel-centre convention) of saturated pixels with hue in [lo, hi] degrees, and the
// mean hue of those pixels.
struct Blob {
  Eigen::Vector2d centroid;
  double mean_hue;
  int count;
};
std::optional<Blob> hue_blob(const body::ImageRGB& img, double lo, double hi) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double hue_sum = 0;
  int count = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      double h, s, v;
      sim::testing::hue_sat(img.at(x, y), &h, &s, &v);
      if (s > 0.5 && v > 0.2 && h >= lo && h <= hi) {
        sum += Eigen::Vector2d(x + 0.5, y + 0.5);
        hue_sum += h;
        ++count;
      }
    }
  }
  if (count == 0) return std::nullopt;
  return Blob{sum / count, hue_sum / count, count};
}

Eigen::Matrix<double, 5, 1> arm_q(const MujocoBody& body) {
  return body.joint_positions(n::kRightArm);
}

TEST(NaoPlatform, ValidateNamesTheField) {
  NaoPlatformParams p;
  EXPECT_EQ(p.validate(), "");
  p.arm_link_scale = 0;
  EXPECT_THAT(p.validate(), HasSubstr("arm_link_scale"));
  EXPECT_THROW(make_nao_platform(p), core::InternalError);  // the caller's bug
  p = locked({n::kRElbowYaw, n::kRElbowYaw});
  EXPECT_THAT(p.validate(), HasSubstr("twice"));
}

TEST(NaoPlatform, UnknownLockedJointListsTheJoints) {
  try {
    make_nao_platform(locked({"LElbowYaw"}));
    FAIL() << "no exception";
  } catch (const core::InternalError& e) {
    const std::string msg = e.what();
    EXPECT_THAT(msg, HasSubstr("'LElbowYaw'"));
    for (const auto& h : kNaoHomeDeg) EXPECT_THAT(msg, HasSubstr(h.joint));
  }
}

TEST(NaoPlatform, TemplateHasExactlyThePlaceholdersWeFill) {
  EXPECT_THAT(
      [] {
        try {
          render_model_template(models_dir() / "nao" / "nao_platform.xml",
                                {{"upper_arm_length", "1"}});
        } catch (const ModelError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("has no value"));
}

// NAO V5 ranges (degrees) reach the Body as radians, and the model starts at the home pose.
TEST(NaoPlatform, JointRangesAndHomePose) {
  auto body = make_nao_platform();
  const auto& head = body->joint_group(n::kHead);
  ASSERT_EQ(head.joints, (std::vector<std::string>{n::kHeadYaw, n::kHeadPitch}));
  const auto& arm = body->joint_group(n::kRightArm);
  ASSERT_EQ(arm.joints,
            (std::vector<std::string>(std::begin(n::kArmJoints), std::end(n::kArmJoints))));
  const double head_lo[] = {-119.5, -38.5}, head_hi[] = {119.5, 29.5};
  const double arm_lo[] = {-119.5, -76, -119.5, 2, -104.5};
  const double arm_hi[] = {119.5, 18, 119.5, 88.5, 104.5};
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(head.lower[j], head_lo[j] * kDeg, kLimitTol) << head.joints[j];
    EXPECT_NEAR(head.upper[j], head_hi[j] * kDeg, kLimitTol) << head.joints[j];
    EXPECT_NEAR(body->joint_positions(n::kHead)[j], home_rad(n::kHeadJoints[j]), kLimitTol);
  }
  for (int j = 0; j < 5; ++j) {
    EXPECT_NEAR(arm.lower[j], arm_lo[j] * kDeg, kLimitTol) << arm.joints[j];
    EXPECT_NEAR(arm.upper[j], arm_hi[j] * kDeg, kLimitTol) << arm.joints[j];
    EXPECT_NEAR(body->joint_positions(n::kRightArm)[j], home_rad(n::kArmJoints[j]), kLimitTol);
    // The home pose keeps exploration room: at least 10 deg from either limit.
    EXPECT_GE(home_rad(n::kArmJoints[j]) - arm.lower[j], 10 * kDeg - kLimitTol) << arm.joints[j];
    EXPECT_GE(arm.upper[j] - home_rad(n::kArmJoints[j]), 10 * kDeg - kLimitTol) << arm.joints[j];
  }
}

// Left alone, the body stays exactly at its home pose (no gravity droop, no servo offset).
TEST(NaoPlatform, HomePoseIsStill) {
  for (const auto& p : {NaoPlatformParams{}, locked({n::kRShoulderRoll})}) {
    auto body = make_nao_platform(p);
    const Eigen::Vector3d tip0 = body->world().site_position(n::kArmTipSite);
    const Eigen::Vector3d lens0 = body->world().site_position(n::kTopCameraSite);
    body->advance(1.0);
    EXPECT_LT((body->world().site_position(n::kArmTipSite) - tip0).norm(), kStillTol);
    EXPECT_LT((body->world().site_position(n::kTopCameraSite) - lens0).norm(), kStillTol);
  }
}

// Servo design target: a 10-degree step settles within ~0.2 s, with little overshoot.
TEST(NaoPlatform, TenDegreeMovesSettleInAboutAFifthOfASecond) {
  auto body = make_nao_platform();
  for (const char* group : {n::kHead, n::kRightArm}) {
    for (int joint = 0; joint < body->joint_group(group).size(); ++joint) {
      body->reset();
      Eigen::VectorXd q = body->joint_positions(group);
      // 10 deg toward the farther limit.
      const auto& g = body->joint_group(group);
      const double sign = g.upper[joint] - q[joint] > q[joint] - g.lower[joint] ? 1 : -1;
      const double target = q[joint] + sign * 10 * kDeg;
      q[joint] = target;
      body->command_positions(group, q);
      double settled_at = -1, overshoot = 0;
      for (int i = 0; i < 250; ++i) {
        body->advance(body->timestep());
        const double x = body->joint_positions(group)[joint];
        overshoot = std::max(overshoot, sign * (x - target));
        if (std::abs(x - target) > 0.5 * kDeg) {
          settled_at = -1;
        } else if (settled_at < 0) {
          settled_at = body->time();
        }
      }
      const std::string name = body->joint_group(group).joints[joint];
      EXPECT_GT(settled_at, 0) << name;
      EXPECT_LT(settled_at, 0.25) << name;
      EXPECT_LT(overshoot, 0.2 * kDeg) << name;
      EXPECT_NEAR(body->joint_positions(group)[joint], target, kServoTol) << name;
    }
  }
}

// The arm sites follow the closed-form chain of the joint readings at three arm scales; this is
// what shows the NAO sign conventions and the scale reach the model.
TEST(NaoPlatform, ArmFollowsForwardKinematics) {
  for (double s : {0.8, 1.0, 1.2}) {
    auto body = make_nao_platform(scaled(s));
    std::mt19937_64 rng(11);
    const auto& g = body->joint_group(n::kRightArm);
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd q(5);
      for (int j = 0; j < 5; ++j) {
        q[j] = std::uniform_real_distribution<>(g.lower[j], g.upper[j])(rng);
      }
      body->command_positions(n::kRightArm, q);
      body->advance(0.1);  // mid-motion is fine: FK uses the same instant's readings
      const ArmPoints a = arm_fk(s, arm_q(*body));
      EXPECT_LT((body->world().site_position(n::kShoulderSite) - a.shoulder).norm(), kFkTol);
      EXPECT_LT((body->world().site_position(n::kWristSite) - a.wrist).norm(), kFkTol)
          << "scale " << s;
      EXPECT_LT((body->world().site_position(n::kArmTipSite) - a.tip).norm(), kFkTol)
          << "scale " << s;
    }
    // Head: the lens follows yaw then pitch about the neck.
    body->command_positions(n::kHead, Eigen::Vector2d(0.7, -0.3));
    body->advance(0.05);
    const Eigen::VectorXd h = body->joint_positions(n::kHead);
    EXPECT_LT((body->world().site_position(n::kTopCameraSite) - camera_fk(h[0], h[1])).norm(),
              kFkTol);
  }
}

// Same joint angles, different arm_link_scale: the shoulder -> arm-tip distance scales exactly.
TEST(NaoPlatform, ArmLinkScaleScalesShoulderToTip) {
  auto reach = [](double s) {
    auto body = make_nao_platform(scaled(s));
    return (body->world().site_position(n::kArmTipSite) -
            body->world().site_position(n::kShoulderSite))
        .norm();
  };
  const double d1 = reach(1.0);
  std::cout << "shoulder -> arm tip at home, scale 1: " << d1 << " m\n";
  for (double s : {0.8, 1.2}) EXPECT_NEAR(reach(s) / d1, s, 1e-12);
}

TEST(NaoPlatform, ShoulderCommandMovesTheTip) {
  auto body = make_nao_platform();
  const Eigen::Vector3d tip0 = body->world().site_position(n::kArmTipSite);
  Eigen::VectorXd q = body->joint_positions(n::kRightArm);
  q[0] += 10 * kDeg;  // RShoulderPitch: the arm goes down
  body->command_positions(n::kRightArm, q);
  body->advance(0.5);
  const Eigen::Vector3d tip1 = body->world().site_position(n::kArmTipSite);
  // A 10 deg rotation about the shoulder's pitch axis moves the tip by 2 r sin(5 deg), r its
  // distance from that axis (the y axis through the shoulder).
  const Eigen::Vector3d rel = tip0 - body->world().site_position(n::kShoulderSite);
  const double r = std::hypot(rel.x(), rel.z());
  EXPECT_NEAR((tip1 - tip0).norm(), 2 * r * std::sin(5 * kDeg), 2 * r * kServoTol);
  EXPECT_LT(tip1.z(), tip0.z());
}

// A locked joint is gone from its group and held at home by its servo while the others move:
// with RElbowYaw locked, the shoulder -> wrist distance follows RElbowRoll alone, at yaw = home.
TEST(NaoPlatform, LockedJointIsHeldAtHome) {
  auto body = make_nao_platform(locked({n::kRElbowYaw}));
  const auto& g = body->joint_group(n::kRightArm);
  ASSERT_EQ(g.joints, (std::vector<std::string>{n::kRShoulderPitch, n::kRShoulderRoll,
                                                n::kRElbowRoll, n::kRWristYaw}));
  const Eigen::Vector3d tip0 = body->world().site_position(n::kArmTipSite);
  body->advance(0.5);
  EXPECT_LT((body->world().site_position(n::kArmTipSite) - tip0).norm(), kStillTol);
  body->command_positions(n::kRightArm, Eigen::Vector4d(0.5, -0.8, 1.4, 1.0));
  body->advance(1.5);
  const Eigen::VectorXd q4 = body->joint_positions(n::kRightArm);
  EXPECT_TRUE(q4.isApprox(Eigen::Vector4d(0.5, -0.8, 1.4, 1.0), kServoTol));
  Eigen::Matrix<double, 5, 1> q;
  q << q4[0], q4[1], home_rad(n::kRElbowYaw), q4[2], q4[3];
  const ArmPoints a = arm_fk(1.0, q);
  // The servo spring holds it against the motion of the others to well under a degree.
  EXPECT_LT((body->world().site_position(n::kWristSite) - a.wrist).norm(), 1e-3);
  EXPECT_LT((body->world().site_position(n::kArmTipSite) - a.tip).norm(), 1e-3);
}

TEST(NaoPlatform, TopCameraIsNaoLike) {
  auto body = make_nao_platform();
  const auto k = body->camera_intrinsics(n::kTopCamera);
  EXPECT_EQ(k.width, 320);
  EXPECT_EQ(k.height, 240);
  EXPECT_NEAR(2 * std::atan(k.cx / k.fx) / kDeg, 60.97, 0.5);  // NAO V5 top camera, horizontal
  EXPECT_NEAR(2 * std::atan(k.cy / k.fy) / kDeg, 47.64, 1e-6);
  // Head straight: the optical axis runs along +x, 1.2 deg down; a point ahead on it projects to
  // the principal point.
  body->command_positions(n::kHead, Eigen::Vector2d::Zero());
  body->advance(1.0);
  const Eigen::Vector3d lens = body->world().site_position(n::kTopCameraSite);
  // Seated, the lens is about 0.45 m above the floor.
  EXPECT_NEAR(lens.z(), 0.45, 0.01);
  const auto uv = body->world().project_to_pixels(
      n::kTopCamera, lens + Eigen::Vector3d(std::cos(1.2 * kDeg), 0, -std::sin(1.2 * kDeg)));
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR(uv->x(), k.cx, 1e-6);
  EXPECT_NEAR(uv->y(), k.cy, 1e-6);
  // Image right is the robot's right (-y).
  EXPECT_GT(body->world().project_to_pixels(n::kTopCamera, lens + Eigen::Vector3d(1, -0.1, 0))->x(),
            k.cx);
}

// Two implementations that must agree: project_to_pixels of the markers and the cup, and the
// centroid of their colour in the rendered image; the hue is what the perception layer keys on.
TEST(NaoPlatform, MarkersAndCupRenderWhereTheyProject) {
  struct Target {
    const char* what;
    Eigen::Vector3d p_W;
    double hue_lo, hue_hi, hue_expect_lo, hue_expect_hi;
    double pixel_tol;
  };
  auto body = make_nao_platform();
  const auto img = body->capture_rgb(n::kTopCamera);
  const std::vector<Target> targets = {
      {"person marker", body->world().body_position(n::kPersonMarkerBody), 180, 260, 220, 240,
       kPixelTol},
      {"cup", body->world().body_position(n::kCupBody), 0, 50, 10, 30, kPixelTol},
      // The hand and forearm pass through the green sphere and cover part of it, 0.12 m from
      // the lens: its visible blob sits a few pixels off the centre's projection.
      {"arm tip", body->world().site_position(n::kArmTipSite), 90, 150, 110, 130, kArmTipPixelTol},
  };
  for (const auto& t : targets) {
    const auto uv = body->world().project_to_pixels(n::kTopCamera, t.p_W);
    ASSERT_TRUE(uv.has_value()) << t.what;
    EXPECT_GT(uv->x(), 0);
    EXPECT_LT(uv->x(), img.width);
    EXPECT_GT(uv->y(), 0);
    EXPECT_LT(uv->y(), img.height);
    const auto blob = hue_blob(img, t.hue_lo, t.hue_hi);
    ASSERT_TRUE(blob.has_value()) << t.what;
    std::cout << t.what << " at rest: world " << t.p_W.transpose() << ", projects to "
              << uv->transpose() << " px, blob " << blob->centroid.transpose() << " ("
              << blob->count << " px, hue " << blob->mean_hue << ")\n";
    EXPECT_LT((blob->centroid - *uv).norm(), t.pixel_tol) << t.what;
    EXPECT_GT(blob->mean_hue, t.hue_expect_lo) << t.what;
    EXPECT_LT(blob->mean_hue, t.hue_expect_hi) << t.what;
  }
  // Moved elsewhere in front (and after a head turn), the blue marker still lands on its blob.
  body->command_positions(n::kHead, Eigen::Vector2d(0.1, 0.2));
  body->advance(0.5);
  const Eigen::Vector3d p(0.35, 0.05, 0.42);
  body->world().set_mocap_position(n::kPersonMarkerBody, p);
  const auto uv = body->world().project_to_pixels(n::kTopCamera, p);
  ASSERT_TRUE(uv.has_value());
  const auto blob = hue_blob(body->capture_rgb(n::kTopCamera), 180, 260);
  ASSERT_TRUE(blob.has_value());
  EXPECT_LT((blob->centroid - *uv).norm(), kPixelTol)
      << uv->transpose() << " vs " << blob->centroid.transpose();
}

}  // namespace
}  // namespace ontogeny::sim
