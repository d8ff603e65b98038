#pragma once
// The hand-eye half of paper 001: the visual memory map (VMM), the hand sensory-motor map (HSM),
// the links between them, and the learning algorithm built on the infant "repeat movement"
// pattern (Sec. 3.2, Fig. 5 and 6), plus the reaching procedure (Sec. 3.3, Fig. 7).
//
// The learner never uses the arm's kinematics: it knows only joint readings, what the eye sees,
// and the eye's own posture. One learner per arm ("each arm learns separately").
//
// Reconstruction of the lost equations (the text kept their prose, not their formulas):
//  - eq. 1-2 and the HSM scaling: each input dimension is scaled linearly from its joint range to
//    [0, n-1] (core::FieldMap::grid).
//  - eq. 3-6: a stimulus activates every field whose radius covers it, with strength 1 - d/r.
//  - eq. 10-12 (PVS): VMM position = eye posture + VM motor of the retinal position; the VM
//    field's radius widens it to a square area, and the VMM fields centred in it are selected.
//  - eq. 13 (merge), two forms (HandEyeOptions::reach_merge):
//    kHsmFields, the paper's: the VMM fields covering the target invoke the HSM fields they link
//    to, and the reach motor value is the mean of those HSM fields' motor values weighted by the
//    invoking VMM field's strength (core::merge_linked_motor). The HSM is taken as learned before
//    hand-eye learning (Sec. 3.2): for a position-controlled arm a field's motor value is the
//    joint posture at its centre. Accuracy is then capped by the 10x10 grid (a tenth of each
//    joint's range, ~8 cm at the fingertip here).
//    kLinkedReadings, ours: each link keeps the joint reading at which it was confirmed and the
//    VMM position of that moment; a link's weight is its VMM field's strength at the target times
//    its own proximity (1 - d/2r, r = VMM field radius) to the target's VMM position, and the
//    merge is corrected to first order (core::merge_motor_local_linear). The HSM grid plays no
//    part in the motor value; the links set the accuracy.
//  - the ignore test of Fig. 5 (HandEyeOptions::ignore_test): "a link between the current eye and
//    the hand field has already been created" (Sec. 4.2), read as a pair test between the eye's
//    field and the HSM field nearest the hand's reading. The eye's field: the VMM field nearest
//    the stimulus's PVS position (kFieldPair), or, by default, any VMM field whose radius covers
//    it (kCoveringPair, eq. 3-6). kRadii is the wider test used before issue 15.

#include <Eigen/Core>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "body/body.h"
#include "core/field_map.h"
#include "learning/handeye/movement_targets.h"
#include "learning/handeye/visual_system.h"

namespace ontogeny::learning::handeye {

// How a reach merges the links of the VMM fields that cover its target (eq. 13; see the top).
enum class ReachMerge {
  kHsmFields,       // paper 001: the linked HSM fields' motor values, weighted by VMM strength
  kLinkedReadings,  // ours: the links' confirmed joint readings, merged to first order
};

// Which links explain a seen movement, so that the eye ignores it (Fig. 5).
enum class IgnoreTest {
  kFieldPair,     // paper 001: the VMM field of the stimulus is linked to the hand's HSM field
  kCoveringPair,  // as kFieldPair, with every VMM field whose radius covers the stimulus
  kRadii,         // before issue 15: any VMM field of the PVS area is linked to any HSM field
                  // whose radius covers the hand (wider: ignores more, and earlier)
};

// Where the random movements go (movement_targets.h).
enum class TargetDraw {
  kFieldTour,  // every HSM field once per pass, reshuffled, jittered within the field
  kUniform,    // uniform over the joint ranges, independently each movement
};

struct HandEyeOptions {
  std::string arm_group = "left_arm";
  std::string touch_sensor = "left_touch";
  int vmm_size = 20;  // VMM capacity per side (paper: 20x20 over eye pan/tilt)
  int hsm_size = 10;  // HSM capacity per side (paper: 10x10 over the two arm joints)
  // Field radii, in cells (1 reaches the neighbouring centres). The paper gives none; it notes
  // that its VMM fields were large enough for one to cover many HSM fields (Sec. 4.2, Fig. 15).
  // Measured on held-out seeds 11-15 (README): VMM radius 1 -> 2 raises reach success at 80
  // movements from ~0.6 to ~0.9 and 3 loses accuracy; HSM radius 1.5 halves the repeated movements
  // with no loss of reach success.
  double vmm_radius_cells = 2.0;
  double hsm_radius_cells = 1.5;
  double repeat_amplitude = 0.35;  // rad: largest joint change of repeat-movement step 2
  TargetDraw target_draw = TargetDraw::kFieldTour;
  // kFieldTour: a target lies within target_jitter / 2 HSM cells of its field's centre. Chosen
  // on held-out seeds 11-14 (docs/experiments/handeye.md): 0.5 matures earlier than 1.0 and 0.
  double target_jitter = 0.5;
  // kUniform: targets keep this fraction of each joint's range clear at both ends, as a robot
  // keeps off its hard stops.
  double target_margin = 0.0;
  // The eye turns back to rest, where it sees the whole workspace (Sec. 4.1.1), before each
  // random movement; otherwise it stays where the last movement left it and may miss the hand.
  // On (chosen on seeds 11-14): a third fewer unseen movements, whose fields stay unlinked.
  bool rest_eye_before_movement = true;
  // kCoveringPair, chosen on seeds 11-14: kFieldPair's single VMM field repeats movements whose
  // PVS position falls just across a field boundary from where the link was made.
  IgnoreTest ignore_test = IgnoreTest::kCoveringPair;
  ReachMerge reach_merge = ReachMerge::kLinkedReadings;
  // After step 3 confirms the hand, link P2 too: the eye followed the hand there and back, so P2
  // is as much the hand as P1 (paper 001 links P1 only; see README for the measured effect).
  bool link_second_position = true;
  double arm_tolerance = 0.01;  // rad
  double arm_timeout = 3.0;     // s
};

enum class MovementKind {
  kRepeated,  // no link predicted the hand: the eye followed it and a repeat movement ran
  kIgnored,   // a link between the eye's and the hand's current fields predicted it
  kUnseen,    // the hand's movement was not seen (out of view or too small)
};

struct MovementOutcome {
  MovementKind kind = MovementKind::kUnseen;
  bool link_made = false;
  core::LinkKind link_kind = core::LinkKind::kExisting;
  bool confirmed = false;  // step 3 brought the eye back to the field of step 1
  bool fixated = false;    // step 1 fixated the hand
  int links_made = 0;      // links added by this movement (at P1, and at P2 if enabled)
  Eigen::VectorXd joints;  // the arm's reading after the random movement
};

struct ReachOutcome {
  bool seen = false;  // the VS found the new stimulus
  bool fixated = false;
  bool linked = false;           // some linked VMM field covered it: a reach was made
  bool touched = false;          // the fingertip probe felt contact during the reach
  Eigen::VectorXd joint_target;  // merged HSM motor value, when linked
};

// Short-term memory of the repeat movement: where eye and hand were at each step (Sec. 3.2.1).
struct MemoryEntry {
  Eigen::Vector2d vmm_position;
  int vmm_field = -1;
  Eigen::VectorXd joints;
  int hsm_field = -1;
};

// Link bookkeeping beyond core::LinkSet: where each link was confirmed, in eye space.
struct LinkRecord {
  int vmm_field = -1;
  int hsm_field = -1;
  Eigen::Vector2d vmm_position;
  Eigen::VectorXd joints;
  int movement = 0;  // 1-based movement index that made it
  int step = 1;      // repeat-movement position it was made at: 1 (P1) or 2 (P2)
};

class HandEyeLearner {
 public:
  HandEyeLearner(body::Body& body, VisualSystem& vision, HandEyeOptions options);

