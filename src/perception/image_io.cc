#include "perception/image_io.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace ontogeny::perception {

std::vector<std::uint8_t> encode_png(const body::ImageRGB& image) {
  if (image.empty()) return {};
  const cv::Mat rgb(image.height, image.width, CV_8UC3,
                    const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);  // OpenCV writes BGR
  std::vector<std::uint8_t> out;
  cv::imencode(".png", bgr, out);
  return out;
}

body::ImageRGB decode_png(const std::vector<std::uint8_t>& bytes) {
  if (bytes.empty()) return {};
  const cv::Mat bgr = cv::imdecode(bytes, cv::IMREAD_COLOR);
  if (bgr.empty()) return {};
  body::ImageRGB image(bgr.cols, bgr.rows);
  cv::Mat rgb(bgr.rows, bgr.cols, CV_8UC3, image.pixels.data());
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return image;
}

}  // namespace ontogeny::perception
