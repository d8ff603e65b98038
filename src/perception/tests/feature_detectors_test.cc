// The four feature detectors on images drawn here with known answers: exact areas and centroids
// of colour and bright regions, the perimeter and extreme-point distances of a rectangle and a
// diamond, the shift and direction of a moved disc, and noise below the size thresholds ignored.

#include "perception/feature_detectors.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/check.h"

namespace ontogeny::perception {
namespace {

using ::testing::HasSubstr;

constexpr double kExact = 1e-9;     // px, centroids of drawn regions
constexpr double kEdgePx = 3.0;     // px, Canny outlines sit within a pixel or two of the step
constexpr double kShiftPx = 0.5;    // px, the measured shift of a moved thing
constexpr double kMovedAtPx = 1.5;  // px, where the moved disc is said to be

body::ImageRGB flat(int w, int h, std::uint8_t grey) {
  body::ImageRGB img(w, h);
  std::fill(img.pixels.begin(), img.pixels.end(), grey);
  return img;
}

void put(body::ImageRGB& img, int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  std::uint8_t* p = img.at(x, y);
  p[0] = r;
  p[1] = g;
  p[2] = b;
}

// Draws a filled disc; returns its pixel count and centroid (pixel-centre convention).
struct Region {
  int pixels = 0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
};
Region disc(body::ImageRGB& img, double cx, double cy, double r, std::uint8_t red,
            std::uint8_t green, std::uint8_t blue) {
  Region d;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy) <= r * r) {
        put(img, x, y, red, green, blue);
        ++d.pixels;
        d.centroid += Eigen::Vector2d(x + 0.5, y + 0.5);
      }
    }
  }
  d.centroid /= d.pixels;
  return d;
}

void rect(body::ImageRGB& img, int x0, int y0, int w, int h, std::uint8_t v) {
  for (int y = y0; y < y0 + h; ++y) {
    for (int x = x0; x < x0 + w; ++x) put(img, x, y, v, v, v);
  }
}

TEST(FeatureDetectors, ColourTargetsHaveExactSizeCentroidAndMeanColour) {
  body::ImageRGB img = flat(320, 240, 110);
  const Region red = disc(img, 240.5, 60.5, 12, 220, 25, 30);
  const Region blue = disc(img, 80, 170, 9, 20, 70, 230);
  disc(img, 30, 30, 1.5, 220, 25, 30);  // a red speck below the size threshold
  FeatureDetectors d;
  const auto targets = d.colour_targets(img);
  ASSERT_EQ(targets.size(), 2u);
  EXPECT_EQ(targets[0].colour, 0);  // red, the larger
  EXPECT_EQ(targets[0].area_px, red.pixels);
  EXPECT_LT((targets[0].retina_px - red.centroid).norm(), kExact);
  EXPECT_LT((targets[0].retina - Eigen::Vector2d(80.5 / 160, -59.5 / 120)).norm(), 1e-2);
  EXPECT_LT((targets[0].mean_rgb - Eigen::Vector3d(220, 25, 30)).norm(), kExact);
  EXPECT_NEAR(targets[0].mean_value, 220 / 255.0, kExact);
  EXPECT_EQ(targets[1].colour, 3);  // blue
  EXPECT_EQ(targets[1].area_px, blue.pixels);
  EXPECT_LT((targets[1].retina_px - blue.centroid).norm(), kExact);
  EXPECT_NEAR(targets[1].mean_hue_deg, 60 * ((20 - 70) / 210.0 + 4), 1e-9);
}

TEST(FeatureDetectors, BrightTargetsAboveTheValueThreshold) {
  body::ImageRGB img = flat(320, 240, 120);
  rect(img, 200, 100, 20, 15, 255);  // 300 px
  rect(img, 50, 50, 10, 10, 230);    // bright-ish but below 0.95 * 255 = 242.25
  rect(img, 10, 200, 3, 3, 255);     // 9 px: noise
  FeatureDetectors d;
  const auto targets = d.bright_targets(img);
  ASSERT_EQ(targets.size(), 1u);
  EXPECT_EQ(targets[0].area_px, 300);
  EXPECT_LT((targets[0].retina_px - Eigen::Vector2d(210, 107.5)).norm(), kExact);
  EXPECT_NEAR(targets[0].mean_value, 1.0, kExact);
  EXPECT_NEAR(targets[0].retina.x(), 50.0 / 160, kExact);
}

