#include "perception/range_image.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>

#include "core/check.h"
#include "perception/tests/range_scene.h"

namespace ontogeny::perception {
namespace {

using namespace range_scene;  // NOLINT: the scene helpers

TEST(RangeImage, BackProjectionUsesPixelCentres) {
  const body::CameraIntrinsics c = sr4000();
  EXPECT_TRUE(back_project(c, 87.5, 71.5, 2.0).isApprox(Eigen::Vector3d(0, 0, 2.0)));
  const Eigen::Vector3d p = back_project(c, 87.5 + c.fx * 0.1, 71.5, 1.0);
  EXPECT_NEAR(p.x(), 0.1, 1e-12);
}

// Two boxes on the black table seen from above: two clouds, centred on the boxes' tops.
TEST(RangeImage, TwoBoxesGiveTwoCloudsWithTheRightCentroids) {
  Scene scene;
  scene.boxes = {box_at(-0.10, 0.05), box_at(0.12, -0.06, 0.08, 0.07)};
  const RangeSegmentation seg =
      segment_range_image(scene.render(sr4000(), kOverhead), sr4000(), kOverhead, over_table());
  ASSERT_EQ(seg.objects.size(), 2u);
  // Largest first: the 10 cm box covers more pixels than the 8 cm one.
  const ObjectCloud& a = seg.objects[0];
  const ObjectCloud& b = seg.objects[1];
  EXPECT_NEAR(a.centroid_R.x(), -0.10, 0.005);
  EXPECT_NEAR(a.centroid_R.y(), 0.05, 0.005);
  EXPECT_NEAR(a.centroid_R.z(), 0.05, 0.005);
  EXPECT_NEAR(b.centroid_R.x(), 0.12, 0.005);
  EXPECT_NEAR(b.centroid_R.y(), -0.06, 0.005);
  EXPECT_NEAR(b.centroid_R.z(), 0.07, 0.005);
  // Every point lies on its box (the table is dark and under the region of interest).
  for (int k = 0; k < 2; ++k) {
    for (const auto& p : seg.objects[k].points_R) {
      ASSERT_LT(std::abs(scene.boxes[k].distance_to_surface(p)), kExactSurface);
    }
  }
  EXPECT_GT(seg.outside_roi + seg.dark, 0);
  EXPECT_GT(seg.boundary, 0);
  // Labels agree with the clouds.
  for (int k = 0; k < 2; ++k) {
    for (const auto& px : seg.objects[k].pixels) EXPECT_EQ(seg.labels[px.y() * 176 + px.x()], k);
  }
}

// From the top right at an angle (the paper's camera placement) the frames must still agree.
// Without the filters every point lies on its box (the exact check of back-projection and
// pose); with them, points move where a 5x5 window spans two faces (near the edges, a good
// share of a small object seen at 1.2 m), by millimetres.
TEST(RangeImage, TiltedCameraPutsPointsOnTheBoxesInTheRobotFrame) {
  Scene scene;
  scene.boxes = {box_at(-0.05, 0.08), box_at(0.10, -0.05)};
  const Eigen::Isometry3d X_RC = look_at({0.5, -0.6, 0.9}, {0.0, 0.0, 0.0});
  const RangeFrame f = scene.render(sr4000(), X_RC);
  RangeSegmentationOptions unfiltered = over_table();
  unfiltered.median_window = unfiltered.gaussian_window = 1;
  for (const auto& options : {unfiltered, over_table()}) {
    const bool filtered = options.median_window > 1;
    const RangeSegmentation seg = segment_range_image(f, sr4000(), X_RC, options);
    ASSERT_EQ(seg.objects.size(), 2u);
    for (const ObjectCloud& o : seg.objects) {
      const int k = o.centroid_R.x() < 0 ? 0 : 1;
      std::vector<double> d;
      for (const auto& p : o.points_R) d.push_back(std::abs(scene.boxes[k].distance_to_surface(p)));
      std::sort(d.begin(), d.end());
      const double p50 = d[d.size() / 2], worst = d.back();
      if (filtered) {
        EXPECT_LT(p50, 0.002) << "box " << k;
        EXPECT_LT(worst, 0.01) << "box " << k;
      } else {
        EXPECT_LT(worst, kExactSurface) << "box " << k;
      }
      const Eigen::Vector3d c = 0.5 * (scene.boxes[k].lo + scene.boxes[k].hi);
      EXPECT_LT((o.centroid_R.head<2>() - c.head<2>()).norm(), 0.03) << "box " << k;
    }
  }
}

TEST(RangeImage, LowConfidenceAndDarkPixelsAreRemoved) {
  Scene scene;
  scene.boxes = {box_at(-0.10, 0.05), box_at(0.12, -0.06)};
  scene.boxes[1].amplitude = 0.05f;  // a black box: all dark pixels
  std::vector<int> owner;
  RangeFrame f = scene.render(sr4000(), kOverhead, &owner);
  // Low confidence over the left half of the image.
  int low_on_box = 0;
  for (int v = 0; v < 144; ++v) {
    for (int u = 0; u < 60; ++u) {
      f.confidence[v * 176 + u] = 0.1f;
      low_on_box += owner[v * 176 + u] == 0;
    }
  }
  ASSERT_GT(low_on_box, 50);  // the confidence patch covers part of box 0
  const RangeSegmentation seg = segment_range_image(f, sr4000(), kOverhead, over_table());
  EXPECT_EQ(seg.low_confidence, 60 * 144);
  ASSERT_EQ(seg.objects.size(), 1u);  // the black box is gone
  for (const auto& px : seg.objects[0].pixels) {
    EXPECT_GE(px.x(), 60);
    EXPECT_EQ(owner[px.y() * 176 + px.x()], 0);
  }
  int black_box_pixels = 0;
  for (int v = 0; v < 144; ++v) {
    for (int u = 60; u < 176; ++u) black_box_pixels += owner[v * 176 + u] == 1;
  }
  EXPECT_GE(seg.dark, black_box_pixels);
}

// Objects closer than 2 cm are one component; further apart, two.
TEST(RangeImage, ComponentsSplitAtGapsAboveTwoCentimetres) {
  for (const auto& [gap, expected] : {std::pair{0.01, 1u}, std::pair{0.035, 2u}}) {
    Scene scene;
    scene.boxes = {box_at(-0.05 - gap / 2, 0.0), box_at(0.05 + gap / 2, 0.0)};
    const RangeSegmentation seg =
        segment_range_image(scene.render(sr4000(), kOverhead), sr4000(), kOverhead, over_table());
    EXPECT_EQ(seg.objects.size(), expected) << "gap " << gap;
  }
}

TEST(RangeImage, SpecksBelowMinPixelsAreDropped) {
  Scene scene;
  scene.boxes = {box_at(-0.10, 0.05), box_at(0.15, 0.1, 0.015, 0.03)};  // a 1.5 cm block
  const RangeSegmentation seg =
      segment_range_image(scene.render(sr4000(), kOverhead), sr4000(), kOverhead, over_table());
  EXPECT_EQ(seg.objects.size(), 1u);
  EXPECT_GT(seg.small_component, 0);
}

// With 1 cm depth noise (the SR-4000's accuracy) the filters tighten the top face: its height
// spread falls well below the noise, and the centroid stays on the box.
TEST(RangeImage, MedianAndGaussianFiltersReduceDepthNoise) {
  Scene scene;
  scene.boxes = {box_at(0.0, 0.0, 0.16, 0.05)};
  RangeFrame f = scene.render(sr4000(), kOverhead);
  std::mt19937_64 rng(4);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  for (float& z : f.depth.metres) {
    if (z > 0) z += noise(rng);
  }
  auto spread = [](const ObjectCloud& o) {
    double s = 0, s2 = 0;
    for (const auto& p : o.points_R) {
      s += p.z();
      s2 += p.z() * p.z();
    }
    const double m = s / o.size();
    return std::sqrt(s2 / o.size() - m * m);
  };
  RangeSegmentationOptions raw = over_table();
  raw.median_window = raw.gaussian_window = 1;
  raw.region_of_interest.min().z() = 0.02;  // well above the table's noisy returns
  RangeSegmentationOptions filtered = raw;
  filtered.median_window = filtered.gaussian_window = 5;
  const RangeSegmentation a = segment_range_image(f, sr4000(), kOverhead, raw);
  const RangeSegmentation b = segment_range_image(f, sr4000(), kOverhead, filtered);
  ASSERT_EQ(a.objects.size(), 1u);
  ASSERT_EQ(b.objects.size(), 1u);
  EXPECT_GT(spread(a.objects[0]), 0.008);
  EXPECT_LT(spread(b.objects[0]), 0.4 * spread(a.objects[0]));
  EXPECT_NEAR(b.objects[0].centroid_R.z(), 0.05, 0.005);
  EXPECT_NEAR(b.objects[0].centroid_R.x(), 0.0, 0.005);
}

// A bar 3 cm in front of a wall, joined to it at the top (a mug's handle in front of its body):
// one object with a depth edge inside it. The 5x5 filters must not pull the bar's pixels back
// towards the wall (which turns a handle into a sheet spanning the gap). Noise-free depths, so
// the oracle is the bar's own surface; a window over the whole object is the contrast.
TEST(RangeImage, FiltersKeepAPartInFrontOfTheBodyOnItsOwnSurface) {
  Scene scene;
  const Box wall{{-0.05, 0.0, 0.0}, {0.05, 0.1, 0.1}};
  const Box bar{{-0.0075, -0.045, 0.0}, {0.0075, -0.03, 0.08}};
  const Box joint{{-0.0075, -0.03, 0.065}, {0.0075, 0.0, 0.08}};
  scene.boxes = {wall, bar, joint};
  const Eigen::Isometry3d X_RC = look_at({0.0, -0.8, 0.7}, {0.0, 0.0, 0.05});
  std::vector<int> owner;
  const RangeFrame f = scene.render(sr4000(), X_RC, &owner);
  // The share of the bar's points pulled more than 5 mm off the bar's surface.
  auto pulled_off = [&](double edge_depth) {
    RangeSegmentationOptions o = over_table();
    o.edge_depth = edge_depth;
    const RangeSegmentation seg = segment_range_image(f, sr4000(), X_RC, o);
    EXPECT_EQ(seg.objects.size(), 1u);
    int on_bar = 0, off = 0;
    const ObjectCloud& cloud = seg.objects.at(0);
    for (int i = 0; i < cloud.size(); ++i) {
      if (owner[cloud.pixels[i].y() * 176 + cloud.pixels[i].x()] != 1) continue;
      ++on_bar;
      off += std::abs(bar.distance_to_surface(cloud.points_R[i])) > 0.005 ? 1 : 0;
    }
    EXPECT_GT(on_bar, 20);
    return static_cast<double>(off) / std::max(1, on_bar);
  };
  const double edge_aware = pulled_off(0.02), whole_window = pulled_off(10.0);
  std::printf("bar points pulled off the bar: %.3f edge-aware, %.3f whole window\n", edge_aware,
              whole_window);
  EXPECT_EQ(edge_aware, 0.0);
  EXPECT_GT(whole_window, 0.1);
}

TEST(RangeImage, RejectsMismatchedChannelsAndBadOptions) {
  RangeFrame f;
  f.depth.width = 176;
  f.depth.height = 144;
  f.depth.metres.assign(176 * 144, 1.0f);
  f.confidence.assign(10, 1.0f);
  try {
    segment_range_image(f, sr4000(), kOverhead, over_table());
    FAIL();
  } catch (const core::InternalError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(
                              "segment_range_image: confidence has 10 values, expected 25344"));
  }
  RangeSegmentationOptions o = over_table();
  o.median_window = 4;
  EXPECT_EQ(o.validate(), "RangeSegmentationOptions: median_window must be odd and >= 1, got 4");
  o = over_table();
  o.edge_depth = 0.0;
  EXPECT_EQ(o.validate(), "RangeSegmentationOptions: edge_depth must be > 0 metres, got 0.000000");
  EXPECT_EQ(RangeSegmentationOptions{}.validate(),
            "RangeSegmentationOptions: region_of_interest must be a finite box with min < max on "
            "every axis");
  // A dropped frame is an expected outcome: no objects, no error.
  EXPECT_TRUE(segment_range_image(RangeFrame{}, sr4000(), kOverhead, over_table()).objects.empty());
}

}  // namespace
}  // namespace ontogeny::perception
