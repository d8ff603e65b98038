#include "perception/stereo_match.h"

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/check.h"

namespace ontogeny::perception {
namespace {

cv::Mat wrap(const body::ImageRGB& image) {
  return cv::Mat(image.height, image.width, CV_8UC3,
                 const_cast<std::uint8_t*>(image.pixels.data()));
}

cv::Mat grey(const body::ImageRGB& image, double smoothing_px) {
  const cv::Mat rgb = wrap(image);
  cv::Mat out;
  cv::cvtColor(rgb, out, cv::COLOR_RGB2GRAY);
  if (smoothing_px > 0.0) cv::GaussianBlur(out, out, cv::Size(), smoothing_px);
  return out;
}

}  // namespace

body::ImageRGB change_image(const body::ImageRGB& before, const body::ImageRGB& after) {
  ONTOGENY_CHECK(before.width == after.width && before.height == after.height,
                 "change_image: frames of {}x{} and {}x{}", before.width, before.height,
                 after.width, after.height);
  body::ImageRGB out(after.width, after.height);
  cv::Mat into = wrap(out);
  cv::absdiff(wrap(before), wrap(after), into);
  return out;
}

std::optional<Eigen::Vector2d> match_on_row(const body::ImageRGB& left, const body::ImageRGB& right,
                                            const Eigen::Vector2d& left_px,
                                            const StereoMatchOptions& o) {
  ONTOGENY_CHECK(left.width == right.width && left.height == right.height && !left.empty(),
                 "match_on_row: images of {}x{} and {}x{}", left.width, left.height, right.width,
                 right.height);
  ONTOGENY_CHECK(
      o.patch_px >= 3 && o.patch_px % 2 == 1 && o.row_tolerance_px >= 0 && o.smoothing_px >= 0.0,
      "match_on_row: patch_px must be odd and >= 3, row_tolerance_px and "
      "smoothing_px >= 0");
  const int half = o.patch_px / 2;
  const int x = static_cast<int>(std::lround(left_px.x()));
  const int y = static_cast<int>(std::lround(left_px.y()));
  if (x - half < 0 || y - half < 0 || x + half >= left.width || y + half >= left.height) {
    return std::nullopt;
  }
  const cv::Mat l = grey(left, o.smoothing_px), r = grey(right, o.smoothing_px);
  const cv::Mat patch = l(cv::Rect(x - half, y - half, o.patch_px, o.patch_px));
  cv::Scalar mean, sd;
  cv::meanStdDev(patch, mean, sd);
  if (!(sd[0] >= o.min_contrast)) return std::nullopt;
  const int top = std::max(0, y - half - o.row_tolerance_px);
  const int bottom = std::min(right.height, y + half + o.row_tolerance_px + 1);
  cv::Mat scores;
  cv::matchTemplate(r(cv::Range(top, bottom), cv::Range::all()), patch, scores,
                    cv::TM_CCOEFF_NORMED);
  double best = 0.0;
  cv::Point at;
  cv::minMaxLoc(scores, nullptr, &best, nullptr, &at);
  if (!(best >= o.min_score)) return std::nullopt;
  return Eigen::Vector2d(at.x + half, top + at.y + half);
}

}  // namespace ontogeny::perception