TEST(FeatureDetectors, RectangleEdgeShapeHasItsPerimeterAndExtents) {
  body::ImageRGB img = flat(320, 240, 200);
  rect(img, 100, 80, 60, 40, 40);  // dark 60 x 40 rectangle
  rect(img, 250, 30, 6, 6, 40);    // 6 x 6: hull area below the threshold
  // An open curve (an L of thin lines) closes around nothing.
  for (int x = 20; x < 120; ++x) put(img, x, 220, 0, 0, 0);
  for (int y = 150; y < 220; ++y) put(img, 20, y, 0, 0, 0);
  FeatureDetectors d;
  const auto shapes = d.edge_shapes(img);
  ASSERT_EQ(shapes.size(), 1u);
  const EdgeShape& e = shapes[0];
  std::cout << "rectangle 60x40: perimeter " << e.perimeter_px << ", horizontal " << e.horizontal_px
            << ", vertical " << e.vertical_px << ", at " << e.retina_px.transpose() << "\n";
  EXPECT_NEAR(e.perimeter_px, 2 * (60 + 40), 4 * kEdgePx);
  EXPECT_NEAR(e.horizontal_px, 60, kEdgePx);
  EXPECT_NEAR(e.vertical_px, 40, kEdgePx);
  EXPECT_LT((e.retina_px - Eigen::Vector2d(130, 100)).norm(), 1.0);
}

TEST(FeatureDetectors, DiamondExtremePointsAreItsDiagonals) {
  body::ImageRGB img = flat(320, 240, 40);
  const double cx = 160, cy = 120, a = 30, b = 20;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (std::abs(x + 0.5 - cx) / a + std::abs(y + 0.5 - cy) / b <= 1) put(img, x, y, 230, 230, 0);
    }
  }
  FeatureDetectors d;
  const auto shapes = d.edge_shapes(img);
  ASSERT_EQ(shapes.size(), 1u);
  EXPECT_NEAR(shapes[0].horizontal_px, 2 * a, kEdgePx);
  EXPECT_NEAR(shapes[0].vertical_px, 2 * b, kEdgePx);
  EXPECT_NEAR(shapes[0].perimeter_px, 4 * std::hypot(a, b), 4 * kEdgePx);
  EXPECT_LT(shapes[0].retina.norm(), 0.02);
}

// The regions edges enclose (edge_prune_px > 0) keep the outlines' measures, and an open curve, a
// speck and the field's rim are still no shape.
TEST(FeatureDetectors, EnclosedRegionsKeepTheShapesMeasures) {
  FeatureOptions o;
  o.edge_prune_px = 2;
  o.edge_gap_px = 2;
  FeatureDetectors d(o);
  body::ImageRGB img = flat(320, 240, 200);
  rect(img, 100, 80, 60, 40, 40);
  rect(img, 250, 30, 6, 6, 40);
  for (int x = 20; x < 120; ++x) put(img, x, 220, 0, 0, 0);
  for (int y = 150; y < 220; ++y) put(img, 20, y, 0, 0, 0);
  const auto shapes = d.edge_shapes(img);
  ASSERT_EQ(shapes.size(), 1u);
  const EdgeShape& e = shapes[0];
  std::cout << "rectangle 60x40 as a region: perimeter " << e.perimeter_px << ", horizontal "
            << e.horizontal_px << ", vertical " << e.vertical_px << "\n";
  EXPECT_NEAR(e.perimeter_px, 2 * (60 + 40), 4 * kEdgePx);
  EXPECT_NEAR(e.horizontal_px, 60, kEdgePx);
  EXPECT_NEAR(e.vertical_px, 40, kEdgePx);
  EXPECT_LT((e.retina_px - Eigen::Vector2d(130, 100)).norm(), 1.0);

  body::CameraIntrinsics k{320, 240, 257.3, 257.3, 160, 120};
  DevelopingVision vision(VisionTable::infant(), k);
  const DevelopedImage dev = vision.apply(3, flat(320, 240, 200));
  EXPECT_TRUE(d.detect(dev).edges.empty());
}

