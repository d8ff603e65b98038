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

}  // namespace ontogeny::perception
