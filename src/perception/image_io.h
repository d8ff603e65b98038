#pragma once
// Encoding camera images for reports.

#include <cstdint>
#include <vector>

#include "body/image.h"

namespace ontogeny::perception {

// PNG bytes of an RGB image; empty for an empty image.
std::vector<std::uint8_t> encode_png(const body::ImageRGB& image);
// The RGB image in PNG (or any format OpenCV reads) bytes; empty when they are not an image.
body::ImageRGB decode_png(const std::vector<std::uint8_t>& bytes);

}  // namespace ontogeny::perception