  // One random hand movement and the learning of Fig. 5. `movement` is the 1-based index, kept
  // with each link for the figures.
  MovementOutcome learn_movement(std::mt19937_64& rng, int movement);

  // The reaching procedure of Fig. 7 for a stimulus that appeared between `before` and now.
  ReachOutcome reach(const std::vector<Stimulus>& before);

  // Moves the arm to a joint posture (used by experiments to park it).
  void move_arm(const Eigen::VectorXd& joints);

  const core::FieldMap& vmm() const { return vmm_; }
  const core::FieldMap& hsm() const { return hsm_; }
  const core::LinkSet& links() const { return links_; }
  const std::vector<LinkRecord>& link_records() const { return records_; }
  const std::vector<MemoryEntry>& short_term_memory() const { return memory_; }
  const HandEyeOptions& options() const { return options_; }
  int repeated() const { return repeated_; }
  int ignored() const { return ignored_; }
  int unseen() const { return unseen_; }

  // Whether a link explains a stimulus at `retina`, seen from eye posture `eye`, as the hand at
  // `joints` (options().ignore_test).
  bool explained(const Eigen::Vector2d& eye, const Eigen::Vector2d& retina,
                 const Eigen::VectorXd& joints) const;
  // IgnoreTest::kRadii: whether any field of the VMM area `vmm_fields` links to an HSM field
  // covering `joints`.
  bool predicted(const std::vector<int>& vmm_fields, const Eigen::VectorXd& joints) const;
  // Eq. 13 over the links of the VMM fields covering `vmm_position` (options().reach_merge);
  // nullopt if none is linked.
  std::optional<Eigen::VectorXd> linked_motor(const Eigen::Vector2d& vmm_position) const;

 private:
  // Moves the arm, lets the eye see what changed, and fixates it: one step of the repeat movement.
  std::optional<MemoryEntry> move_and_follow(const Eigen::VectorXd& joints);
  core::LinkKind add_link(const MemoryEntry& m, int movement, int step);
  MemoryEntry remember(const Eigen::Vector2d& vmm_position, const Eigen::VectorXd& joints) const;
  std::vector<int> pvs_area(const Eigen::Vector2d& eye, const Eigen::Vector2d& retina) const;
  Eigen::VectorXd next_target(std::mt19937_64& rng);
  std::optional<Eigen::VectorXd> merge_linked_readings(const Eigen::Vector2d& vmm_position) const;

  body::Body& body_;
  VisualSystem& vision_;
  HandEyeOptions options_;
  core::FieldMap vmm_;
  core::FieldMap hsm_;
  core::LinkSet links_;
  FieldTour tour_;
  std::vector<LinkRecord> records_;  // parallel to links_.links()
  std::vector<MemoryEntry> memory_;
  int repeated_ = 0;
  int ignored_ = 0;
  int unseen_ = 0;
};

}  // namespace ontogeny::learning::handeye
