#include "learning/saccades/vergence.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "body/motion.h"
#include "core/check.h"

namespace ontogeny::learning::saccades {

std::string VergenceOptions::validate() const {
  if (!(min_gain > 0.0 && min_gain <= initial_gain && initial_gain <= max_gain)) {
    return fmt::format(
        "VergenceOptions: need 0 < min_gain <= initial_gain <= max_gain, got {}, "
        "{}, {}",
        min_gain, initial_gain, max_gain);
  }
  if (!(tolerance_px > 0.0)) {
    return fmt::format("VergenceOptions: tolerance_px must be > 0, got {}", tolerance_px);
  }
  if (max_iterations < 1) {
    return fmt::format("VergenceOptions: max_iterations must be >= 1, got {}", max_iterations);
  }
  if (!(move_timeout > 0.0)) {
    return fmt::format("VergenceOptions: move_timeout must be > 0, got {}", move_timeout);
  }
  return "";
}

VergenceResult converge_eyes(body::Body& body,
                             const std::function<std::optional<double>()>& locate_right,
                             const VergenceOptions& o) {
  const std::string problem = o.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
  VergenceResult out;
  out.offset_px = std::nan("");
  double gain = o.initial_gain;
  std::optional<double> x = locate_right();
  body::MoveOptions move;
  move.timeout = o.move_timeout;
  while (x) {
    out.offset_px = *x;
    if (std::abs(*x) <= o.tolerance_px) {
      out.converged = true;
      break;
    }
    if (out.iterations >= o.max_iterations) break;
    Eigen::VectorXd q = body.joint_positions(o.eye_group);
    const double step = -gain * *x;
    q[o.vergence_index] += step;
    q[o.version_index] += step / 2.0;  // the left eye's yaw, version - vergence / 2, holds
    body::move_joints(body, o.eye_group, q, move);
    ++out.iterations;
    const std::optional<double> next = locate_right();
    // Secant: the step moved x_r by (next - x); the gain that zeroes x_r is step / that.
    if (next && *next != *x) gain = std::clamp(step / (*next - *x), o.min_gain, o.max_gain);
    x = next;
  }
  out.vergence = body.joint_positions(o.eye_group)[o.vergence_index];
  return out;
}

}  // namespace ontogeny::learning::saccades
