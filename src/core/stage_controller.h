#pragma once
// LCAS, "Lift-Constraint, Act and Saturate" (paper 000 Sec. II-A; refs [5], [6] there): the stage
// controller of a developmental run. It holds the constraints of the current stage (the infant
// vision stage, the joints held still, the row of the arm-movement timeline of Table II), watches
// the learners of the run for saturation ("no further progress is possible"), and when every
// watched learner has saturated it lifts a constraint: the next stage of the schedule begins.
// Every transition is logged with the stage, the time and step, and the reason.
//
// Generic: an experiment builds a schedule (one Constraints per stage), registers the learners it
// wants watched, and reports each learner's progress measure as it learns. It applies the new
// constraints itself (in on_transition or by polling constraints()): the controller decides when,
// not how.
//
// Saturation. A learner reports a scalar measure (e.g. a rolling saccade error in px, lower is
// better; or fields learned, higher is better). Within a stage the first report is the baseline.
// At report n (n = 1, 2, ... counted from the start of the stage) the learner is saturated when
// n > window and the best value over reports 1..n is no better than the best over reports
// 1..n-window by more than `threshold`: the last `window` reports made no progress beyond the
// threshold. A learner that never changes therefore saturates on report window + 1, exactly
// `window` reports after its baseline; one that improves by more than threshold / window per
// report never does. Taking the best value so far makes the test robust to a noisy measure.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ontogeny::core {

// One row of paper 000's Table II, the timeline of arm movements: the share (percent) of arm
// movements that are reflexes only, made with the elbow locked, and visually elicited, and the
// hand posture of the stage. For the reaching and grasping issues; saccades ignore it.
struct ArmMovementMix {
  std::string weeks;  // infant age the row stands for, as in the table
  double reflex = 100.0;
  double elbow_locked = 0.0;
  double visual = 0.0;
  std::string hand_posture = "open";
};

// Table II as printed: rows 1-7, the last standing for stage 7 and every later stage.
const std::vector<ArmMovementMix>& paper000_arm_timeline();

// The constraints of one stage. A later stage may only lift constraints, never add them.
struct Constraints {
  int vision_stage = 1;                    // 1..10: field of view and acuity (paper 000 Fig. 2)
  std::vector<std::string> locked_joints;  // joint names held still in this stage
  int arm_stage = 1;                       // row of the arm timeline, 1..size of the timeline

  bool locked(const std::string& joint) const;
};

// Paper 000's ten stages: vision stage k and arm row min(k, 7) at stage k, nothing locked. Lock
// joints for the first stages with lock_until().
std::vector<Constraints> paper000_stages();
// Locks `joints` in every stage before `first_free_stage` (1-based); they are released at that
// stage. first_free_stage outside 1..stages.size() + 1 is a failed check (core::InternalError).
void lock_until(std::vector<Constraints>& stages, const std::vector<std::string>& joints,
                int first_free_stage);

struct SaturationOptions {
  int window = 20;         // reports without progress that mean saturation; > 0
  double threshold = 0.0;  // least improvement (measure units) over the window that is progress
  bool higher_is_better = false;
};

// What a learner reported last, and whether it is saturated in the current stage.
struct LearnerState {
  std::string name;
  SaturationOptions options;
  int reports = 0;           // in the current stage
  double last = 0.0;         // last measure reported
  double best = 0.0;         // best measure in the current stage
  double improvement = 0.0;  // over the last window, in the "better" direction; >= 0
  bool saturated = false;
};

// One lifted constraint: stage `from` ended and stage `to` began.
struct StageTransition {
  int from = 0;  // stage index, 1-based into the schedule
  int to = 0;
  double time = 0.0;      // the time of the report that triggered it (the reporter's clock)
  std::int64_t step = 0;  // the reporter's step count
  std::string learner;    // the learner whose report completed the saturation; empty if forced
  double measure = 0.0;   // its measure then
  std::string lifted;     // what changed: "vision stage 2 -> 3; unlocked neck_yaw; arm row 2 -> 3"
  std::string reason;     // why, naming each watched learner and its measure
};

class StageController {
 public:
  // `stages` is the schedule (stage 1 first). `arm_timeline` bounds the arm rows. A failed check
  // (core::InternalError; the caller validates its config first): an empty schedule, a vision
  // stage outside 1-10, an arm row outside the timeline, or a stage that adds a constraint (a lower
  // vision stage or arm row, or a joint locked that the previous stage left free).
  explicit StageController(std::vector<Constraints> stages,
                           std::vector<ArmMovementMix> arm_timeline = paper000_arm_timeline());

  // Watches a learner from now on. A duplicate or empty name, window <= 0, or a negative or
  // non-finite threshold is a failed check (core::InternalError).
  void watch(const std::string& learner, const SaturationOptions& options);
  // Stops watching (an experiment whose learner is done for good). An unknown name is a failed
  // check.
  void unwatch(const std::string& learner);

  // A learner's progress measure at the reporter's time and step. Returns true if this report
  // lifted a constraint (a transition was logged). At the last stage nothing is lifted; finished()
  // tells when everything there has saturated. An unknown learner or a non-finite measure is a
  // failed check (core::InternalError).
  bool report(const std::string& learner, double measure, double time, std::int64_t step);
  // Lifts the next constraint without saturation (an experiment's time limit for a stage), logged
  // with `reason`. Returns false at the last stage.
  bool force_advance(const std::string& reason, double time, std::int64_t step);

  // Called after each transition, with the new stage's constraints.
  void on_transition(std::function<void(const StageTransition&, const Constraints&)> callback) {
    callback_ = std::move(callback);
  }

  int stage() const { return stage_; }  // 1-based
  int stage_count() const { return static_cast<int>(stages_.size()); }
  const Constraints& constraints() const { return stages_[static_cast<std::size_t>(stage_ - 1)]; }
  const ArmMovementMix& arm_movement() const;
  bool locked(const std::string& joint) const { return constraints().locked(joint); }
  // Every watched learner saturated (and at least one is watched).
  bool all_saturated() const;
  // At the last stage and all_saturated(): nothing left to lift or to learn.
  bool finished() const { return stage_ == stage_count() && all_saturated(); }

  const std::vector<StageTransition>& transitions() const { return transitions_; }
  const LearnerState& learner(const std::string& name) const;
  std::vector<std::string> learners() const;

 private:
  struct Watched {
    LearnerState state;
    std::vector<double> best_after;  // best measure after each report of the stage
  };
  void advance(StageTransition transition);
  std::string describe_lift(int from, int to) const;

  std::vector<Constraints> stages_;
  std::vector<ArmMovementMix> arm_timeline_;
  int stage_ = 1;
  std::map<std::string, Watched> watched_;
  std::vector<StageTransition> transitions_;
  std::function<void(const StageTransition&, const Constraints&)> callback_;
};

}  // namespace ontogeny::core
