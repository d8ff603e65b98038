#pragma once
// The four low-level feature detectors of paper 000 (Sec. II-C, "VisionLib"): colour targets
// (a connected region in an HSV range, its average colour and size), brightness targets (Value
// above a threshold, size), edge shapes (Canny edges closing a convex region: its perimeter and
// the distances between its two extreme horizontal and its two extreme vertical points) and
// motion targets (the difference of consecutive frames: size and direction of motion, the shift
// by block matching over the changed pixels). Size thresholds reject noise. Edge shapes are either
// the closed outlines as traced, or (FeatureOptions::edge_prune_px) the regions the edges enclose
// with lines and open curves pruned, so that a toy whose outline touches a line of the room is
// still a shape. They run on the developed image of the current stage
// (perception/developing_vision.h), whose field mask keeps the field's rim from counting as an
// edge.
//
// Retina coordinates: retina_px is in pixels, continuous, top-left corner of the image at (0, 0)
// (pixel (i, j) spans [i, i+1) x [j, j+1)), x right, y down, as body::CameraIntrinsics.
// retina is normalised: (0, 0) at the image centre, -1 / +1 at the left / right and top / bottom
// edges: retina = (retina_px - size / 2) / (size / 2).

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "body/image.h"
#include "perception/color_blobs.h"
#include "perception/developing_vision.h"

namespace ontogeny::perception {

struct ColourTarget {
  int colour = 0;             // index into FeatureOptions::colours
  Eigen::Vector2d retina_px;  // centroid
  Eigen::Vector2d retina;
  double area_px = 0.0;
  Eigen::Vector3d mean_rgb;   // average colour of the region, 0-255 per channel
  double mean_hue_deg = 0.0;  // its hue [0, 360), saturation and value [0, 1]
  double mean_saturation = 0.0;
  double mean_value = 0.0;
};

struct BrightTarget {
  Eigen::Vector2d retina_px;  // centroid
  Eigen::Vector2d retina;
  double area_px = 0.0;
  double mean_value = 0.0;  // [0, 1]
};

struct EdgeShape {
  Eigen::Vector2d retina_px;  // centroid of the convex hull
  Eigen::Vector2d retina;
  double perimeter_px = 0.0;   // of the convex hull
  double horizontal_px = 0.0;  // distance between the leftmost and the rightmost hull points
  double vertical_px = 0.0;    // distance between the topmost and the bottommost hull points
  double area_px = 0.0;        // of the convex hull
};

struct MotionTarget {
  Eigen::Vector2d retina_px;  // where the moving thing is now (centre of the changed region,
                              // advanced by half the shift)
  Eigen::Vector2d retina;
  double area_px = 0.0;       // pixels that changed
  Eigen::Vector2d shift_px;   // displacement from the previous frame to this one, pixels
  Eigen::Vector2d direction;  // shift_px normalised; zero when no shift could be measured
};

struct Features {
  std::vector<ColourTarget> colour;  // each list largest first
  std::vector<BrightTarget> bright;
  std::vector<EdgeShape> edges;
  std::vector<MotionTarget> motion;
};

struct FeatureOptions {
  // Colour classes: red (wraps through 0), yellow, green, blue by default.
  std::vector<HsvRange> colours = {{340.0, 20.0, 0.5, 1.0, 0.25, 1.0},
                                   {40.0, 70.0, 0.5, 1.0, 0.25, 1.0},
                                   {90.0, 150.0, 0.4, 1.0, 0.25, 1.0},
                                   {200.0, 250.0, 0.5, 1.0, 0.25, 1.0}};
  int min_colour_area_px = 20;
  double bright_value = 0.95;  // Value [0, 1] at or above which a pixel is bright
  int min_bright_area_px = 20;
  double canny_low = 40.0;  // Canny hysteresis thresholds on 8-bit grey gradients
  double canny_high = 120.0;
  int min_edge_area_px = 80;  // convex hull area
  double min_solidity = 0.8;  // enclosed area / hull area: closed and (nearly) convex outlines
  // 0: shapes are the outlines that close around a convex region (their contour, as traced). > 0:
  // shapes are the regions the edges enclose, filled and opened by a disc of this radius (px),
  // which prunes lines and open curves: an outline that a long line of the room touches is then
  // still a shape of its own.
  int edge_prune_px = 0;
  int edge_gap_px = 1;        // outline gaps closed: a square of 2 * this + 1 px (1: 3x3)
  int motion_threshold = 25;  // change (0-255) of any channel that counts as motion
  int min_motion_area_px = 20;

  // "" or a message naming the first bad field.
  std::string validate() const;
};

// The four detectors, with working buffers reused from frame to frame; detect() remembers the
// frame for the next call's motion. Not thread-safe; use one per camera.
class FeatureDetectors {
 public:
  // A failed check (core::InternalError) if options.validate() fails.
  explicit FeatureDetectors(FeatureOptions options = {});
  ~FeatureDetectors();
  FeatureDetectors(const FeatureDetectors&) = delete;
  FeatureDetectors& operator=(const FeatureDetectors&) = delete;

  // All four on `image`; motion against the previous call's image (none on the first call, after
  // reset(), or after an image of another size). `field_mask` (width * height bytes, 0 = outside
  // the field), if given, limits every detector to the field. An empty image (a dropped frame)
  // gives no targets and forgets the previous frame. A buffer that does not match its size or a
  // mask of the wrong size is a failed check (core::InternalError).
  Features detect(const body::ImageRGB& image,
                  const std::vector<std::uint8_t>* field_mask = nullptr);
  // The same on a developed image, with its field mask; where its field box is set, only the
  // box and a margin are looked at (the same targets, less work).
  Features detect(const DevelopedImage& developed);
  // Forget the previous frame (call after the eyes moved: ego-motion is not target motion).
  void reset();

  // The detectors one at a time (no state).
  std::vector<ColourTarget> colour_targets(const body::ImageRGB& image,
                                           const std::vector<std::uint8_t>* field_mask = nullptr);
  std::vector<BrightTarget> bright_targets(const body::ImageRGB& image,
                                           const std::vector<std::uint8_t>* field_mask = nullptr);
  std::vector<EdgeShape> edge_shapes(const body::ImageRGB& image,
                                     const std::vector<std::uint8_t>* field_mask = nullptr);
  std::vector<MotionTarget> motion_targets(const body::ImageRGB& previous,
                                           const body::ImageRGB& current,
                                           const std::vector<std::uint8_t>* field_mask = nullptr);

  const FeatureOptions& options() const { return options_; }

 private:
  Features detect_in(const body::ImageRGB& image, const std::vector<std::uint8_t>* field_mask,
                     const PixelBox* field_box);
  // How far beyond the field's box the detectors must look to find what they find on the whole.
  int field_margin_px() const;

  struct Impl;
  FeatureOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ontogeny::perception
