#pragma once
// Images as the Body interface delivers them: plain buffers, no OpenCV, no MuJoCo.

#include <cstdint>
#include <vector>

namespace ontogeny::body {

// Pinhole intrinsics of a camera image, in pixels. Pixel (0,0) is the top-left corner;
// x grows to the right, y grows downward.
struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0.0;  // focal length, pixels
  double fy = 0.0;
  double cx = 0.0;  // principal point, pixels
  double cy = 0.0;
};

// 8-bit RGB image, row-major, top row first, 3 bytes a pixel.
struct ImageRGB {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;

  ImageRGB() = default;
  ImageRGB(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 3, 0) {}
  bool empty() const { return pixels.empty(); }
  std::uint8_t* at(int x, int y) { return &pixels[(static_cast<std::size_t>(y) * width + x) * 3]; }
  const std::uint8_t* at(int x, int y) const {
    return &pixels[(static_cast<std::size_t>(y) * width + x) * 3];
  }
};

// Depth along the optical axis in metres, row-major, top row first. 0 means no reading.
struct DepthImage {
  int width = 0;
  int height = 0;
  std::vector<float> metres;
};

}  // namespace ontogeny::body
