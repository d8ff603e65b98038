#pragma once
// Range-image object segmentation (paper 003, Sec. II-C): from one frame of a time-of-flight
// range camera (the paper's SwissRanger SR-4000, 176x144 pixels) to one point cloud per object on
// the table, in the robot frame.
//
// The pipeline, in the paper's order:
//  1. confidence filter: pixels whose confidence is below a threshold are dropped;
//  2. region of interest: only points in the volume over the table are kept;
//  3. dark-pixel removal: the table is black and range readings on black surfaces are noisy, so
//     pixels of low amplitude (brightness) are dropped;
//  4. connected components: the remaining points are grouped so that points closer than 2 cm
//     (a chain of them) share an object and objects further apart than 2 cm are split. The links
//     are 3D distances between points (not only between neighbouring pixels), so a thin strip of
//     table pixels between two touching objects does not split them;
//  5. boundary removal: the pixels on the rim of each object's image region are dropped (mixed
//     pixels at depth edges are the noisiest);
//  6. median then Gaussian filters, 5x5, on the depth of each object, each window using only the
//     pixels of the same object and the same surface (depth within edge_depth of the centre's);
//  7. the filtered depths are back-projected into the robot frame.
//
// Frames and units. Depth is metres along the optical axis. Pixel (u, v) has its centre at
// (u + 0.5, v + 0.5) (the convention of body::CameraIntrinsics and MujocoBody), so its ray in the
// camera's optical frame C (x right, y down, z forward) is ((u + 0.5 - cx) / fx,
// (v + 0.5 - cy) / fy, 1). X_RC maps C into the robot frame R.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "body/image.h"
#include "body/range_frame.h"

namespace ontogeny::perception {

// One frame of a range camera (body/range_frame.h: depth, confidence, amplitude). The type lives
// in body/ so that sim/ can produce frames without depending on perception/.
using RangeFrame = body::RangeFrame;

struct RangeSegmentationOptions {
  // Confidence below this drops the pixel. The paper's threshold is "empirically selected"; 0.5
  // is the middle of the scale.
  float min_confidence = 0.5f;
  // The volume over the table, robot frame, metres. Default: nothing (set it from the table).
  Eigen::AlignedBox3d region_of_interest{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  // Amplitude below this is a dark pixel (the black table, black objects).
  float min_amplitude = 0.15f;
  double link_distance = 0.02;  // m: the paper's 2 cm
  int boundary_width = 1;       // pixel rings removed from each object's rim
  int median_window = 5;        // odd; 1 switches the median filter off
  int gaussian_window = 5;      // odd; 1 switches the Gaussian filter off
  // OpenCV's default for a 5x5 kernel: 0.3 ((5 - 1) / 2 - 1) + 0.8.
  double gaussian_sigma = 1.1;
  // m: a filter window takes only the pixels whose depth is within this of its centre's, so
  // depth edges inside one object (a handle in front of the body) are kept, not blurred into a
  // sheet. Ours (the paper does not say); the paper's 2 cm link. Infinity: the whole window.
  double edge_depth = 0.02;
  // Components with fewer pixels (before boundary removal) are specks, not objects.
  int min_pixels = 30;
  std::string validate() const;  // "" or a message naming the field
};

// One object: its points and the pixels they came from, in the same order.
struct ObjectCloud {
  std::vector<Eigen::Vector3d> points_R;  // m, robot frame, after filtering
  std::vector<Eigen::Vector2i> pixels;    // (u, v)
  Eigen::Vector3d centroid_R = Eigen::Vector3d::Zero();
  int size() const { return static_cast<int>(points_R.size()); }
};

struct RangeSegmentation {
  // Largest first (ties: the one whose first pixel comes first in row-major order).
  std::vector<ObjectCloud> objects;
  // Per pixel: the index of its object in `objects`, or -1.
  std::vector<int> labels;
  // Per pixel: the object whose component held it before boundary removal (its removed rim
  // included), or -1.
  std::vector<int> extent;
  // Pixels removed at each step (each pixel is counted at the first step that removes it).
  int no_reading = 0;
  int low_confidence = 0;
  int outside_roi = 0;
  int dark = 0;
  int small_component = 0;
  int boundary = 0;
};

// The ray of pixel (u, v) scaled to `depth` along the optical axis: the point in frame C.
Eigen::Vector3d back_project(const body::CameraIntrinsics& camera, double u, double v,
                             double depth);

// Runs the pipeline above. Invalid options, non-positive intrinsics, or channels whose sizes do
// not match the intrinsics are a failed check (core::InternalError; the message names the
// channel, expected and found sizes). An empty depth image (a dropped frame) gives no objects.
RangeSegmentation segment_range_image(const RangeFrame& frame, const body::CameraIntrinsics& camera,
                                      const Eigen::Isometry3d& X_RC,
                                      const RangeSegmentationOptions& options);

}  // namespace ontogeny::perception
