#pragma once
// One frame of a time-of-flight range camera (paper 003's SwissRanger SR-4000): depth plus the two
// per-pixel channels such a camera also delivers. Lives in body/ so that a simulator (sim/) can
// produce it and perception (perception/range_image.h) can consume it without either depending on
// the other.

#include <vector>

#include "body/image.h"

namespace ontogeny::body {

// All three channels are width x height, row-major, top row first.
struct RangeFrame {
  DepthImage depth;               // metres along the optical axis; 0 (or non-finite): no reading
  std::vector<float> confidence;  // [0, 1]; empty: every reading is trusted
  std::vector<float> amplitude;   // brightness in [0, 1]; empty: no dark-pixel removal
};

}  // namespace ontogeny::body
