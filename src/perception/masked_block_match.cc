#include "perception/masked_block_match.h"

#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/check.h"

namespace ontogeny::perception {
namespace {

constexpr std::int64_t kNoLimit = std::numeric_limits<std::int64_t>::max();
constexpr int kFirstPassStride = 8;  // the bounding pass reads every 8th masked pixel

// The mask's pixels: each one's byte offset in `previous` at placement (0, 0), and its value in
// `current`.
struct MaskedPixels {
  std::vector<int> offset;
  std::vector<int> value;  // 3 a pixel
};

void check_boxes(const PixelBox& search, const PixelBox& box) {
  ONTOGENY_CHECK(
      search.width >= box.width && search.height >= box.height && box.width > 0 && box.height > 0,
      "masked block match: a {}x{} box does not fit a {}x{} search area", box.width, box.height,
      search.width, search.height);
}

MaskedPixels gather(const std::uint8_t* current, int width, const PixelBox& search,
                    const PixelBox& box, const std::uint8_t* mask) {
  MaskedPixels m;
  for (int r = 0; r < box.height; ++r) {
    for (int c = 0; c < box.width; ++c) {
      if (mask[r * box.width + c] == 0) continue;
      m.offset.push_back(((search.y + r) * width + search.x + c) * 3);
      const std::uint8_t* v = current + ((box.y + r) * width + box.x + c) * 3;
      m.value.insert(m.value.end(), {v[0], v[1], v[2]});
    }
  }
  return m;
}

// The sum of squared differences at the placement whose byte offset is `at`, over every
// `stride`-th masked pixel; once it passes `limit` it is returned as it stands.
std::int64_t sum_at(const std::uint8_t* previous, const MaskedPixels& m, int at, std::int64_t limit,
                    int stride) {
  std::int64_t sum = 0;
  const int n = static_cast<int>(m.offset.size());
  for (int k = 0; k < n; k += stride) {
    const std::uint8_t* p = previous + at + m.offset[static_cast<std::size_t>(k)];
    const int* v = &m.value[3 * static_cast<std::size_t>(k)];
    const int d0 = v[0] - p[0], d1 = v[1] - p[1], d2 = v[2] - p[2];
    sum += d0 * d0 + d1 * d1 + d2 * d2;
    if (sum > limit) return sum;
  }
  return sum;
}

}  // namespace

Eigen::Vector2i masked_ssd_argmin(const std::uint8_t* previous, const std::uint8_t* current,
                                  int width, const PixelBox& search, const PixelBox& box,
                                  const std::uint8_t* mask) {
  check_boxes(search, box);
  const MaskedPixels m = gather(current, width, search, box, mask);
  const int nx = search.width - box.width + 1, ny = search.height - box.height + 1;
  auto at = [&](int k) { return ((k / nx) * width + k % nx) * 3; };
  // A bound: the best placement over every 8th pixel, its full sum.
  int best_k = 0;
  std::int64_t rough = kNoLimit;
  for (int k = 0; k < nx * ny; ++k) {
    const std::int64_t s = sum_at(previous, m, at(k), rough, kFirstPassStride);
    if (s < rough) rough = s, best_k = k;
  }
  std::int64_t best = sum_at(previous, m, at(best_k), kNoLimit, 1);
  // The exact minimiser, the first in row-major order among equals: a placement before the
  // best so far wins on an equal sum, one after it only on a smaller one.
  for (int k = 0; k < nx * ny; ++k) {
    if (k == best_k) continue;
    const std::int64_t limit = k < best_k ? best : best - 1;
    const std::int64_t s = sum_at(previous, m, at(k), limit, 1);
    if (s <= limit) best = s, best_k = k;
  }
  return {best_k % nx, best_k / nx};
}

Eigen::Vector2i masked_ssd_argmin_by_opencv(const std::uint8_t* previous,
                                            const std::uint8_t* current, int width, int height,
                                            const PixelBox& search, const PixelBox& box,
                                            const std::uint8_t* mask) {
  check_boxes(search, box);
  auto* prev_data = const_cast<std::uint8_t*>(previous);  // OpenCV only reads through these
  auto* cur_data = const_cast<std::uint8_t*>(current);
  auto* mask_data = const_cast<std::uint8_t*>(mask);
  const cv::Mat prev(height, width, CV_8UC3, prev_data), cur(height, width, CV_8UC3, cur_data);
  const cv::Mat mask_mat(box.height, box.width, CV_8UC1, mask_data);
  cv::Mat cost;
  cv::matchTemplate(prev(cv::Rect(search.x, search.y, search.width, search.height)),
                    cur(cv::Rect(box.x, box.y, box.width, box.height)), cost, cv::TM_SQDIFF,
                    mask_mat);
  cv::Point best;
  cv::minMaxLoc(cost, nullptr, nullptr, &best, nullptr);
  return {best.x, best.y};
}

Eigen::Matrix<std::int64_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> masked_ssd_all(
    const std::uint8_t* previous, const std::uint8_t* current, int width, const PixelBox& search,
    const PixelBox& box, const std::uint8_t* mask) {
  check_boxes(search, box);
  const MaskedPixels m = gather(current, width, search, box, mask);
  const int nx = search.width - box.width + 1, ny = search.height - box.height + 1;
  Eigen::Matrix<std::int64_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> all(ny, nx);
  for (int py = 0; py < ny; ++py) {
    for (int px = 0; px < nx; ++px) {
      all(py, px) = sum_at(previous, m, (py * width + px) * 3, kNoLimit, 1);
    }
  }
  return all;
}

}  // namespace ontogeny::perception
