// The four feature maps: the detectors' values in the paper's units (closed forms), the paper's
// radii, hue wrapping, and learning versus recognising.
#include "learning/proto_objects/feature_maps.h"

#include <gtest/gtest.h>

#include "core/check.h"

namespace ontogeny::learning::proto_objects {
namespace {

constexpr double kTol = 1e-9;

perception::MotionTarget motion(double area, Eigen::Vector2d direction) {
  perception::MotionTarget m;
  m.retina_px = {10, 20};
  m.retina = {0, 0};
  m.shift_px = direction;
  m.area_px = area;
  m.direction = direction;
  return m;
}

TEST(FeatureMaps, DetectionsInThePapersUnits) {
  perception::Features f;
  // 320 x 240 = 76800 px: 768 px is 1 % of the retina.
  f.motion = {motion(768, {0, 1}), motion(768, {-1, 0}), motion(768, {0, -1}),
              motion(768, {0, 0})};  // the last: no shift measured, no observation
  perception::BrightTarget b;
  b.retina_px = b.retina = {0, 0};
  b.area_px = 7680;
  b.mean_value = 0.5;
  f.bright = {b};
  perception::ColourTarget c;
  c.retina_px = c.retina = {0, 0};
  c.mean_rgb = {0, 0, 0};
  c.mean_hue_deg = 350;
  c.mean_saturation = 0.5;
  c.area_px = 76800 * 2;  // clamped to 100
  f.colour = {c};
  perception::EdgeShape e;
  e.retina_px = e.retina = {0, 0};
  e.perimeter_px = 600;  // clamped to 500
  e.horizontal_px = 40;
  e.vertical_px = 30;
  f.edges = {e};
  const auto obs = to_observations(f, 320, 240);
  ASSERT_EQ(obs.size(), 6u);
  // Image y points down, so (0, 1) is 90 deg, (-1, 0) 180, (0, -1) 270.
  EXPECT_EQ(obs[0].kind, FeatureKind::kMotion);
  EXPECT_NEAR(obs[0].coordinates[0], 1.0, kTol);
  EXPECT_NEAR(obs[0].coordinates[1], 90.0, kTol);
  EXPECT_NEAR(obs[1].coordinates[1], 180.0, kTol);
  EXPECT_NEAR(obs[2].coordinates[1], 270.0, kTol);
  EXPECT_TRUE(obs[0].retina_px.isApprox(Eigen::Vector2d(10, 20)));
  EXPECT_EQ(obs[3].kind, FeatureKind::kBrightness);
  EXPECT_NEAR(obs[3].coordinates[0], 127.5, kTol);  // Value 0.5 of 255
  EXPECT_NEAR(obs[3].coordinates[1], 10.0, kTol);   // 7680 / 76800
  EXPECT_EQ(obs[4].kind, FeatureKind::kColour);
  EXPECT_NEAR(obs[4].coordinates[0], 175.0, kTol);  // OpenCV hue: 350 / 2
  EXPECT_NEAR(obs[4].coordinates[1], 127.5, kTol);
  EXPECT_NEAR(obs[4].coordinates[2], 100.0, kTol);
  EXPECT_EQ(obs[5].kind, FeatureKind::kEdges);
  EXPECT_TRUE(obs[5].coordinates.isApprox(Eigen::Vector3d(500, 40, 30)));
  // A fixed reference area instead of the image's: 7680 of 10000 px -> 76.8.
  FeatureMapOptions o;
  o.area_reference_px = 10000;
  EXPECT_NEAR(to_observations(f, 320, 240, o)[3].coordinates[1], 76.8, kTol);
}

TEST(FeatureMaps, ThePapersRadiiAndWrappedHue) {
  FeatureMaps maps;
  EXPECT_EQ(maps.map(FeatureKind::kMotion).radius(), 20.0);
  EXPECT_EQ(maps.map(FeatureKind::kBrightness).radius(), 25.0);
  EXPECT_EQ(maps.map(FeatureKind::kColour).radius(), 25.0);
  EXPECT_EQ(maps.map(FeatureKind::kEdges).radius(), 20.0);
  // Hue 178 and 2 (OpenCV units) are 4 apart across red's wrap: one field. Direction 355 and 5
  // likewise on the motion map.
  const auto red1 = maps.learn({FeatureKind::kColour, Eigen::Vector3d(178, 200, 3), {0, 0}});
  const auto red2 = maps.learn({FeatureKind::kColour, Eigen::Vector3d(2, 200, 3), {5, 5}});
  EXPECT_EQ(red1.feature, red2.feature);
  EXPECT_TRUE(red2.retina_px.isApprox(Eigen::Vector2d(5, 5)));
  const auto m1 = maps.learn({FeatureKind::kMotion, Eigen::Vector2d(2, 355), {0, 0}});
  const auto m2 = maps.learn({FeatureKind::kMotion, Eigen::Vector2d(2, 5), {0, 0}});
  EXPECT_EQ(m1.feature, m2.feature);
  // Edges 21 apart on one axis (radius 20): two fields.
  const auto e1 = maps.learn({FeatureKind::kEdges, Eigen::Vector3d(100, 30, 30), {0, 0}});
  const auto e2 = maps.learn({FeatureKind::kEdges, Eigen::Vector3d(121, 30, 30), {0, 0}});
  EXPECT_NE(e1.feature, e2.feature);
  EXPECT_EQ(maps.size(), 4);
}

TEST(FeatureMaps, RecognisingFindsButNeverCreates) {
  FeatureMaps maps;
  maps.learn({FeatureKind::kBrightness, Eigen::Vector2d(250, 5), {0, 0}});
  const std::vector<FeatureObservation> seen = {
      {FeatureKind::kBrightness, Eigen::Vector2d(240, 8), {1, 1}},   // 10.4 away: the field
      {FeatureKind::kBrightness, Eigen::Vector2d(100, 8), {2, 2}}};  // unlike anything
  const auto found = maps.recognise_all(seen);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].feature, (FeatureId{FeatureKind::kBrightness, 0}));
  EXPECT_EQ(maps.size(), 1);
  EXPECT_THROW(maps.learn({FeatureKind::kEdges, Eigen::Vector2d(1, 2), {0, 0}}),
               core::InternalError);  // the edges map is 3-D
}

}  // namespace
}  // namespace ontogeny::learning::proto_objects