// A toy in front of the line where the wall meets the floor: its outline and the line are one
// contour, whose hull is the line's, so as a closed outline the toy is no shape; as the region its
// outline encloses, with the line pruned, it is, with its own size and centre.
TEST(FeatureDetectors, AnOutlineTouchingALongLineIsStillARegion) {
  body::ImageRGB img = flat(320, 240, 150);
  rect(img, 0, 100, 320, 140, 100);  // the floor below y = 100: a step across the whole image
  rect(img, 145, 88, 30, 24, 10);    // a dark box standing on that line
  const Eigen::Vector2d centre(160, 100);
  FeatureDetectors outlines;
  const auto traced = outlines.edge_shapes(img);
  for (const EdgeShape& e : traced) EXPECT_GT((e.retina_px - centre).norm(), 3.0);
  FeatureOptions o;
  o.edge_prune_px = 2;
  FeatureDetectors regions(o);
  const auto shapes = regions.edge_shapes(img);
  ASSERT_EQ(shapes.size(), 1u);
  std::cout << "box on a line: " << traced.size() << " traced outline(s); region at "
            << shapes[0].retina_px.transpose() << ", " << shapes[0].horizontal_px << " x "
            << shapes[0].vertical_px << "\n";
  EXPECT_LT((shapes[0].retina_px - centre).norm(), 1.0);
  EXPECT_NEAR(shapes[0].horizontal_px, 30, kEdgePx);
  EXPECT_NEAR(shapes[0].vertical_px, 24, kEdgePx);
}

// The field's rim in a developed image (blank outside, scene inside) is not an edge shape.
TEST(FeatureDetectors, FieldRimIsNotAShape) {
  body::CameraIntrinsics k{320, 240, 257.3, 257.3, 160, 120};
  DevelopingVision vision(VisionTable::infant(), k);
  const DevelopedImage dev = vision.apply(3, flat(320, 240, 200));
  FeatureDetectors d;
  EXPECT_TRUE(d.edge_shapes(dev.image, &dev.field_mask).empty());
  EXPECT_TRUE(d.detect(dev).edges.empty());
}

TEST(FeatureDetectors, MovedDiscGivesItsShiftAndDirection) {
  body::ImageRGB before = flat(320, 240, 90), after = flat(320, 240, 90);
  disc(before, 100, 100, 10, 240, 240, 240);
  const Region now = disc(after, 106, 97, 10, 240, 240, 240);
  // Sparse single-pixel noise in the new frame: below the motion size threshold.
  std::mt19937_64 rng(3);
  for (int i = 0; i < 40; ++i) {
    const int x = std::uniform_int_distribution<>(150, 310)(rng);
    const int y = std::uniform_int_distribution<>(10, 230)(rng);
    put(after, x, y, 200, 200, 200);
  }
  FeatureDetectors d;
  const auto moving = d.motion_targets(before, after);
  ASSERT_EQ(moving.size(), 1u);
  const MotionTarget& m = moving[0];
  std::cout << "moved disc: shift " << m.shift_px.transpose() << ", at " << m.retina_px.transpose()
            << ", " << m.area_px << " px changed\n";
  EXPECT_LT((m.shift_px - Eigen::Vector2d(6, -3)).norm(), kShiftPx);
  EXPECT_LT((m.direction - Eigen::Vector2d(6, -3).normalized()).norm(), 0.05);
  EXPECT_LT((m.retina_px - now.centroid).norm(), kMovedAtPx);
  EXPECT_GT(m.area_px, 0.5 * now.pixels);
}

