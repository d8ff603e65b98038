#pragma once
// Binocular fixation (paper 000: the robot "fixates on a visual feature ... with both eyes";
// ../shared/specs/paper000-rest.md §4.2, a reconstruction). Once the left eye has the target at
// its centre (SaccadeLearner::fixate), the vergence turns the right eye onto it while the version
// turns by half as much the other way, so that the left eye stays put: in the iCub's coupling the
// left eye's yaw is version - vergence / 2 and the right eye's version + vergence / 2.
//
// Each iteration reads x_r, the target's horizontal offset from the right image's centre (pixels,
// right positive), and steps the vergence by -g x_r (and the version by half that). The gain g
// (rad per pixel) starts at initial_gain and is re-estimated after each step by the secant rule
// from the change of x_r it caused, clamped to [min_gain, max_gain]. Converged when |x_r| <=
// tolerance_px; it fails when the target is lost or after max_iterations.

#include <functional>
#include <optional>
#include <string>

#include "body/body.h"

namespace ontogeny::learning::saccades {

struct VergenceOptions {
  std::string eye_group = "eyes";
  int version_index = 1;   // in the eye group
  int vergence_index = 2;  // in the eye group; positive turns the eyes towards each other
  double initial_gain = 1.0 / 300.0;  // rad per pixel
  double min_gain = 1.0 / 600.0;
  double max_gain = 1.0 / 150.0;
  double tolerance_px = 2.0;
  int max_iterations = 8;
  double move_timeout = 0.5;  // s for the eyes to arrive after each step
  std::string validate() const;
};

struct VergenceResult {
  bool converged = false;
  int iterations = 0;
  double vergence = 0.0;   // rad at the end
  double offset_px = 0.0;  // the last x_r read (NaN if the target was never found)
};

// `locate_right`: x_r now, or nullopt when the right eye does not see the target. Invalid
// options are a failed check (core::InternalError).
VergenceResult converge_eyes(body::Body& body,
                             const std::function<std::optional<double>()>& locate_right,
                             const VergenceOptions& options = {});

}  // namespace ontogeny::learning::saccades
