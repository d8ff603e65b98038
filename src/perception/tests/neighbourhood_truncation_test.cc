#include "perception/neighbourhood_truncation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "perception/tests/range_scene.h"

namespace ontogeny::perception {
namespace {

using namespace range_scene;  // NOLINT: the scene helpers

constexpr double kDelta = 0.02;  // m: the neighbourhood, the classifier's default delta
// m: how far an oracle's boundary may be off, a pixel (4.8 mm at 1.2 m) and the disc's rounding.
constexpr double kPixelMargin = 0.007;

struct Seen {
  RangeFrame frame;
  RangeSegmentation seg;
  NeighbourhoodTruncation flags;  // of object 0, the largest
};

Seen look(const Scene& scene, double radius = kDelta) {
  Seen s;
  s.frame = scene.render(sr4000(), kOverhead);
  s.seg = segment_range_image(s.frame, sr4000(), kOverhead, over_table());
  TruncationOptions o;
  o.radius = radius;
  if (!s.seg.objects.empty()) {
    s.flags = truncated_neighbourhoods(s.frame, sr4000(), kOverhead, s.seg, 0, o);
  }
  return s;
}

// Horizontal distance from p to the outline of the axis-aligned square of half-size h about the
// origin, p inside it.
double to_outline(const Eigen::Vector3d& p, double h) {
  return std::min(h - std::abs(p.x()), h - std::abs(p.y()));
}

// Seen from above, a box's top ends at its silhouette against a table 5 cm below: farther than
// the top and than delta, so no point's neighbourhood counts as cut off.
TEST(NeighbourhoodTruncation, ASilhouetteAgainstTheFartherTableCutsNothing) {
  Scene scene;
  scene.boxes = {box_at(0.0, 0.0, 0.10, 0.05)};
  const Seen s = look(scene);
  ASSERT_EQ(s.seg.objects.size(), 1u);
  EXPECT_EQ(s.flags.count(), 0);
}

// A box 1 cm tall: the table readings the segmentation removed lie within delta of every top
// point nearer its outline than sqrt(delta^2 - h^2), and only of those.
TEST(NeighbourhoodTruncation, TheTableCutReachesABandAroundALowObject) {
  const double h = 0.01;
  Scene scene;
  scene.boxes = {box_at(0.0, 0.0, 0.10, h)};
  const Seen s = look(scene);
  ASSERT_EQ(s.seg.objects.size(), 1u);
  const double band = std::sqrt(kDelta * kDelta - h * h);
  int inside = 0, outside = 0;
  for (std::size_t k = 0; k < s.flags.cut.size(); ++k) {
    const double e = to_outline(s.seg.objects[0].points_R[k], 0.05);
    EXPECT_FALSE(s.flags.occluded[k]) << "point " << k;
    if (e < band - kPixelMargin) {
      EXPECT_TRUE(s.flags.cut[k]) << "point " << k << " " << e << " m inside the outline";
      ++inside;
    } else if (e > band + kPixelMargin) {
      EXPECT_FALSE(s.flags.cut[k]) << "point " << k << " " << e << " m inside the outline";
      ++outside;
    }
  }
  EXPECT_GT(inside, 50);  // both sides of the band were tested
  EXPECT_GT(outside, 50);
}

// A 1.5 cm bar 7 cm over a wide box's top hides the top under it: the top points within delta of
// the bar's shadow (in the image: within the neighbourhood's disc) are occluded, the others and
// the bar's own points are not, and nothing is cut (the bar is 7 cm away, the table 3 cm below).
// The shadow splits the top into two objects, one each side.
TEST(NeighbourhoodTruncation, ANearerBarOccludesABandOfTheSurfaceBehindIt) {
  Scene scene;
  scene.boxes = {box_at(0.0, 0.0, 0.20, 0.03),
                 {{-0.0075, -0.09, 0.10}, {0.0075, 0.09, 0.12}, 0.8f}};
  const RangeFrame frame = scene.render(sr4000(), kOverhead);
  const RangeSegmentation seg = segment_range_image(frame, sr4000(), kOverhead, over_table());
  ASSERT_EQ(seg.objects.size(), 3u);
  const double camera_height = 1.2, bar_top = 0.12, top = 0.03;
  // The bar's edge x = 0.0075 at its top, projected onto the box's top.
  const double shadow = 0.0075 * (camera_height - top) / (camera_height - bar_top);
  int near = 0, far = 0, bar = 0;
  for (int object = 0; object < 3; ++object) {
    const ObjectCloud& o = seg.objects[static_cast<std::size_t>(object)];
    const NeighbourhoodTruncation flags =
        truncated_neighbourhoods(frame, sr4000(), kOverhead, seg, object, {});
    if (o.centroid_R.z() > 0.1) {
      EXPECT_EQ(flags.count(), 0) << "the bar";
      ++bar;
      continue;
    }
    for (std::size_t k = 0; k < flags.occluded.size(); ++k) {
      const Eigen::Vector3d& p = o.points_R[k];
      EXPECT_FALSE(flags.cut[k]) << "point " << k;
      if (std::abs(p.y()) > 0.09 - kDelta) continue;  // beyond the bar's ends
      const double e = std::abs(p.x()) - shadow;
      if (e < kDelta - kPixelMargin) {
        EXPECT_TRUE(flags.occluded[k]) << "point " << k << " " << e << " m from the shadow";
        ++near;
      } else if (e > kDelta + kPixelMargin) {
        EXPECT_FALSE(flags.occluded[k]) << "point " << k << " " << e << " m from the shadow";
        ++far;
      }
    }
  }
  EXPECT_EQ(bar, 1);
  EXPECT_GT(near, 50);
  EXPECT_GT(far, 50);
}

// A larger neighbourhood reaches further: the occluded band grows with the radius.
TEST(NeighbourhoodTruncation, TheOccludedBandGrowsWithTheRadius) {
  Scene scene;
  scene.boxes = {box_at(0.0, 0.0, 0.20, 0.03),
                 {{-0.0075, -0.09, 0.10}, {0.0075, 0.09, 0.12}, 0.8f}};
  // Object 0 is one half of the top.
  const int small = look(scene, 0.01).flags.count(), large = look(scene, 0.03).flags.count();
  EXPECT_GT(small, 0);
  EXPECT_GT(large, small + small / 2);
}

TEST(NeighbourhoodTruncation, ChecksItsInput) {
  Scene scene;
  scene.boxes = {box_at(0.0, 0.0)};
  const Seen s = look(scene);
  TruncationOptions o;
  EXPECT_THROW(truncated_neighbourhoods(s.frame, sr4000(), kOverhead, s.seg, 1, o),
               core::InternalError);
  o.radius = 0.0;
  EXPECT_EQ(o.validate(), "TruncationOptions: radius must be > 0 metres, got 0");
  EXPECT_THROW(truncated_neighbourhoods(s.frame, sr4000(), kOverhead, s.seg, 0, o),
               core::InternalError);
  RangeSegmentation other = s.seg;
  other.extent.pop_back();
  EXPECT_THROW(truncated_neighbourhoods(s.frame, sr4000(), kOverhead, other, 0, {}),
               core::InternalError);
}

// The segmentation's extent holds each object's removed rim as well as its points.
TEST(RangeSegmentationExtent, CoversTheObjectAndTheRimItLost) {
  Scene scene;
  scene.boxes = {box_at(0.0, 0.0)};
  const Seen s = look(scene);
  int rim = 0;
  for (std::size_t i = 0; i < s.seg.labels.size(); ++i) {
    if (s.seg.labels[i] == 0) {
      EXPECT_EQ(s.seg.extent[i], 0);
    }
    rim += s.seg.labels[i] < 0 && s.seg.extent[i] == 0 ? 1 : 0;
  }
  EXPECT_EQ(rim, s.seg.boundary);
}

}  // namespace
}  // namespace ontogeny::perception