TEST(FeatureDetectors, AShiftBesideStaticEdgesIsTheThingsShift) {
  // A two-coloured cube shaken in front of a wall's corner: the static step of the corner lies in
  // the box around the changed pixels. The thing's own shift is measured, not the background's
  // (none), and the thing is found where it is now.
  for (const Eigen::Vector2i& shift : {Eigen::Vector2i(4, 3), Eigen::Vector2i(-2, 5),
                                       Eigen::Vector2i(6, -1), Eigen::Vector2i(-3, -4)}) {
    body::ImageRGB before = flat(160, 120, 0), after = flat(160, 120, 0);
    for (body::ImageRGB* img : {&before, &after}) {
      rect(*img, 0, 0, 160, 120, 140);
      rect(*img, 0, 0, 72, 120, 100);  // the corner: a vertical step at x = 72
      rect(*img, 0, 70, 160, 50, 80);  // the floor: a horizontal step at y = 70
    }
    auto cube = [](body::ImageRGB& img, int x0, int y0) {
      for (int y = y0; y < y0 + 16; ++y) {
        for (int x = x0; x < x0 + 16; ++x) {
          if (y < y0 + 8) {
            put(img, x, y, 200, 180, 20);  // yellow top
          } else {
            put(img, x, y, 20, 60, 200);  // blue bottom
          }
        }
      }
    };
    cube(before, 66, 58);
    cube(after, 66 + shift.x(), 58 + shift.y());
    FeatureDetectors d;
    const auto moving = d.motion_targets(before, after);
    ASSERT_FALSE(moving.empty());
    const MotionTarget& m = moving[0];
    const Eigen::Vector2d now(66 + shift.x() + 8.0, 58 + shift.y() + 8.0);
    std::cout << "cube by " << shift.transpose() << ": shift " << m.shift_px.transpose() << ", at "
              << (m.retina_px - now).transpose() << " from it\n";
    EXPECT_LT((m.shift_px - shift.cast<double>()).norm(), kShiftPx);
    EXPECT_LT((m.retina_px - now).norm(), kMovedAtPx);
  }
}

TEST(FeatureDetectors, DetectKeepsThePreviousFrameForMotion) {
  body::ImageRGB a = flat(160, 120, 90), b = flat(160, 120, 90);
  disc(a, 60, 60, 8, 230, 20, 20);
  disc(b, 52, 60, 8, 230, 20, 20);  // moved left
  FeatureDetectors d;
  const Features first = d.detect(a);
  EXPECT_TRUE(first.motion.empty());
  ASSERT_EQ(first.colour.size(), 1u);
  const Features second = d.detect(b);
  ASSERT_EQ(second.motion.size(), 1u);
  EXPECT_LT((second.motion[0].direction - Eigen::Vector2d(-1, 0)).norm(), 0.05);
  EXPECT_TRUE(d.detect(b).motion.empty());  // nothing moved since
  d.reset();
  EXPECT_TRUE(d.detect(a).motion.empty());                 // the previous frame is forgotten
  EXPECT_TRUE(d.detect(body::ImageRGB()).colour.empty());  // a dropped frame
  EXPECT_TRUE(d.detect(b).motion.empty());
}

// Equal sizes come top to bottom, then left to right, whatever order the labelling found them
// in; and a scene moved across the image gives the same targets moved (the regions are
// labelled inside the box of the pixels they could be in, never the whole image).
TEST(FeatureDetectors, EqualSizesInReadingOrderAndTargetsMoveWithTheScene) {
  auto scene = [](int dx, int dy) {
    body::ImageRGB img = flat(320, 240, 110);
    for (const auto& [x, y] : {std::pair{200, 150}, std::pair{60, 40}, std::pair{250, 40}}) {
      for (int j = 0; j < 9; ++j) {
        for (int i = 0; i < 9; ++i) put(img, x + dx + i, y + dy + j, 220, 25, 30);
      }
    }
    rect(img, 100 + dx, 181 + dy, 8, 8, 255);
    rect(img, 30 + dx, 181 + dy, 8, 8, 255);
    return img;
  };
  FeatureDetectors d;
  const auto colour = d.colour_targets(scene(0, 0));
  const auto bright = d.bright_targets(scene(0, 0));
  ASSERT_EQ(colour.size(), 3u);
  ASSERT_EQ(bright.size(), 2u);
  EXPECT_LT((colour[0].retina_px - Eigen::Vector2d(64.5, 44.5)).norm(), kExact);
  EXPECT_LT((colour[1].retina_px - Eigen::Vector2d(254.5, 44.5)).norm(), kExact);
  EXPECT_LT((colour[2].retina_px - Eigen::Vector2d(204.5, 154.5)).norm(), kExact);
  EXPECT_LT((bright[0].retina_px - Eigen::Vector2d(34, 185)).norm(), kExact);
  for (const auto& [dx, dy] : {std::pair{7, 5}, std::pair{-13, 1}, std::pair{1, -31}}) {
    const auto moved = d.colour_targets(scene(dx, dy));
    const auto moved_bright = d.bright_targets(scene(dx, dy));
    ASSERT_EQ(moved.size(), colour.size());
    ASSERT_EQ(moved_bright.size(), bright.size());
    for (std::size_t i = 0; i < colour.size(); ++i) {
      EXPECT_LT((moved[i].retina_px - colour[i].retina_px - Eigen::Vector2d(dx, dy)).norm(),
                kExact);
      EXPECT_EQ(moved[i].area_px, colour[i].area_px);
    }
    for (std::size_t i = 0; i < bright.size(); ++i) {
      EXPECT_LT((moved_bright[i].retina_px - bright[i].retina_px - Eigen::Vector2d(dx, dy)).norm(),
                kExact);
    }
  }
}

