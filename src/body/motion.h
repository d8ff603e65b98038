#pragma once
// Motion helpers every learner needs, written once against the Body interface.

#include <functional>
#include <string_view>

#include "body/body.h"

namespace ontogeny::body {

struct MoveOptions {
  double tolerance = 0.005;    // rad: every joint within this of its target counts as arrived
  double settle_speed = 0.05;  // rad/s: and every joint slower than this
  double timeout = 3.0;        // s of body time before giving up
};

struct MoveResult {
  bool reached = false;   // arrived within tolerance before the timeout
  bool stopped = false;   // the stop predicate fired
  double duration = 0.0;  // body seconds spent
};

// Commands `target` to `group` and lets time pass until the joints arrive, the timeout expires,
// or `stop_when` (checked every control period, may be empty) returns true.
MoveResult move_joints(Body& body, std::string_view group, const Eigen::VectorXd& target,
                       const MoveOptions& options = {},
                       const std::function<bool()>& stop_when = {});

}  // namespace ontogeny::body
