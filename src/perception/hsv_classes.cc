#include "perception/hsv_classes.h"

#include <opencv2/core.hpp>

#include "core/check.h"

namespace ontogeny::perception {
namespace {

double h8(double deg) { return deg / 2.0; }      // OpenCV's 8-bit hue: degrees / 2
double u8(double unit) { return unit * 255.0; }  // saturation and value: [0, 1] -> [0, 255]

// The values 0..255 that inRange admits between lo and hi, as a 256-entry mask.
cv::Mat admitted(double lo, double hi) {
  cv::Mat ramp(1, 256, CV_8UC1);
  for (int i = 0; i < 256; ++i) ramp.at<std::uint8_t>(0, i) = static_cast<std::uint8_t>(i);
  cv::Mat mask;
  cv::inRange(ramp, cv::Scalar(lo), cv::Scalar(hi), mask);
  return mask;
}

void set_bits(std::array<std::uint32_t, 256>& table, const cv::Mat& mask, std::uint32_t bit) {
  for (int i = 0; i < 256; ++i) {
    if (mask.at<std::uint8_t>(0, i)) table[static_cast<std::size_t>(i)] |= bit;
  }
}

}  // namespace

HsvClassTables hsv_class_tables(const std::vector<HsvRange>& colours) {
  ONTOGENY_CHECK(colours.size() <= 32, "hsv_class_tables: {} colour classes, at most 32",
                 colours.size());
  HsvClassTables t;
  t.classes = static_cast<int>(colours.size());
  for (std::size_t c = 0; c < colours.size(); ++c) {
    const HsvRange& r = colours[c];
    const std::uint32_t bit = 1u << c;
    if (r.h_min <= r.h_max) {
      set_bits(t.h, admitted(h8(r.h_min), h8(r.h_max)), bit);
    } else {  // wraps through 0: [h_min, 360) and [0, h_max], as two inRange calls did
      set_bits(t.h, admitted(h8(r.h_min), 180.0), bit);
      set_bits(t.h, admitted(0.0, h8(r.h_max)), bit);
    }
    set_bits(t.s, admitted(u8(r.s_min), u8(r.s_max)), bit);
    set_bits(t.v, admitted(u8(r.v_min), u8(r.v_max)), bit);
  }
  return t;
}

void hsv_classes(const std::uint8_t* hsv, int pixels, const HsvClassTables& t,
                 std::uint32_t* bits) {
  for (int i = 0; i < pixels; ++i, hsv += 3) bits[i] = t.h[hsv[0]] & t.s[hsv[1]] & t.v[hsv[2]];
}

std::vector<std::uint8_t> hsv_class_by_inrange(const body::ImageRGB& hsv, const HsvRange& r) {
  const cv::Mat image(hsv.height, hsv.width, CV_8UC3, const_cast<std::uint8_t*>(hsv.pixels.data()));
  cv::Mat mask;
  if (r.h_min <= r.h_max) {
    cv::inRange(image, cv::Scalar(h8(r.h_min), u8(r.s_min), u8(r.v_min)),
                cv::Scalar(h8(r.h_max), u8(r.s_max), u8(r.v_max)), mask);
  } else {
    cv::Mat second;
    cv::inRange(image, cv::Scalar(h8(r.h_min), u8(r.s_min), u8(r.v_min)),
                cv::Scalar(180, u8(r.s_max), u8(r.v_max)), mask);
    cv::inRange(image, cv::Scalar(0, u8(r.s_min), u8(r.v_min)),
                cv::Scalar(h8(r.h_max), u8(r.s_max), u8(r.v_max)), second);
    cv::bitwise_or(mask, second, mask);
  }
  return std::vector<std::uint8_t>(mask.datastart, mask.dataend);
}

}  // namespace ontogeny::perception
