#include "perception/stereo_match.h"

#include <gtest/gtest.h>

#include <random>

#include "core/check.h"

namespace ontogeny::perception {
namespace {

// A textured image, and the same scene seen shifted by (dx, dy): a pixel of the first is found at
// its shifted place in the second, exactly.
body::ImageRGB texture(int w, int h, int dx, int dy, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> u(0, 255);
  std::vector<std::uint8_t> base(static_cast<std::size_t>(w + 64) * (h + 64));
  for (auto& b : base) b = static_cast<std::uint8_t>(u(rng));
  body::ImageRGB image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint8_t v = base[static_cast<std::size_t>(y - dy + 32) * (w + 64) + (x - dx + 32)];
      std::uint8_t* p = image.at(x, y);
      p[0] = p[1] = p[2] = v;
    }
  }
  return image;
}

TEST(StereoMatch, AShiftedViewIsMatchedAtTheShift) {
  const body::ImageRGB left = texture(160, 120, 0, 0, 7);
  for (const int dx : {-20, -3, 0, 11}) {
    for (const int dy : {-2, 0, 3}) {
      const body::ImageRGB right = texture(160, 120, dx, dy, 7);
      const auto m = match_on_row(left, right, {80.0, 60.0});
      ASSERT_TRUE(m) << dx << " " << dy;
      EXPECT_EQ(m->x(), 80 + dx);
      EXPECT_EQ(m->y(), 60 + dy);
    }
  }
}

// A shift beyond the row band, a flat patch, a patch off the image, or an unrelated image: no
// match.
// Blurred first, the match is still at the shift (a blur of both images moves no feature).
TEST(StereoMatch, ASmoothedMatchIsAtTheShiftToo) {
  const body::ImageRGB left = texture(160, 120, 0, 0, 7);
  StereoMatchOptions o;
  o.smoothing_px = 2.0;
  for (const int dx : {-20, 0, 11}) {
    const auto m = match_on_row(left, texture(160, 120, dx, 2, 7), {80.0, 60.0}, o);
    ASSERT_TRUE(m) << dx;
    EXPECT_EQ(m->x(), 80 + dx);
    EXPECT_EQ(m->y(), 62);
  }
  o.smoothing_px = -1.0;
  EXPECT_THROW(match_on_row(left, left, {80.0, 60.0}, o), core::InternalError);
}

// The change of two frames is |after - before| per pixel and channel, by brute force.
TEST(StereoMatch, TheChangeImageIsTheAbsoluteDifference) {
  const body::ImageRGB a = texture(40, 30, 0, 0, 3), b = texture(40, 30, 2, 1, 4);
  const body::ImageRGB c = change_image(a, b);
  ASSERT_EQ(c.width, 40);
  ASSERT_EQ(c.height, 30);
  for (std::size_t i = 0; i < c.pixels.size(); ++i) {
    ASSERT_EQ(int(c.pixels[i]), std::abs(int(b.pixels[i]) - int(a.pixels[i]))) << i;
  }
  EXPECT_THROW(change_image(a, body::ImageRGB(20, 30)), core::InternalError);
}

TEST(StereoMatch, NoMatchOffTheBandOnAFlatPatchOrInNoise) {
  const body::ImageRGB left = texture(160, 120, 0, 0, 7);
  EXPECT_FALSE(match_on_row(left, texture(160, 120, 0, 10, 7), {80.0, 60.0}));
  EXPECT_FALSE(match_on_row(left, texture(160, 120, 0, 0, 8), {80.0, 60.0}));
  EXPECT_FALSE(match_on_row(left, left, {5.0, 60.0}));
  body::ImageRGB flat(160, 120);
  EXPECT_FALSE(match_on_row(flat, left, {80.0, 60.0}));
  EXPECT_THROW(match_on_row(left, body::ImageRGB(80, 60), {40.0, 30.0}), core::InternalError);
}

}  // namespace
}  // namespace ontogeny::perception
