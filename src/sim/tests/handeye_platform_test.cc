// The hand-eye platform against closed forms: servo targets, planar forward kinematics, camera
// projection vs rendered pixels, touch, depth; plus the conformance kit at two morphologies.

#include "sim/handeye_platform.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/check.h"
#include "sim/model_template.h"
#include "sim/testing/conformance.h"

namespace ontogeny::sim {
namespace {

namespace n = handeye_names;
using ::testing::HasSubstr;

constexpr double kDeg = M_PI / 180.0;
constexpr double kServoTol = 2e-3;  // rad, a settled servo vs its set-point
constexpr double kFkTol = 1e-9;     // m, site vs closed-form forward kinematics (same qpos)
constexpr double kPixelTol = 2.0;   // px, projection vs centroid of rendered green pixels
constexpr double kDepthTol = 2e-3;  // m, rendered depth vs closed form

testing::ConformanceExpectations handeye_expectations() {
  testing::ConformanceExpectations e;
  e.groups = {{n::kLeftArm, 2}, {n::kRightArm, 2}, {n::kEye, 2}};
  e.cameras = {n::kEyeCamera};
  e.touch_sensors = {n::kLeftTouch, n::kRightTouch};
  e.frames = {n::kLeftFingertipSite, n::kRightFingertipSite};
  return e;
}

HandEyePlatformParams changed_morphology() {
  HandEyePlatformParams p;
  p.forearm_length *= 1.3;
  p.camera_height *= 1.2;
  return p;
}

ONTOGENY_SIM_CONFORMANCE(HandEyeDefault, handeye_expectations(),
                         [] { return make_handeye_platform(); })
ONTOGENY_SIM_CONFORMANCE(HandEyeLongForearmHighCamera, handeye_expectations(),
                         [] { return make_handeye_platform(changed_morphology()); })

// Planar forward kinematics of the platform (models/handeye/platform.xml): for both arms a
// positive angle turns toward the midline, m = +1 (left) / -1 (right).
Eigen::Vector3d fingertip_fk(const HandEyePlatformParams& p, bool left, const Eigen::Vector2d& q) {
  const double m = left ? 1.0 : -1.0;
  const double x0 = (left ? -0.5 : 0.5) * p.arm_separation;
  return {x0 + m * (p.upper_arm_length * std::sin(q[0]) + p.forearm_length * std::sin(q[0] + q[1])),
          p.upper_arm_length * std::cos(q[0]) + p.forearm_length * std::cos(q[0] + q[1]),
          kHandEyeMarkerHeight};
}

// Centroid (pixel-centre convention) of clearly green pixels within `radius` of `around`.
std::optional<Eigen::Vector2d> green_centroid(const body::ImageRGB& img,
                                              const Eigen::Vector2d& around, double radius,
                                              int* count) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  *count = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const auto* px = img.at(x, y);
      const bool green = px[1] > 120 && px[0] < 0.5 * px[1] && px[2] < 0.5 * px[1];
      const Eigen::Vector2d c(x + 0.5, y + 0.5);
      if (green && (c - around).norm() < radius) {
        sum += c;
        ++*count;
      }
    }
  }
  if (*count == 0) return std::nullopt;
  return sum / *count;
}

TEST(HandEyePlatform, ValidateNamesTheField) {
  HandEyePlatformParams p;
  EXPECT_EQ(p.validate(), "");
  p.forearm_length = -1;
  EXPECT_THAT(p.validate(), HasSubstr("forearm_length"));
  EXPECT_THROW(make_handeye_platform(p), core::InternalError);  // the caller's bug
}

