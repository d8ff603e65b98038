#include "body/motion.h"

namespace ontogeny::body {

MoveResult move_joints(Body& body, std::string_view group, const Eigen::VectorXd& target,
                       const MoveOptions& options, const std::function<bool()>& stop_when) {
  const JointGroupInfo& info = body.joint_group(group);
  // Targets beyond the limits can never be reached; aim for the clamped point instead.
  const Eigen::VectorXd goal = target.cwiseMax(info.lower).cwiseMin(info.upper);
  body.command_positions(group, goal);
  MoveResult result;
  const double start = body.time();
  const double dt = body.control_period();
  while (body.time() - start < options.timeout) {
    body.advance(dt);
    if (stop_when && stop_when()) {
      result.stopped = true;
      break;
    }
    const double error = (body.joint_positions(group) - goal).cwiseAbs().maxCoeff();
    const double speed = body.joint_velocities(group).cwiseAbs().maxCoeff();
    if (error <= options.tolerance && speed <= options.settle_speed) {
      result.reached = true;
      break;
    }
  }
  result.duration = body.time() - start;
  return result;
}

}  // namespace ontogeny::body
