#pragma once
// The infant iCub's two arms and eyes at work (paper 000 Alg. 1, Table II; spec §4.5-4.6): hand
// regard, reach requests for toys it sees, and corrective reaches. `reaching` runs it on one body
// through its stages; `infant` (the whole study) runs it on a fresh body per stage, between its
// proto-object sessions. The learned state (both arms' K, M and V maps and the movement decks)
// lives here, so that it persists across stages and bodies and goes into a study's checkpoint.
//
// Hand regard: a movement of Table II's kind (a reflex, an elbow-locked or a visually elicited
// Alg. 1 movement to a random target), its end point learned, then a look at the hand that
// teaches a V field linked to where the hand was. A reach request: the toy fixated, a kind drawn
// from the row; V reaches through the V -> K links when they place it within reach, R and E take
// the arm over instead.
#include <Eigen/Geometry>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <variant>
#include <vector>

#include "core/stage_controller.h"
#include "experiments/experiment.h"
#include "experiments/reaching/icub_eyes.h"
#include "experiments/reaching/reaching_results.h"
#include "experiments/reaching/reaching_settings.h"
#include "learning/reaching/gaze_reach.h"
#include "learning/reaching/reach_learner.h"
#include "learning/reaching/reflexes.h"
#include "sim/icub_platform.h"

namespace ontogeny::experiments::reaching {

// The torso frame (the learner's K) is the world frame moved down to the waist.
Eigen::Vector3d to_torso(const Eigen::Vector3d& p_W);
Eigen::Vector3d to_world(const Eigen::Vector3d& k);

// The iCub platform of `settings` (its robot.* keys) with `toys` spliced in.
sim::IcubPlatformParams icub_platform(const ReachingSettings& settings,
                                      std::vector<sim::ObjectModel> toys);

// One arm: its group, its reach learner (K, M and the samples) and its gaze links (V).
struct Arm {
  bool left;
  std::string group;
  learning::reaching::ReachLearner reach;
  learning::reaching::GazeReach gaze;
  int moves_without_new_k = 0;
  int moves_without_new_v = 0;  // hand-regard movements since its last new V field
};

// Where the session writes its rows.
struct SessionRecords {
  std::vector<MovementRecord>& movements;
  std::vector<RequestRecord>& requests;
  std::optional<Eigen::Vector3d>& target;  // the current movement's target, world frame
};

class ReachingSession {
 public:
  // `lcas` gives the stage's Table II row; `rng` is the run's. All three outlive the session.
  ReachingSession(const ReachingSettings& settings, const sim::IcubPlatformParams& platform,
                  const std::vector<sim::ObjectModel>& toys, const core::StageController& lcas,
                  std::mt19937_64& rng, SessionRecords records);

  // The body and eyes the session moves from now on (both outlive their use).
  void attach(sim::MujocoBody& body, IcubEyes& eyes);

  // One hand-regard movement of `arm` and the look at its hand.
  void hand_regard(int stage, Arm& arm);
  // A stage's hand regard: the arms in turn until study.advance's budget is spent (Table III's
  // study.hand_regard_s, or the saturation reading's cap) or, in the saturation reading, both
  // arms are saturated. The body time it took; nullopt when `stop` asked to stop first.
  std::optional<double> hand_regard_phase(int stage, const StopRequest& stop);
  // reaching's request: the experimenter shows toy `t` within reach of `arm`, the robot is asked
  // to reach for it, and the toy is parked again.
  void request(int stage, int t, Arm& arm);
  // A reach request for toy `t`, held by the experimenter at `toy` (K): look, draw, reach.
  RequestRecord request_at(int stage, int t, Arm& arm, const Eigen::Vector3d& toy);

  // Saturated: the K map (K_stop, or no new field over the window) and, with
  // study.saturation_maps = k_and_v, the V map too.
  bool saturated(const Arm& a) const;
  bool all_saturated() const { return saturated(arms_[0]) && saturated(arms_[1]); }
  // Why a stage ends, for LCAS's log: the reading of study.advance that ended it, and each
  // arm's K_pop, V_pop and whether it is saturated.
  std::string stage_end_reason() const;

  // A toy's place (K) that the experimenter knows `arm` can reach and the eyes see as they are
  // now (else as near their line of sight as the arm allows), drawn from `rng`.
  Eigen::Vector3d reachable_place(const Arm& arm, std::mt19937_64& rng) const;
  // Whether a point (K) lies in the arm's target box (reach.target_lo/hi, its side mirrored):
  // where the experimenter knows the arm can reach.
  bool in_target_box(const Arm& arm, const Eigen::Vector3d& k) const;
  // The toy where the eyes are, else a search on the arm's side.
  Look look_at_toy(const Arm& arm);
  // The arm's own touch sensors feel a contact.
  bool feels_touch(const Arm& arm) const;
  // Scoring only: the arm's links touch the body named `toy`.
  bool touches(const Arm& arm, const std::string& toy) const;
  // Whether a point (K) is inside both eyes' developed fields now.
  bool in_view(const Eigen::Vector3d& k) const;

  std::vector<Arm>& arms() { return arms_; }
  const std::vector<Arm>& arms() const { return arms_; }

  // The learned state (both arms and the decks), exactly, and back.
  nlohmann::json state_json() const;
  void restore_state(const nlohmann::json& j);

 private:
  learning::reaching::MovementKind draw_kind(learning::reaching::MovementDeck& deck);
  MovementRecord move(int stage, Arm& arm, learning::reaching::MovementKind kind);
  double reflex(Arm& arm, bool fist);
  double uniform_reflex_seconds();
  // Table II's fisting hand for a movement of `kind` at this stage's row, lasting `seconds`: a
  // cycle in stages whose hand posture is "open/closed/open" (reflexes.hand_posture = table) for
  // R and E movements, else none.
  std::optional<learning::reaching::HandCycle> fist_cycle(const Arm& arm, double seconds);
  bool fists(learning::reaching::MovementKind kind) const;
  // The rest of a cycle that outlasted its movement, `t` s in, the arm held; the hand then open.
  void finish_cycle(const learning::reaching::HandCycle& cycle, double t);
  learning::reaching::FixatedHandPoint fixated_hand_point(const Arm& arm) const;
  double truth_px(const Arm& arm) const;
  Look look_at_hand(const Arm& arm);
  Look search_and_fixate(const Finder& find, bool left_side,
                         const std::function<bool(const Look&)>& done);
  double nearest_hand_part(const Arm& arm, const Eigen::Vector3d& toy) const;
  double off_axis_deg(const Eigen::Vector3d& k) const;
  void reach_for(int stage, Arm& arm, Eigen::Vector3d target, const Eigen::Vector3d& toy,
                 RequestRecord& q);
  void score_reach(const Arm& arm, const Eigen::Vector3d& toy, RequestRecord& q) const;
  void move_to_remembered_posture(Arm& arm, const Eigen::Vector3d& target);
  std::variant<Eigen::Vector3d, CorrectionStop> corrected_target(Arm& arm);

  const ReachingSettings& s_;
  const sim::IcubPlatformParams& params_;
  const std::vector<sim::ObjectModel>& toys_;
  const core::StageController& lcas_;
  std::mt19937_64& rng_;
  SessionRecords out_;
  sim::MujocoBody* body_ = nullptr;
  IcubEyes* eyes_ = nullptr;
  std::vector<Arm> arms_;
  learning::reaching::MovementDeck regard_deck_, request_deck_;
};

}  // namespace ontogeny::experiments::reaching
