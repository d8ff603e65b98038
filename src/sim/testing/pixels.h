#pragma once
// Pixel helpers for rendering tests: hue, saturation and value of one RGB pixel, so a test can
// find a coloured object in a rendered frame without going through perception/.

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ontogeny::sim::testing {

// Hue in degrees [0, 360), saturation and value in [0, 1] of an 8-bit RGB pixel.
inline void hue_sat(const std::uint8_t* px, double* hue, double* sat, double* value) {
  const double r = px[0] / 255.0, g = px[1] / 255.0, b = px[2] / 255.0;
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), c = mx - mn;
  *value = mx;
  *sat = mx > 0 ? c / mx : 0;
  if (c <= 0) {
    *hue = 0;
  } else if (mx == r) {
    *hue = 60 * std::fmod((g - b) / c + 6, 6);
  } else if (mx == g) {
    *hue = 60 * ((b - r) / c + 2);
  } else {
    *hue = 60 * ((r - g) / c + 4);
  }
}

}  // namespace ontogeny::sim::testing
