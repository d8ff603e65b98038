#pragma once
// Which points of a perceived object have a neighbourhood that the view cuts off (issue 15, for
// paper 003's handle classifier, learning/scaffolding/handle_classifier.h).
//
// The classifier calls a point thin when its neighbours within delta spread along a curve rather
// than over a surface. A single range view shows only part of each neighbourhood, and two kinds
// of cut make a surface point look thin without being thin:
//  - occluded: a nearer surface hides part of the neighbourhood (the body's wall beside a
//    handle that stands in front of it; another object in front). In the range image that is an
//    occluding edge, a depth step of at least `occluder_jump` between pixels at most two apart,
//    whose near side lies within the neighbourhood's image disc and at least `occluder_jump`
//    nearer than the point;
//  - cut: the segmentation removed readings inside the neighbourhood (the table cut 5 mm over the
//    table top and the dark table itself, an object it touches): some pixel in the disc that is
//    not the object's (its component before boundary removal, rim included), with a reading whose
//    back-projected point lies within `radius` of the point.
// The true silhouette, where the surface turns away or ends against the background, cuts
// neither: the background is farther and, by the link distance, further than 2 cm away.
//
// Frames and units as in range_image.h: depth metres along the optical axis, points in the robot
// frame R, X_RC the camera's optical frame in R.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "perception/range_image.h"

namespace ontogeny::perception {

struct TruncationOptions {
  double radius = 0.02;  // m: the neighbourhood (the handle classifier's delta)
  // m: the least depth step of an occluding edge, and how much nearer than the point it must
  // lie. Chosen on held-out seeds 11-16 of `scaffolding` (docs/experiments/scaffolding.md):
  // 2-3 cm also bar much of the handles, whose loops and the body beside them step by that
  // much; from 5 cm on the body's strips beside the handle come back.
  double occluder_jump = 0.04;
  std::string validate() const;  // "" or a message naming the field
};

// One flag per point of the object, in the order of its ObjectCloud.
struct NeighbourhoodTruncation {
  std::vector<bool> occluded;
  std::vector<bool> cut;
  bool truncated(std::size_t i) const { return occluded[i] || cut[i]; }
  int count() const;  // points truncated either way
};

// The flags of object `object` of `segmentation` (segment_range_image of `frame` with the same
// camera and X_RC). Invalid options, an object index out of range or a segmentation of another
// frame size are a failed check (core::InternalError).
NeighbourhoodTruncation truncated_neighbourhoods(const RangeFrame& frame,
                                                 const body::CameraIntrinsics& camera,
                                                 const Eigen::Isometry3d& X_RC,
                                                 const RangeSegmentation& segmentation, int object,
                                                 const TruncationOptions& options);

}  // namespace ontogeny::perception