// A cluttered scene for comparing two ways of detecting: a textured background (8x8 blocks of
// random grey), toys of the four colour classes, bright squares and outlined boxes at random
// places, all shifted by `step` pixels per frame.
body::ImageRGB clutter(std::uint32_t seed, int step) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> grey(40, 170), px(0, 319), py(0, 239), size(5, 24);
  body::ImageRGB img = flat(320, 240, 0);
  for (int by = 0; by < 240; by += 8) {
    for (int bx = 0; bx < 320; bx += 8)
      rect(img, bx, by, 8, 8, static_cast<std::uint8_t>(grey(rng)));
  }
  const std::uint8_t colours[4][3] = {{230, 20, 20}, {230, 220, 30}, {30, 210, 40}, {30, 60, 230}};
  for (int i = 0; i < 14; ++i) {
    const auto& c = colours[i % 4];
    disc(img, px(rng) + step, py(rng), size(rng), c[0], c[1], c[2]);
  }
  for (int i = 0; i < 5; ++i) {
    const int x = std::clamp(px(rng) + 2 * step, 0, 290), y = std::clamp(py(rng), 0, 210);
    const int s = size(rng);
    rect(img, x, y, s + 6, s + 6, 20);  // a dark frame around a bright square
    rect(img, x + 3, y + 3, s, s, 255);
  }
  return img;
}

void expect_same(const Features& a, const Features& b, const std::string& where) {
  SCOPED_TRACE(where);
  auto same_vec = [](const Eigen::VectorXd& x, const Eigen::VectorXd& y) { return x == y; };
  ASSERT_EQ(a.colour.size(), b.colour.size());
  for (std::size_t i = 0; i < a.colour.size(); ++i) {
    EXPECT_EQ(a.colour[i].colour, b.colour[i].colour);
    EXPECT_TRUE(same_vec(a.colour[i].retina_px, b.colour[i].retina_px));
    EXPECT_TRUE(same_vec(a.colour[i].retina, b.colour[i].retina));
    EXPECT_TRUE(same_vec(a.colour[i].mean_rgb, b.colour[i].mean_rgb));
    EXPECT_EQ(a.colour[i].area_px, b.colour[i].area_px);
    EXPECT_EQ(a.colour[i].mean_hue_deg, b.colour[i].mean_hue_deg);
  }
  ASSERT_EQ(a.bright.size(), b.bright.size());
  for (std::size_t i = 0; i < a.bright.size(); ++i) {
    EXPECT_TRUE(same_vec(a.bright[i].retina_px, b.bright[i].retina_px));
    EXPECT_EQ(a.bright[i].area_px, b.bright[i].area_px);
    EXPECT_EQ(a.bright[i].mean_value, b.bright[i].mean_value);
  }
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (std::size_t i = 0; i < a.edges.size(); ++i) {
    EXPECT_TRUE(same_vec(a.edges[i].retina_px, b.edges[i].retina_px));
    EXPECT_TRUE(same_vec(a.edges[i].retina, b.edges[i].retina));
    EXPECT_EQ(a.edges[i].area_px, b.edges[i].area_px);
    EXPECT_EQ(a.edges[i].perimeter_px, b.edges[i].perimeter_px);
    EXPECT_EQ(a.edges[i].horizontal_px, b.edges[i].horizontal_px);
    EXPECT_EQ(a.edges[i].vertical_px, b.edges[i].vertical_px);
  }
  ASSERT_EQ(a.motion.size(), b.motion.size());
  for (std::size_t i = 0; i < a.motion.size(); ++i) {
    EXPECT_TRUE(same_vec(a.motion[i].retina_px, b.motion[i].retina_px));
    EXPECT_TRUE(same_vec(a.motion[i].shift_px, b.motion[i].shift_px));
    EXPECT_EQ(a.motion[i].area_px, b.motion[i].area_px);
  }
}

