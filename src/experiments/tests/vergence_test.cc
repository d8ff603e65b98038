// Binocular fixation (learning/saccades/vergence.h) on the iCub platform's two eye cameras.
#include "learning/saccades/vergence.h"

#include <gtest/gtest.h>

#include <cmath>

#include "perception/color_blobs.h"
#include "sim/icub_platform.h"

namespace ontogeny::learning::saccades {
namespace {

namespace n = sim::icub_names;
constexpr double kRed[] = {345.0, 15.0};

// The red ball's horizontal offset from the centre of `camera`'s image, pixels.
std::optional<double> ball_offset(sim::MujocoBody& body, const char* camera) {
  const body::ImageRGB img = body.capture_rgb(camera);
  const auto blobs = perception::find_color_blobs(img, {kRed[0], kRed[1], 0.5, 1.0, 0.3, 1.0}, 5);
  if (blobs.empty()) return std::nullopt;
  return blobs.front().centroid.x() + 0.5 - body.camera_intrinsics(camera).cx;
}

// A toy straight ahead at eye height at 0.30, 0.45 and 0.60 m, fixated by the left eye alone
// (version = -atan(b/2 / d)): after binocular fixation both eyes see it within 2 px of their
// centres, the vergence is within 0.5 deg of 2 atan(b/2 / d), and the left eye's view of it moved
// by at most 1 px.
TEST(Vergence, ConvergesOnAToyStraightAheadAtThreeDistances) {
  for (const double d : {0.30, 0.45, 0.60}) {
    auto body = sim::make_icub_platform();
    body->world().set_joint_positions(n::kNeck, Eigen::Vector3d::Zero());
    const Eigen::Vector3d eye = body->world().site_position(n::kLeftEyeSite);
    const Eigen::Vector3d toy(eye.x() + d, 0.0, eye.z());
    body->world().set_mocap_position(n::kToyBodies[0], toy);
    const double half = sim::kIcubEyeBaseline / 2.0;
    body->world().set_joint_positions(n::kEyes, Eigen::Vector3d(0.0, -std::atan(half / d), 0.0));
    body->advance(0.1);
    const auto left_before = body->world().project_to_pixels(n::kLeftCamera, toy);
    const VergenceResult r =
        converge_eyes(*body, [&] { return ball_offset(*body, n::kRightCamera); });
    EXPECT_TRUE(r.converged) << d << " m: offset " << r.offset_px;
    EXPECT_LE(r.iterations, 8);
    EXPECT_NEAR(r.vergence, 2.0 * std::atan(half / d), 0.5 * M_PI / 180.0) << d << " m";
    for (const char* cam : {n::kLeftCamera, n::kRightCamera}) {
      const auto uv = body->world().project_to_pixels(cam, toy);
      EXPECT_NEAR(uv->x(), body->camera_intrinsics(cam).cx, 2.0) << cam << " at " << d << " m";
    }
    const auto left_after = body->world().project_to_pixels(n::kLeftCamera, toy);
    EXPECT_LE((*left_after - *left_before).norm(), 1.0) << d << " m";
  }
}

TEST(Vergence, ALostTargetIsAFailureAndOptionsAreChecked) {
  auto body = sim::make_icub_platform();
  const VergenceResult r = converge_eyes(*body, [] { return std::optional<double>(); });
  EXPECT_FALSE(r.converged);
  EXPECT_TRUE(std::isnan(r.offset_px));
  VergenceOptions o;
  o.min_gain = 0.0;
  EXPECT_FALSE(o.validate().empty());
}

}  // namespace
}  // namespace ontogeny::learning::saccades
