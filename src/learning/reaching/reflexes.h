#pragma once
// Paper 000's Table II in action (../shared/specs/paper000-rest.md §4.5): which kind of arm
// movement a stage makes, and the reflex movements of the earliest stages. Innate body
// behaviour, on body::Body alone.
//
// Each arm movement draws its kind with the stage's shares (core::ArmMovementMix, Table II): R,
// a reflex only; E, a reach with the elbow locked; V, a visually elicited reach. A reflex takes
// no learning signal: pre-reaching infants "stretch their arms to the extremes of the ranges of
// their joints towards objects but without being able to reach them" [P]. The extension reflex
// (ours, from that sentence) sends each of the 4 reach joints to a random end of its range,
// uniform in the outer `outer_share` of its span, the shoulder pitch within the forward half of
// its range so that the hand stays in front of the body; the asymmetrical tonic neck reflex
// (ATNR, cited by the paper as where the arm first becomes an object) extends the arm on the
// face's side and flexes the other. Both move by minimum-jerk set-points.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "body/body.h"
#include "core/stage_controller.h"

namespace ontogeny::learning::reaching {

enum class MovementKind { kReflex, kElbowLocked, kVisual };

// A draw with the row's shares (percent; they sum to 100). A row whose shares are negative or
// sum to nothing is a failed check (core::InternalError).
MovementKind draw_movement(const core::ArmMovementMix& row, std::mt19937_64& rng);

// Table II's shares held exactly over every `cards` movements (ours): a shuffled deck with the
// row's share of each kind (rounded to whole cards; Table II's are multiples of 10 %), dealt one
// card a movement and reshuffled when empty; a new row starts a new deck. An independent draw per
// movement (draw_movement, the literal reading) leaves a stage's 20-40 movements up to 10-15
// points off the table by chance.
class MovementDeck {
 public:
  explicit MovementDeck(int cards = 10);
  MovementKind deal(const core::ArmMovementMix& row, std::mt19937_64& rng);

  // {"cards", "deck": [kind...], "row": [reflex, elbow, visual]} (exact, core/exact_json.h; -1s
  // before the first deal), and back: the restored deck deals what this one would. A document of
  // another shape is a failed check (core::InternalError).
  nlohmann::json to_json() const;
  static MovementDeck from_json(const nlohmann::json& j);

 private:
  int cards_;
  std::vector<MovementKind> deck_;
  double reflex_ = -1, elbow_ = -1, visual_ = -1;  // the row the deck was made for
};

struct ReflexOptions {
  double outer_share = 0.15;  // of each joint's span, at the chosen end
  double min_seconds = 1.0;   // a reflex movement lasts U(min, max) s
  double max_seconds = 2.0;
  // ATNR, degrees: the face-side arm's elbow and shoulder pitch, the other arm's elbow.
  double extended_elbow_lo = 5.5, extended_elbow_hi = 20.0;
  double extended_pitch_lo = -80.0, extended_pitch_hi = -50.0;
  double flexed_elbow_lo = 80.0, flexed_elbow_hi = 106.0;
  // Table II's "open/closed/open" hand: a fist of U(fist_lo, fist_hi) of the grasp joints' range
  // during a reflex or elbow-locked movement (spec §4.5 [R]: 50-100 %).
  double fist_lo = 0.5, fist_hi = 1.0;

  // "" when the options can be used, else one sentence naming the first bad field.
  std::string validate() const;
};

// Table II's hand posture "open/closed/open" in action (spec §4.5 [R]): the spontaneous fisting
// of young infants. The hand's grasp joints close to `closure` of their range and open again:
// their set-points go from open (the lower limits) to closed over the first half of `seconds`
// and back over the second, minimum jerk each way; the other hand joints stay open.
class HandCycle {
 public:
  // `closure` in [0, 1]; `seconds` > 0; `grasp_joints` index the group. Otherwise a failed check
  // (core::InternalError).
  HandCycle(const body::JointGroupInfo& hand, std::vector<int> grasp_joints, double closure,
            double seconds);

  // The hand's set-points `t` s into the cycle: open at 0 and from `seconds` on, closed at half.
  Eigen::VectorXd posture(double t) const;
  const std::string& group() const { return group_; }
  double closure() const { return closure_; }
  double seconds() const { return seconds_; }

 private:
  std::string group_;
  Eigen::VectorXd open_, closed_;
  double closure_, seconds_;
};

// The extension reflex's posture for a 7-joint arm now at `q` (the wrist, joints 4-6, stays).
Eigen::VectorXd extension_reflex_target(const body::JointGroupInfo& arm, const Eigen::VectorXd& q,
                                        const ReflexOptions& options, std::mt19937_64& rng);

// The ATNR's posture of one arm: extended when it is on the face's side, else flexed (the other
// joints stay as in `q`; clamped to the arm's limits).
Eigen::VectorXd atnr_target(const body::JointGroupInfo& arm, const Eigen::VectorXd& q,
                            bool face_side, const ReflexOptions& options, std::mt19937_64& rng);

// The minimum-jerk blend from `from` to `to` at phase tau in [0, 1]: s = 10 t^3 - 15 t^4 + 6 t^5.
Eigen::VectorXd minimum_jerk(const Eigen::VectorXd& from, const Eigen::VectorXd& to, double tau);

// Moves `group` to `target` along minimum-jerk set-points over `seconds`, one per control
// period; with a `hand` cycle, its hand follows the cycle from the movement's start. Throws
// body::PhysicsError as Body::advance does.
void minimum_jerk_move(body::Body& body, const std::string& group, const Eigen::VectorXd& target,
                       double seconds, const HandCycle* hand = nullptr);

}  // namespace ontogeny::learning::reaching