TEST(HandEyePlatform, TemplateHasExactlyThePlaceholdersWeFill) {
  // A misspelt placeholder in the template must fail loudly, naming it.
  EXPECT_THAT(
      [] {
        try {
          render_model_template(models_dir() / "handeye" / "platform.xml",
                                {{"upper_arm_length", "1"}});
        } catch (const ModelError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("has no value"));
}

TEST(HandEyePlatform, JointLimitsAndServoRangesAgree) {
  auto body = make_handeye_platform();
  const auto& left = body->joint_group(n::kLeftArm);
  EXPECT_NEAR(left.lower[0], -75 * kDeg, 1e-12);
  EXPECT_NEAR(left.upper[0], 75 * kDeg, 1e-12);
  EXPECT_NEAR(left.lower[1], 0, 1e-12);
  EXPECT_NEAR(left.upper[1], 135 * kDeg, 1e-12);
  const auto& eye = body->joint_group(n::kEye);
  EXPECT_NEAR(eye.upper[0], 35 * kDeg, 1e-12);
  EXPECT_NEAR(eye.upper[1], 20 * kDeg, 1e-12);
  // Commanding past the limits ends at the limits (ctrlrange agrees with the joint range).
  body->command_positions(n::kLeftArm, Eigen::Vector2d(-3, 3));
  body->command_positions(n::kEye, Eigen::Vector2d(1, -1));
  body->advance(3.0);
  EXPECT_NEAR(body->joint_positions(n::kLeftArm)[0], -75 * kDeg, kServoTol);
  EXPECT_NEAR(body->joint_positions(n::kLeftArm)[1], 135 * kDeg, kServoTol);
  EXPECT_NEAR(body->joint_positions(n::kEye)[0], 35 * kDeg, kServoTol);
  EXPECT_NEAR(body->joint_positions(n::kEye)[1], -20 * kDeg, kServoTol);
}

TEST(HandEyePlatform, JointsReachCommandedPositions) {
  auto body = make_handeye_platform();
  body->command_positions(n::kLeftArm, Eigen::Vector2d(0.3, 1.1));
  body->command_positions(n::kRightArm, Eigen::Vector2d(-0.4, 0.2));
  body->command_positions(n::kEye, Eigen::Vector2d(0.1, -0.05));
  body->advance(2.5);
  EXPECT_TRUE(body->joint_positions(n::kLeftArm).isApprox(Eigen::Vector2d(0.3, 1.1), kServoTol));
  EXPECT_NEAR(body->joint_positions(n::kRightArm)[0], -0.4, kServoTol);
  EXPECT_NEAR(body->joint_positions(n::kRightArm)[1], 0.2, kServoTol);
  EXPECT_NEAR(body->joint_positions(n::kEye)[0], 0.1, kServoTol);
  EXPECT_NEAR(body->joint_positions(n::kEye)[1], -0.05, kServoTol);
}

// Servo design targets (platform.xml): a 90-degree arm move settles within 1 s with little
// overshoot; a 10-degree saccade within 0.15 s.
TEST(HandEyePlatform, ServoResponseTimes) {
  auto settle = [](MujocoBody& body, const char* group, int joint, double target, double band,
                   double* overshoot) {
    Eigen::VectorXd q = body.joint_positions(group);
    const double start = q[joint];
    q[joint] = target;
    body.command_positions(group, q);
    double settled_at = -1, t0 = body.time();
    *overshoot = 0;
    for (int i = 0; i < 600; ++i) {
      body.advance(body.timestep());
      const double x = body.joint_positions(group)[joint];
      *overshoot = std::max(*overshoot, (x - target) * (target > start ? 1 : -1));
      if (std::abs(x - target) > band)
        settled_at = -1;
      else if (settled_at < 0)
        settled_at = body.time() - t0;
    }
    return settled_at;
  };
  auto body = make_handeye_platform();
  double overshoot = 0;
  const double arm_t = settle(*body, n::kLeftArm, 1, 90 * kDeg, 2 * kDeg, &overshoot);
  EXPECT_GT(arm_t, 0);
  EXPECT_LT(arm_t, 1.0);
  EXPECT_LT(overshoot, 3 * kDeg);
  RecordProperty("arm_90deg_settle_s", std::to_string(arm_t));
  const double eye_t = settle(*body, n::kEye, 0, 10 * kDeg, 0.5 * kDeg, &overshoot);
  EXPECT_GT(eye_t, 0);
  EXPECT_LT(eye_t, 0.15);
  EXPECT_LT(overshoot, 0.5 * kDeg);
  RecordProperty("eye_10deg_settle_s", std::to_string(eye_t));
  std::cout << "arm 90 deg settles (2 deg band) in " << arm_t << " s; eye 10 deg (0.5 deg band) in "
            << eye_t << " s\n";
}

// The fingertip sites follow planar forward kinematics of the joint readings, at two
// morphologies: this is what shows the template parameters reach the model.
TEST(HandEyePlatform, FingertipsFollowForwardKinematics) {
  for (const HandEyePlatformParams& p : {HandEyePlatformParams{}, changed_morphology()}) {
    auto body = make_handeye_platform(p);
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 4; ++trial) {
      for (const char* arm : {n::kLeftArm, n::kRightArm}) {
        const auto& g = body->joint_group(arm);
        Eigen::Vector2d q;
        for (int j = 0; j < 2; ++j)
          q[j] = std::uniform_real_distribution<>(g.lower[j], g.upper[j])(rng);
        body->command_positions(arm, q);
      }
      body->advance(0.3);  // mid-motion is fine: FK uses the same instant's readings
      const Eigen::Vector2d ql = body->joint_positions(n::kLeftArm);
      const Eigen::Vector2d qr = body->joint_positions(n::kRightArm);
      EXPECT_TRUE(body->world()
                      .site_position(n::kLeftFingertipSite)
                      .isApprox(fingertip_fk(p, true, ql), kFkTol))
          << body->world().site_position(n::kLeftFingertipSite).transpose() << " vs "
          << fingertip_fk(p, true, ql).transpose();
      EXPECT_LT(
          (body->world().site_position(n::kRightFingertipSite) - fingertip_fk(p, false, qr)).norm(),
          kFkTol);
    }
  }
}

// Two implementations that must agree: the pinhole projection of the fingertip and the centroid
// of the green blob the renderer draws there; looking straight down and after a pan/tilt.
TEST(HandEyePlatform, ProjectionMatchesRenderedFingertip) {
  auto body = make_handeye_platform();
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> poses = {
      {{0.0, 0.0}, {0.0, 0.0}}, {{-0.6, 1.2}, {0.5, 0.3}}, {{0.7, 1.0}, {-0.7, 2.0}}};
  const std::vector<Eigen::Vector2d> gazes = {{0, 0}, {0, 0}, {8 * kDeg, -5 * kDeg}};
  for (std::size_t i = 0; i < poses.size(); ++i) {
    body->command_positions(n::kLeftArm, poses[i].first);
    body->command_positions(n::kRightArm, poses[i].second);
    body->command_positions(n::kEye, gazes[i]);
    body->advance(2.0);
    const auto img = body->capture_rgb(n::kEyeCamera);
    for (const char* site : {n::kLeftFingertipSite, n::kRightFingertipSite}) {
      const auto uv =
          body->world().project_to_pixels(n::kEyeCamera, body->world().site_position(site));
      ASSERT_TRUE(uv.has_value());
      int count = 0;
      const auto c = green_centroid(img, *uv, 15, &count);
      ASSERT_TRUE(c.has_value()) << site << " pose " << i << " at " << uv->transpose();
      EXPECT_LT((*c - *uv).norm(), kPixelTol) << site << " pose " << i << ": projected "
                                              << uv->transpose() << ", blob " << c->transpose();
      EXPECT_GT(count, 15);  // a disc of radius ~4 px
    }
  }
  // Behind the camera: no pixel.
  EXPECT_FALSE(
      body->world().project_to_pixels(n::kEyeCamera, Eigen::Vector3d(0, 0.2, 5)).has_value());
}

TEST(HandEyePlatform, ColoursAreWhiteTableAndGreenFingertip) {
  auto body = make_handeye_platform();
  const auto img = body->capture_rgb(n::kEyeCamera);
  const auto* centre = img.at(img.width / 2, img.height / 2);  // table at (0, 0.2)
  for (int k = 0; k < 3; ++k) EXPECT_GT(centre[k], 230) << "channel " << k;
  const auto uv = *body->world().project_to_pixels(
      n::kEyeCamera, body->world().site_position(n::kLeftFingertipSite));
  const auto* g = img.at(static_cast<int>(uv.x()), static_cast<int>(uv.y()));
  EXPECT_GT(g[1], 180);
  EXPECT_LT(g[0], 60);
  EXPECT_LT(g[2], 60);
}

TEST(HandEyePlatform, TouchFiresOnlyWhenProbeMeetsObject) {
  const HandEyePlatformParams p;
  auto sweep = [&](const Eigen::Vector3d& object_at, bool* contact) {
    auto body = make_handeye_platform(p);
    body->world().set_mocap_position(n::kObjectBodies[0], object_at);
    body->command_positions(n::kLeftArm, Eigen::Vector2d(-0.3, 0));
    body->advance(1.5);
    double peak = 0;
    *contact = false;
    body->command_positions(n::kLeftArm, Eigen::Vector2d(0.6, 0));
    for (int i = 0; i < 150; ++i) {
      body->advance(body->control_period());
      peak = std::max(peak, body->touch(n::kLeftTouch));
      *contact = *contact || body->world().in_contact(n::kLeftProbeGeom, n::kObjectGeoms[0]);
      EXPECT_EQ(body->touch(n::kRightTouch), 0.0);
    }
    return peak;
  };
  // On the probe's arc (radius L1 + L2 about the shoulder, at shoulder angle 0.3 rad).
  const double r = p.upper_arm_length + p.forearm_length;
  const Eigen::Vector3d on_path(-0.5 * p.arm_separation + r * std::sin(0.3), r * std::cos(0.3),
                                0.03);
  bool contact = false;
  EXPECT_GT(sweep(on_path, &contact), 0.0);
  EXPECT_TRUE(contact);
  // 0.1 m inside the arc: the sweep passes it by.
  const Eigen::Vector3d off_path(-0.5 * p.arm_separation + (r - 0.1) * std::sin(0.3),
                                 (r - 0.1) * std::cos(0.3), 0.03);
  EXPECT_EQ(sweep(off_path, &contact), 0.0);
  EXPECT_FALSE(contact);
}

TEST(HandEyePlatform, TableDepthAtImageCentreIsCameraHeight) {
  for (const HandEyePlatformParams& p : {HandEyePlatformParams{}, changed_morphology()}) {
    auto body = make_handeye_platform(p);
    const auto depth = body->capture_depth(n::kEyeCamera);
    const int cx = depth.width / 2, cy = depth.height / 2;
    // Four pixels around the principal point all see the table top (z = 0) straight below.
    for (int dy = -1; dy <= 0; ++dy) {
      for (int dx = -1; dx <= 0; ++dx) {
        EXPECT_NEAR(depth.metres[(cy + dy) * depth.width + cx + dx], p.camera_height, kDepthTol);
      }
    }
  }
}

// The reachable fingertip workspace of both arms (joint-range grid, marker height) seen by the
// eye at pan = tilt = 0; prints the pixel bounding box.
TEST(HandEyePlatform, WorkspaceInView) {
  const HandEyePlatformParams p;
  auto body = make_handeye_platform(p);
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  int inside = 0, total = 0;
  for (bool left : {true, false}) {
    for (int i = 0; i <= 30; ++i) {
      for (int j = 0; j <= 30; ++j) {
        const Eigen::Vector2d q(-75 * kDeg + i * 150 * kDeg / 30, j * 135 * kDeg / 30);
        const auto uv = *body->world().project_to_pixels(n::kEyeCamera, fingertip_fk(p, left, q));
        lo = lo.cwiseMin(uv);
        hi = hi.cwiseMax(uv);
        ++total;
        inside += uv.x() >= 0 && uv.x() <= p.image_width && uv.y() >= 0 && uv.y() <= p.image_height;
      }
    }
  }
  std::cout << "fingertip workspace in the eye image: x " << lo.x() << " .. " << hi.x() << ", y "
            << lo.y() << " .. " << hi.y() << " px (image " << p.image_width << "x" << p.image_height
            << "); " << inside << "/" << total << " samples inside\n";
  EXPECT_GE(lo.y(), 0);
  EXPECT_LE(hi.y(), p.image_height);
  // At the default camera height the whole workspace is in view (paper 001 Sec. 4.1.1).
  EXPECT_EQ(inside, total);
}

}  // namespace
}  // namespace ontogeny::sim
