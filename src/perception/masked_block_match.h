#pragma once
// Masked block matching: where a region of the current frame was in the previous one.
//
// The motion detector asks, for each changed region, for the whole-pixel placement of the region's
// box in a search area of the previous frame that minimises the sum of squared differences over
// the region's pixels and the three channels. OpenCV's masked cv::matchTemplate (TM_SQDIFF)
// answers it through three float DFTs over the search area, and it was the largest single cost of
// the infant study at stage 10 (22 % of the run). Here the sums are exact integers, computed
// directly: a placement's sum stops as soon as it can no longer win, and a first pass over every
// 8th pixel finds the placement whose full sum bounds the others. The answer is the exact
// minimiser; among equal sums, the first in row-major order (as cv::minMaxLoc picks), where the
// float DFT's rounding (~1e-7 of sums up to ~1e9) could pick any of several near-equal ones.

#include <Eigen/Core>
#include <cstdint>

#include "perception/pixel_box.h"

namespace ontogeny::perception {

// `previous`, `current`: packed 3-byte pixels, `width` pixels a row, the same size. `mask`:
// box.width x box.height bytes, nonzero where a pixel of `box` (in `current`) counts. `search`
// (in `previous`) contains every placement: it is at least as large as `box`. Returns the
// placement (px, py), 0 <= px <= search.width - box.width and likewise py: the box's top-left at
// (search.x + px, search.y + py) in `previous`.
Eigen::Vector2i masked_ssd_argmin(const std::uint8_t* previous, const std::uint8_t* current,
                                  int width, const PixelBox& search, const PixelBox& box,
                                  const std::uint8_t* mask);

// The reference: cv::matchTemplate with the mask (TM_SQDIFF) and cv::minMaxLoc, as the motion
// detector did before (masked_block_match_test.cc checks the two against each other).
Eigen::Vector2i masked_ssd_argmin_by_opencv(const std::uint8_t* previous,
                                            const std::uint8_t* current, int width, int height,
                                            const PixelBox& search, const PixelBox& box,
                                            const std::uint8_t* mask);

// Every placement's exact sum, row-major ((search.height - box.height + 1) rows), for tests.
Eigen::Matrix<std::int64_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> masked_ssd_all(
    const std::uint8_t* previous, const std::uint8_t* current, int width, const PixelBox& search,
    const PixelBox& box, const std::uint8_t* mask);

}  // namespace ontogeny::perception