// A developed image carries its field's box, and the detectors then look only there (and a
// margin): the targets must be those found on the whole image, to the bit, at every stage, both
// scalings, both edge modes, for a field that changes between frames, and for a blank not black.
TEST(FeatureDetectors, LookingInTheFieldsBoxFindsWhatTheWholeImageGives) {
  body::CameraIntrinsics k;
  k.width = 320;
  k.height = 240;
  k.fx = k.fy = 120.0 / std::tan(25.0 * 3.14159265358979323846 / 180.0);
  k.cx = 160;
  k.cy = 120;
  FeatureOptions regions;
  regions.edge_prune_px = 2;
  regions.edge_gap_px = 2;
  FeatureOptions wide_gaps;
  wide_gaps.edge_prune_px = 4;
  wide_gaps.edge_gap_px = 3;
  std::size_t targets = 0, motion = 0, boxed = 0;
  for (const VisionScaling scaling : {VisionScaling::kPhysical, VisionScaling::kRelativeToMature}) {
    DevelopingVisionOptions vo;
    vo.scaling = scaling;
    vo.outside_value = scaling == VisionScaling::kPhysical ? 0 : 60;
    const DevelopingVision vision(VisionTable::infant(), k, vo);
    for (const FeatureOptions& o : {FeatureOptions(), regions, wide_gaps}) {
      FeatureDetectors in_box(o), in_whole(o);
      for (int frame = 0; frame < 12; ++frame) {
        // The stage changes every other frame, so motion also compares fields of two stages.
        const int stage = 1 + (frame / 2) % 10 + (frame % 2 && frame < 10 ? 1 : 0);
        const DevelopedImage d =
            vision.apply(std::min(stage, 10), clutter(7 + frame / 3, frame % 3 * 3));
        ASSERT_TRUE(d.field_box.has_value());
        if (d.field_box->width < 320 || d.field_box->height < 240) ++boxed;
        const Features a = in_box.detect(d);
        const Features b = in_whole.detect(d.image, &d.field_mask);
        expect_same(a, b, "stage " + std::to_string(stage) + " frame " + std::to_string(frame));
        targets += b.colour.size() + b.bright.size() + b.edges.size();
        motion += b.motion.size();
      }
    }
  }
  // The comparison means something only if there was much to find, and boxes smaller than the
  // image.
  EXPECT_GT(targets, 300u);
  EXPECT_GT(motion, 30u);
  EXPECT_GT(boxed, 20u);
}

TEST(FeatureDetectors, BadInputIsAClearError) {
  FeatureOptions o;
  o.bright_value = 2;
  EXPECT_THAT(o.validate(), HasSubstr("bright_value"));
  EXPECT_THROW(FeatureDetectors{o}, core::InternalError);
  o = {};
  o.colours[1].s_min = 0.9;
  o.colours[1].s_max = 0.5;
  EXPECT_THAT(o.validate(), HasSubstr("colours[1]"));
  FeatureDetectors d;
  const std::vector<std::uint8_t> small_mask(10, 255);
  try {
    d.detect(flat(32, 24, 0), &small_mask);
    FAIL() << "expected an InternalError";
  } catch (const core::InternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("field mask has 10 bytes, expected 768"));
  }
}

}  // namespace
}  // namespace ontogeny::perception
