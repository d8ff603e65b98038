#pragma once
// Encoding camera images for reports.

#include <cstdint>
#include <vector>

#include "body/image.h"

namespace ontogeny::perception {

// PNG bytes of an RGB image; empty for an empty image.
std::vector<std::uint8_t> encode_png(const body::ImageRGB& image);

}  // namespace ontogeny::perception
