#include "perception/color_blobs.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/check.h"

namespace ontogeny::perception {
namespace {

// Synthetic scenes drawn by hand (no OpenCV here), so the detector has an independent oracle.
body::ImageRGB white(int w, int h) {
  body::ImageRGB img(w, h);
  std::fill(img.pixels.begin(), img.pixels.end(), 235);
  return img;
}

// Draws a filled disc and returns its exact pixel count and centroid.
struct Disc {
  int pixels = 0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
};
Disc draw_disc(body::ImageRGB& img, double cx, double cy, double r, std::uint8_t red,
               std::uint8_t green, std::uint8_t blue) {
  Disc d;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) {
        std::uint8_t* p = img.at(x, y);
        p[0] = red;
        p[1] = green;
        p[2] = blue;
        ++d.pixels;
        d.centroid += Eigen::Vector2d(x, y);
      }
    }
  }
  d.centroid /= d.pixels;
  return d;
}

TEST(ColorBlobs, FindsGreenDiscsWithExactAreaAndCentroid) {
  body::ImageRGB img = white(320, 240);
  const Disc big = draw_disc(img, 100.3, 60.7, 12, 25, 215, 25);
  const Disc small = draw_disc(img, 250, 180, 6, 40, 190, 40);
  draw_disc(img, 200, 50, 10, 220, 30, 30);  // red: not a target
  draw_disc(img, 30, 200, 1, 25, 215, 25);   // a speck below the size threshold
  const auto blobs = find_color_blobs(img, green(), 10);
  ASSERT_EQ(blobs.size(), 2u);
  EXPECT_EQ(blobs[0].area, big.pixels);
  EXPECT_NEAR((blobs[0].centroid - big.centroid).norm(), 0.0, 1e-9);
  EXPECT_EQ(blobs[1].area, small.pixels);
  EXPECT_NEAR((blobs[1].centroid - small.centroid).norm(), 0.0, 1e-9);
  EXPECT_LE(blobs[0].x, 100 - 11);
  EXPECT_GE(blobs[0].x + blobs[0].width, 100 + 12);
}

TEST(ColorBlobs, WrappingHueRangeFindsRed) {
  body::ImageRGB img = white(64, 48);
  const Disc red = draw_disc(img, 30, 20, 5, 220, 30, 30);
  HsvRange reds{340, 20, 0.4, 1.0, 0.25, 1.0};
  const auto blobs = find_color_blobs(img, reds, 5);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_EQ(blobs[0].area, red.pixels);
}

TEST(ColorBlobs, EmptyFrameGivesNoBlobsAndBadBufferThrows) {
  EXPECT_TRUE(find_color_blobs(body::ImageRGB{}, green(), 1).empty());
  body::ImageRGB broken(10, 10);
  broken.pixels.resize(5);
  try {
    find_color_blobs(broken, green(), 1);
    FAIL() << "expected an InternalError";
  } catch (const core::InternalError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("does not match its size 10x10: expected 300 bytes, "
                                               "got 5"));
  }
}

TEST(ColorBlobs, NewBlobsAreThoseThatMovedOrAppeared) {
  body::ImageRGB before = white(160, 120), after = white(160, 120);
  draw_disc(before, 40, 40, 6, 25, 215, 25);  // resting hand: in both frames
  draw_disc(after, 40, 40, 6, 25, 215, 25);
  draw_disc(before, 100, 60, 6, 25, 215, 25);  // moving hand: moved by 30 px
  const Disc moved = draw_disc(after, 130, 60, 6, 25, 215, 25);
  const auto fresh = find_new_blobs(find_color_blobs(before, green(), 5),
                                    find_color_blobs(after, green(), 5), 3.0);
  ASSERT_EQ(fresh.size(), 1u);
  EXPECT_NEAR((fresh[0].centroid - moved.centroid).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace ontogeny::perception

#include "perception/image_io.h"

namespace ontogeny::perception {
namespace {

TEST(ImageIo, PngHasSignatureAndEmptyImageGivesNothing) {
  body::ImageRGB img = white(16, 8);
  const auto png = encode_png(img);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png[0], 0x89);
  EXPECT_EQ(png[1], 'P');
  EXPECT_TRUE(encode_png(body::ImageRGB{}).empty());
}

}  // namespace
}  // namespace ontogeny::perception
