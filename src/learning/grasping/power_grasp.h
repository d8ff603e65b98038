#pragma once
// The reflexive power grasp of paper 000 (Alg. 2) and its hand-closure measure (Table IV).
//
// A power grasp starts from an open hand and closes the thumb and every finger at once. Each
// iteration (every `period` s) reads the touch sensors; per grasp joint j:
//   - j's digit touches something: vel_j = 0, and j stops for good;
//   - from the third iteration on (the servos' start-up), j moved by at most j_thresh_deg since
//     the last iteration: it is stalled against a surface, vel_j = 0, it stops;
//   - else w = |enc_j - enc_j^MAX| (degrees to its closed limit); w <= done_tol_deg: it is
//     closed, it stops; else vel_j = gain * w deg/s ("the closer to the hand closed posture the
//     fingers are, the slower").
// The loop ends when every joint has stopped (the paper's n = 0, each joint counted once) or
// after max_seconds. Closure is c = 100 * mean_j (enc_j - lower_j) / (upper_j - lower_j), in %.
//
// The pseudocode's "if diff_j > jThresh" reads a stall test; its "w > 0" never fails for an
// exponential approach, hence done_tol_deg (reconstructions, ../shared/specs/paper000-rest.md
// §4.7 and §9). Body only: which joints close and which sensor belongs to which digit are a
// HandLayout the caller gives (body/icub_hand.h has the iCub's).

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "body/body.h"

namespace ontogeny::learning::grasping {

// Which joints of a hand group close in a power grasp, and what senses each one's digit.
struct HandLayout {
  std::string group;              // the hand's joint group
  std::vector<int> grasp_joints;  // indices into the group, closing towards their upper limit
  // Per grasp joint: the touch sensors of its digit (any above threshold: the digit touches).
  std::vector<std::vector<std::string>> digit_sensors;
  std::vector<std::string> palm_sensors;  // trigger the reflex; not a digit
  std::vector<int> held_open;             // indices commanded to their lower limit (abduction)
};

struct PowerGraspOptions {
  double period = 0.05;           // s per iteration
  double touch_threshold = 0.05;  // N: a touch
  double j_thresh_deg = 0.05;     // deg per iteration: at most this, a joint has stalled
  int grace_iterations = 3;       // no stall test before this iteration (servo start-up)
  double done_tol_deg = 1.0;      // deg from the closed limit: closed
  double gain = 0.5;              // 1/s: vel = gain * w (the paper's "w * .5")
  double max_seconds = 10.0;      // s: the loop gives up
  std::string validate() const;   // "" or a message naming the field
};

struct PowerGraspResult {
  Eigen::VectorXd encoders;         // the grasp joints at the end, rad
  double closure_percent = 0.0;     // c
  std::vector<bool> digit_touched;  // per grasp joint: its digit stopped it by touch
  std::vector<bool> stalled;        // per grasp joint: stopped against a surface untouched
  bool palm_touched = false;        // at the end
  bool object_held = false;         // some digit or palm sensor above threshold at the end
  double seconds = 0.0;             // body time the grasp took
  int iterations = 0;
  bool timed_out = false;  // max_seconds ended it with joints still closing
};

// c for `encoders` (grasp joints, rad) with `lower` and `upper` (the same joints' limits, rad).
double closure_percent(const Eigen::VectorXd& encoders, const Eigen::VectorXd& lower,
                       const Eigen::VectorXd& upper);

// The hand's grasp joints as they are now (rad, in layout order), and their c.
Eigen::VectorXd grasp_encoders(const body::Body& body, const HandLayout& hand);
double hand_closure_percent(const body::Body& body, const HandLayout& hand);

// Runs Alg. 2 on `body` from the hand's current posture. `stop_requested` (may be empty) is
// polled each iteration and ends the loop. Invalid options, or a layout that does not fit the
// group (an index out of range, digit sensors not one list per grasp joint), are a failed check
// (core::InternalError). Throws body::PhysicsError as Body::advance does.
PowerGraspResult power_grasp(body::Body& body, const HandLayout& hand,
                             const PowerGraspOptions& options,
                             const std::function<bool()>& stop_requested = nullptr);

// Whether any of the hand's digit or palm sensors reads above `threshold` (the reflex's trigger).
bool hand_touched(const body::Body& body, const HandLayout& hand, double threshold);

}  // namespace ontogeny::learning::grasping
