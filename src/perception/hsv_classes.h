#pragma once
// Which of several HSV colour classes each pixel of an 8-bit HSV image falls in, in one pass.
//
// OpenCV's inRange tests one class per pass over a three-channel image (a class whose hue wraps
// through 0 takes two), and it was the largest single cost of the colour detector. The test is
// separable per channel, so a pixel's classes are h_bits[H] & s_bits[S] & v_bits[V]: one bit per
// class, from three 256-entry tables. The tables are made by inRange itself on a ramp of the 256
// values, so the pixels are inRange's to the last rounding (hsv_classes_test.cc checks the two
// against each other).

#include <array>
#include <cstdint>
#include <vector>

#include "body/image.h"
#include "perception/color_blobs.h"

namespace ontogeny::perception {

// Up to 32 classes: bit c is colours[c].
struct HsvClassTables {
  std::array<std::uint32_t, 256> h{}, s{}, v{};
  int classes = 0;
};

// A class list longer than 32 is a failed check (core::InternalError).
HsvClassTables hsv_class_tables(const std::vector<HsvRange>& colours);

// `hsv`: OpenCV's 8-bit HSV (H in [0, 180), S and V in [0, 255]), 3 bytes a pixel, `pixels` of
// them; `bits` receives one word per pixel.
void hsv_classes(const std::uint8_t* hsv, int pixels, const HsvClassTables& tables,
                 std::uint32_t* bits);

// The reference: the pixels of an HSV image in one class by cv::inRange on the image (255 in,
// 0 out), as the colour detector did before the tables.
std::vector<std::uint8_t> hsv_class_by_inrange(const body::ImageRGB& hsv, const HsvRange& range);

}  // namespace ontogeny::perception
