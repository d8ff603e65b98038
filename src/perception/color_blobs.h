#pragma once
// Colour-blob detection: the visual sensor (VS) of paper 001 sees green markers and objects on a
// white table. The only module that uses OpenCV; its interface speaks Eigen and body/ types.

#include <Eigen/Core>
#include <vector>

#include "body/image.h"

namespace ontogeny::perception {

// A colour class in HSV. Hue in degrees [0, 360), saturation and value in [0, 1]. A range whose
// h_min > h_max wraps through 0 (reds).
struct HsvRange {
  double h_min = 90.0, h_max = 150.0;
  double s_min = 0.4, s_max = 1.0;
  double v_min = 0.25, v_max = 1.0;
};

// Green as the fingertip marker and the objects are painted.
inline HsvRange green() { return {}; }

struct Blob {
  Eigen::Vector2d centroid;                 // pixels, origin top-left, x right, y down
  double area = 0.0;                        // pixels
  int x = 0, y = 0, width = 0, height = 0;  // bounding box, pixels
};

// Connected regions of `range` with at least `min_area` pixels, largest first. A buffer that does
// not match the image's size is a failed check (core::InternalError).
std::vector<Blob> find_color_blobs(const body::ImageRGB& image, const HsvRange& range,
                                   int min_area);

// Blobs of `after` that have no counterpart in `before` (no blob of `before` with its centroid
// within `match_px`): what appeared or moved while the eye stood still. Largest first.
std::vector<Blob> find_new_blobs(const std::vector<Blob>& before, const std::vector<Blob>& after,
                                 double match_px);

}  // namespace ontogeny::perception
