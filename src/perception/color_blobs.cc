#include "perception/color_blobs.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "core/check.h"
#include "core/profile.h"

namespace ontogeny::perception {
namespace {

cv::Mat threshold_hsv(const body::ImageRGB& image, const HsvRange& r) {
  // The const_cast is safe: OpenCV only reads through this header.
  const cv::Mat rgb(image.height, image.width, CV_8UC3,
                    const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat hsv;
  {
    const core::ProfileScope scope(core::ProfileSection::kImageConversion);
    cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  }  // 8-bit: H in [0,180), S and V in [0,255]
  auto h8 = [](double deg) { return deg / 2.0; };
  auto u8 = [](double unit) { return unit * 255.0; };
  cv::Mat mask;
  if (r.h_min <= r.h_max) {
    cv::inRange(hsv, cv::Scalar(h8(r.h_min), u8(r.s_min), u8(r.v_min)),
                cv::Scalar(h8(r.h_max), u8(r.s_max), u8(r.v_max)), mask);
  } else {  // wraps through 0
    cv::Mat a, b;
    cv::inRange(hsv, cv::Scalar(h8(r.h_min), u8(r.s_min), u8(r.v_min)),
                cv::Scalar(180, u8(r.s_max), u8(r.v_max)), a);
    cv::inRange(hsv, cv::Scalar(0, u8(r.s_min), u8(r.v_min)),
                cv::Scalar(h8(r.h_max), u8(r.s_max), u8(r.v_max)), b);
    mask = a | b;
  }
  return mask;
}

}  // namespace

std::vector<Blob> find_color_blobs(const body::ImageRGB& image, const HsvRange& range,
                                   int min_area) {
  if (image.empty()) return {};
  const core::ProfileScope scope(core::ProfileSection::kDetectors);
  const std::size_t bytes = static_cast<std::size_t>(image.width) * image.height * 3;
  ONTOGENY_CHECK(image.pixels.size() == bytes,
                 "find_color_blobs: image buffer does not match its size {}x{}: expected {} bytes, "
                 "got {}",
                 image.width, image.height, bytes, image.pixels.size());
  const cv::Mat mask = threshold_hsv(image, range);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<Blob> blobs;
  for (int i = 1; i < n; ++i) {  // label 0 is the background
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < min_area) continue;  // specks and anti-aliasing noise
    Blob b;
    b.centroid = {centroids.at<double>(i, 0), centroids.at<double>(i, 1)};
    b.area = area;
    b.x = stats.at<int>(i, cv::CC_STAT_LEFT);
    b.y = stats.at<int>(i, cv::CC_STAT_TOP);
    b.width = stats.at<int>(i, cv::CC_STAT_WIDTH);
    b.height = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    blobs.push_back(b);
  }
  std::sort(blobs.begin(), blobs.end(), [](const Blob& a, const Blob& b) {
    return a.area != b.area ? a.area > b.area : a.centroid.x() < b.centroid.x();
  });
  return blobs;
}

std::vector<Blob> find_new_blobs(const std::vector<Blob>& before, const std::vector<Blob>& after,
                                 double match_px) {
  std::vector<Blob> out;
  for (const Blob& a : after) {
    const bool seen = std::any_of(before.begin(), before.end(), [&](const Blob& b) {
      return (a.centroid - b.centroid).norm() <= match_px;
    });
    if (!seen) out.push_back(a);
  }
  return out;
}

}  // namespace ontogeny::perception
