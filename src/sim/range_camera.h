#pragma once
// A simulated time-of-flight range camera (paper 003's SwissRanger SR-4000: 176x144 pixels,
// 0.23 deg per pixel, 1 cm distance accuracy) on top of a MujocoBody camera.
//
// One render gives the true depth and the RGB image. The frame (body/range_frame.h) holds
//   depth       true depth + Gaussian noise of depth_noise_std (seeded: the caller's generator);
//   amplitude   the rendered brightness, mean of R, G, B in [0, 1] (a ToF camera's amplitude
//               image falls on dark surfaces the same way);
//   confidence  amplitude term x incidence term, in [0, 1]:
//                 amplitude term  min(1, amplitude / full_confidence_amplitude): dark surfaces
//                                 (the black table) return little light and read low;
//                 incidence term  1 up to full_confidence_incidence_deg between the view ray
//                                 and the surface normal, falling linearly to 0 at
//                                 zero_confidence_incidence_deg: grazing surfaces read low.
//               The normal is estimated from the true depth image: the cross product of the
//               back-projected neighbours' differences along u and v, each taken on the side
//               whose depth is closer (so that an object's rim pixels get the object's normal).
// Pixels where nothing is hit, or beyond max_range, have depth 0 and confidence 0.
// The SR-4000 datasheet gives the 1 cm accuracy; how confidence falls is our model (the paper
// says only that readings on black surfaces are noisy and filters on the camera's confidence).

#include <random>
#include <string>
#include <string_view>

#include "body/range_frame.h"
#include "sim/mujoco_body.h"

namespace ontogeny::sim {

struct RangeCameraOptions {
  double depth_noise_std = 0.01;  // m, the SR-4000's 1 cm
  double full_confidence_amplitude = 0.3;
  double full_confidence_incidence_deg = 60.0;
  double zero_confidence_incidence_deg = 88.0;
  double max_range = 5.0;  // m, the SR-4000's calibrated range
  // "" or a message naming the first bad field and its range.
  std::string validate() const;
};

// Renders `camera` of `body` and returns the range frame described above (width x height of the
// camera). Draws exactly width x height normal deviates from `rng`, one per pixel in row-major
// order, so frames are reproducible from the seed. Invalid options are a failed check
// (core::InternalError); throws body::UnknownNameError for an unknown camera.
body::RangeFrame capture_range(MujocoBody& body, std::string_view camera,
                               const RangeCameraOptions& options, std::mt19937_64& rng);

}  // namespace ontogeny::sim
