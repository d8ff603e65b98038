#pragma once
// Where the left eye's fixated patch lies in the right eye's image: the vergence cue of a
// binocular fixation by appearance (paper 000's vergence, spec §4.2), for things whose detector
// targets do not correspond between the eyes (a moving hand's blob covers different parts of it
// in the two views).

#include <Eigen/Core>
#include <optional>

#include "body/image.h"

namespace ontogeny::perception {

struct StereoMatchOptions {
  int patch_px = 31;          // the square patch around the left pixel (odd)
  int row_tolerance_px = 4;   // rows searched either side of the left pixel's row
  double min_score = 0.7;     // normalised cross-correlation below this is no match
  double min_contrast = 4.0;  // grey-level standard deviation a patch needs to be matched
  double smoothing_px = 0.0;  // both images blurred first by a Gaussian of this sigma (0: none)
};

// Per pixel and channel, |after - before|: what changed between two frames of one size (the
// wiggle's change that motion_correlation matches between the eyes).
body::ImageRGB change_image(const body::ImageRGB& before, const body::ImageRGB& after);

// The right image's pixel whose patch best matches, by zero-mean normalised cross-correlation of
// grey levels, the left image's patch around `left_px`, searched over the whole row band; nullopt
// where the left patch leaves the image or has too little contrast to match, or no score reaches
// min_score. The images must be of one size.
std::optional<Eigen::Vector2d> match_on_row(const body::ImageRGB& left, const body::ImageRGB& right,
                                            const Eigen::Vector2d& left_px,
                                            const StereoMatchOptions& options = {});

}  // namespace ontogeny::perception
