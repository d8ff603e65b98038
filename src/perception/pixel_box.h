#pragma once
// A rectangle of an image, in pixels.

namespace ontogeny::perception {

// Columns x .. x + width - 1, rows y .. y + height - 1.
struct PixelBox {
  int x = 0, y = 0, width = 0, height = 0;
};

}  // namespace ontogeny::perception
