// Masked block matching (perception/masked_block_match.h) against a brute force of every
// placement's exact sum and against OpenCV's masked cv::matchTemplate, which it replaced.
#include "perception/masked_block_match.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace ontogeny::perception {
namespace {

constexpr int kWidth = 96, kHeight = 80;

struct Frames {
  std::vector<std::uint8_t> previous, current, mask;
  PixelBox search, box;
};

// A textured frame, and the next one with a disc of it moved by (dx, dy) over a still background
// plus noise of up to +-`noise` a channel; the mask is the disc's pixels in the new frame.
Frames moved_disc(int dx, int dy, int noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> level(0, 255), jitter(-noise, noise);
  Frames f;
  f.previous.resize(kWidth * kHeight * 3);
  for (auto& v : f.previous) v = static_cast<std::uint8_t>(level(rng));
  f.current = f.previous;
  f.box = {40, 30, 21, 21};
  f.mask.assign(21 * 21, 0);
  for (int r = 0; r < 21; ++r) {
    for (int c = 0; c < 21; ++c) {
      if ((r - 10) * (r - 10) + (c - 10) * (c - 10) > 100) continue;
      f.mask[r * 21 + c] = 255;
      const int y = f.box.y + r, x = f.box.x + c;
      for (int ch = 0; ch < 3; ++ch) {
        const int v = f.previous[((y - dy) * kWidth + x - dx) * 3 + ch] + jitter(rng);
        f.current[(y * kWidth + x) * 3 + ch] = static_cast<std::uint8_t>(std::clamp(v, 0, 255));
      }
    }
  }
  f.search = {f.box.x - 16, f.box.y - 16, f.box.width + 32, f.box.height + 32};
  return f;
}

Eigen::Vector2i brute_force(const Frames& f) {
  const auto all =
      masked_ssd_all(f.previous.data(), f.current.data(), kWidth, f.search, f.box, f.mask.data());
  Eigen::Index r = 0, c = 0;
  for (Eigen::Index i = 0; i < all.rows(); ++i)
    for (Eigen::Index j = 0; j < all.cols(); ++j)
      if (all(i, j) < all(r, c)) r = i, c = j;  // strict: the first minimum stays
  return {static_cast<int>(c), static_cast<int>(r)};
}

// The placement that undoes a move by (dx, dy): the box's top-left at box - (dx, dy).
Eigen::Vector2i placement_of(const Frames& f, int dx, int dy) {
  return {f.box.x - dx - f.search.x, f.box.y - dy - f.search.y};
}

TEST(MaskedBlockMatch, FindsTheMoveAndAgreesWithTheBruteForceAndWithOpenCv) {
  int checked = 0;
  for (int dx = -12; dx <= 12; dx += 4) {
    for (int dy = -9; dy <= 9; dy += 3) {
      const Frames f = moved_disc(dx, dy, 6, static_cast<std::uint64_t>(100 + dx * 31 + dy));
      const Eigen::Vector2i ours = masked_ssd_argmin(f.previous.data(), f.current.data(), kWidth,
                                                     f.search, f.box, f.mask.data());
      EXPECT_EQ(ours, placement_of(f, dx, dy)) << dx << " " << dy;
      EXPECT_EQ(ours, brute_force(f)) << dx << " " << dy;
      EXPECT_EQ(ours, masked_ssd_argmin_by_opencv(f.previous.data(), f.current.data(), kWidth,
                                                  kHeight, f.search, f.box, f.mask.data()))
          << dx << " " << dy;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 49);
}

// A flat frame: every placement's sum is the same, and the first in row-major order wins (as
// cv::minMaxLoc picks), not whichever the bounding pass met first.
TEST(MaskedBlockMatch, AmongEqualSumsTheFirstInRowMajorOrderWins) {
  Frames f = moved_disc(0, 0, 0, 1);
  std::fill(f.previous.begin(), f.previous.end(), 90);
  std::fill(f.current.begin(), f.current.end(), 100);
  EXPECT_EQ(masked_ssd_argmin(f.previous.data(), f.current.data(), kWidth, f.search, f.box,
                              f.mask.data()),
            Eigen::Vector2i(0, 0));
  // Two equal best placements, planted: the previous frame holds the disc's colour at two
  // places, each off by 10 in one channel of one pixel. The later one's is a pixel the bounding
  // pass skips (the mask's second), so that pass prefers it; the earlier one still wins.
  std::fill(f.previous.begin(), f.previous.end(), 0);
  auto at = [&](int px, int r, int c) {
    return ((f.search.y + 7 + r) * kWidth + f.search.x + px + c) * 3;
  };
  for (const int px : {30, 5}) {
    for (int r = 0; r < 21; ++r)
      for (int c = 0; c < 21; ++c)
        for (int ch = 0; ch < 3; ++ch) f.previous[at(px, r, c) + ch] = 100;
  }
  f.previous[at(5, 0, 10)] = 110;  // the mask's first pixel: read by the bounding pass
  f.previous[at(30, 1, 6)] = 110;  // its second: not read
  EXPECT_EQ(masked_ssd_argmin(f.previous.data(), f.current.data(), kWidth, f.search, f.box,
                              f.mask.data()),
            Eigen::Vector2i(5, 7));
  EXPECT_EQ(brute_force(f), Eigen::Vector2i(5, 7));
}

// Random frames with no planted move and random masks: the exact minimiser is the brute force's.
TEST(MaskedBlockMatch, OnRandomFramesAndMasksItIsTheBruteForcesMinimiser) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> level(0, 3), bit(0, 1);  // few levels: many near-ties
  for (int trial = 0; trial < 20; ++trial) {
    Frames f = moved_disc(0, 0, 0, static_cast<std::uint64_t>(trial));
    for (auto& v : f.previous) v = static_cast<std::uint8_t>(level(rng) * 60);
    for (auto& v : f.current) v = static_cast<std::uint8_t>(level(rng) * 60);
    for (auto& m : f.mask) m = static_cast<std::uint8_t>(bit(rng) * 255);
    EXPECT_EQ(masked_ssd_argmin(f.previous.data(), f.current.data(), kWidth, f.search, f.box,
                                f.mask.data()),
              brute_force(f))
        << trial;
  }
}

TEST(MaskedBlockMatch, ABoxLargerThanItsSearchAreaIsAFailedCheck) {
  const Frames f = moved_disc(0, 0, 0, 1);
  const PixelBox small{f.box.x, f.box.y, 10, 10};
  EXPECT_ANY_THROW(
      masked_ssd_argmin(f.previous.data(), f.current.data(), kWidth, small, f.box, f.mask.data()));
}

}  // namespace
}  // namespace ontogeny::perception
