// The one-pass colour classes against cv::inRange, class by class, on random HSV images and on
// every value at once, with ranges that wrap, touch the ends and fall between 8-bit steps.
#include "perception/hsv_classes.h"

#include <gtest/gtest.h>

#include <random>

namespace ontogeny::perception {
namespace {

body::ImageRGB random_hsv(int w, int h, std::mt19937_64& rng) {
  body::ImageRGB image(w, h);
  std::uniform_int_distribution<int> hue(0, 179), byte(0, 255);
  for (std::size_t i = 0; i < image.pixels.size(); i += 3) {
    image.pixels[i] = static_cast<std::uint8_t>(hue(rng));
    image.pixels[i + 1] = static_cast<std::uint8_t>(byte(rng));
    image.pixels[i + 2] = static_cast<std::uint8_t>(byte(rng));
  }
  return image;
}

// Every (H, S, V) step of 3 along each channel: the boundaries of any range are crossed.
body::ImageRGB value_sweep() {
  body::ImageRGB image(60 * 86, 86);
  int x = 0;
  for (int h = 0; h < 180; h += 3) {
    for (int s = 0; s < 256; s += 3, ++x) {
      for (int v = 0, y = 0; v < 256; v += 3, ++y) {
        std::uint8_t* p = image.at(x, y);
        p[0] = static_cast<std::uint8_t>(h);
        p[1] = static_cast<std::uint8_t>(s);
        p[2] = static_cast<std::uint8_t>(v);
      }
    }
  }
  return image;
}

void expect_agree(const body::ImageRGB& hsv, const std::vector<HsvRange>& colours) {
  const HsvClassTables tables = hsv_class_tables(colours);
  std::vector<std::uint32_t> bits(static_cast<std::size_t>(hsv.width) * hsv.height);
  hsv_classes(hsv.pixels.data(), hsv.width * hsv.height, tables, bits.data());
  for (std::size_t c = 0; c < colours.size(); ++c) {
    const std::vector<std::uint8_t> reference = hsv_class_by_inrange(hsv, colours[c]);
    ASSERT_EQ(reference.size(), bits.size());
    int in = 0, differ = 0;
    for (std::size_t i = 0; i < bits.size(); ++i) {
      const bool ours = bits[i] & (1u << c);
      in += ours ? 1 : 0;
      differ += ours != (reference[i] != 0) ? 1 : 0;
    }
    EXPECT_EQ(differ, 0) << "class " << c;
    EXPECT_GT(in, 0) << "class " << c << " admits nothing: the check would be empty";
  }
}

const std::vector<HsvRange> kRanges = {
    {340.0, 20.0, 0.5, 1.0, 0.25, 1.0},  // wraps through 0
    {40.0, 70.0, 0.5, 1.0, 0.25, 1.0},   // the detectors' defaults
    {90.0, 150.0, 0.4, 1.0, 0.25, 1.0},
    {200.0, 250.0, 0.5, 1.0, 0.25, 1.0},
    {0.0, 360.0, 0.0, 1.0, 0.0, 1.0},             // everything
    {33.3, 39.9, 0.123, 0.7771, 0.4901, 0.5199},  // bounds between 8-bit steps
    {359.0, 1.0, 0.0, 0.01, 0.99, 1.0},           // a narrow wrap at the ends
};

TEST(HsvClasses, AgreeWithInRangeOnEveryValue) { expect_agree(value_sweep(), kRanges); }

TEST(HsvClasses, AgreeWithInRangeOnRandomImagesAndRanges) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> deg(0.0, 360.0), unit(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<HsvRange> ranges;
    for (int c = 0; c < 32; ++c) {
      double s0 = unit(rng), s1 = unit(rng), v0 = unit(rng), v1 = unit(rng);
      if (s0 > s1) std::swap(s0, s1);
      if (v0 > v1) std::swap(v0, v1);
      ranges.push_back({deg(rng), deg(rng), s0 * 0.5, 0.5 + s1 * 0.5, v0 * 0.5, 0.5 + v1 * 0.5});
    }
    expect_agree(random_hsv(320, 240, rng), ranges);
  }
}

}  // namespace
}  // namespace ontogeny::perception
