#pragma once
// What `reaching` measures: one row per arm movement and per reach request, and per stage the
// shares of movement types (Table II), K, M and V fields per hand, how often the hand was
// fixated after a movement, and the reach requests carried out and succeeded (Fig. 8's
// counterpart) with their final error.

#include <optional>
#include <string>
#include <vector>

#include "experiments/experiment.h"
#include "experiments/reaching/reaching_settings.h"

namespace ontogeny::experiments::reaching {

// Table II's kinds, as learning::reaching::MovementKind: R, E, V.
inline constexpr int kMovementKinds = 3;
inline constexpr const char* kKindNames[kMovementKinds] = {"reflex", "elbow_locked", "visual"};

struct MovementRecord {
  int stage = 0;
  bool left = true;
  int kind = 0;          // 0 R, 1 E, 2 V
  bool request = false;  // made for a reach request (V: carried out; R, E: the request ignored)
  double target_error_m = 0.0;  // E and V: to the movement's target in K at the end; NaN for R
  int steps = 0;
  bool new_k = false;
  bool hand_fixated = false;  // hand regard: the hand was fixated with both eyes afterwards
  bool new_v = false;
  double sight_miss_m = std::nan("");  // how far the line of sight passed from the hand's axis
  // Ground truth, never seen by the learner: after a fixation, how far the hand's centre
  // projects from the left image's centre, px (NaN when not fixated).
  double fixation_truth_px = 0.0;
  int k_pop = 0, v_pop = 0;  // of this arm, after the movement
  // Table II's "open/closed/open": how far the hand closed during the movement, % (NaN: open).
  double fist_percent = std::nan("");
};

// Why a carried-out reach made no further correction (requests.csv's correction_stop).
enum class CorrectionStop {
  kNone = 0,              // not carried out
  kTouch = 1,             // a touch sensor of the hand felt something: the toy or the table
  kLimit = 2,             // reaching.corrections used up
  kHandNotFixated = 3,    // the look at the hand failed
  kSightMiss = 4,         // the line of sight missed the hand by more than gaze.sight_miss_m
  kNoEstimateAtHand = 5,  // no V link near the hand's gaze
  kToyNotFixated = 6,     // the look back at the toy failed
  kNoEstimateAtToy = 7,   // no V link near the toy's gaze
};

struct RequestRecord {
  int stage = 0;
  int toy = 0;  // index into ReachingResults::toys
  bool left = true;
  int kind = 0;               // the movement type drawn for it
  bool toy_centred = false;   // in the left eye's fovea
  bool toy_fixated = false;   // with both eyes
  bool within_reach = false;  // the V links gave an estimate near a learned K field
  bool carried_out = false;   // V drawn and within reach: the arm reached
  int corrections = 0;        // corrective reaches after the first
  CorrectionStop correction_stop = CorrectionStop::kNone;
  bool touched = false;       // carried out and the hand touches the toy at the end
  bool success = false;       // touched, or the hand's centre ended within success_m of it
  double error_m = 0.0;       // carried out: |hand - toy centre| at the end (ground truth); NaN
  // carried out: from the toy's centre to the nearest of the hand's centre, palm and five
  // fingertips (the part of the hand the reach brought nearest); NaN otherwise
  double hand_error_m = 0.0;
  double estimate_error_m = 0.0;  // within reach: |K estimate - toy centre|; NaN otherwise
  // Ground truth: where the experimenter held the toy's centre, m (torso frame: x forward, y left,
  // z up; the table top at z = -0.05).
  double toy_x_m = 0.0, toy_y_m = 0.0, toy_z_m = 0.0;
  int links_near = 0;             // fixated: the arm's V links that took part
  double nearest_link_deg = 0.0;  // fixated: gaze distance to the arm's nearest V link
};

struct StageRecord {
  int stage = 0;
  double hand_regard_s = 0.0;
  int k_left = 0, k_right = 0, m_left = 0, m_right = 0, v_left = 0, v_right = 0;
  bool saturated_left = false, saturated_right = false;
};

class ReachingResults final : public Results {
 public:
  explicit ReachingResults(ReachingSettings s) : settings(std::move(s)) {}
  ReachingSettings settings;
  std::vector<std::string> toys;
  std::vector<MovementRecord> movements;
  std::vector<RequestRecord> requests;
  std::vector<StageRecord> stages;
  std::optional<Eigen::Vector3d> target;  // the arm's current target (the viewer marks it)
  std::vector<nlohmann::json> transitions;  // {from, to, time, reason}

  nlohmann::json summary() const override;
  std::vector<TableFile> tables() const override;
  std::string report_title() const override;
  std::string caption() const override;
  std::vector<Eigen::Vector3d> targets() const override {
    return target ? std::vector<Eigen::Vector3d>{*target} : std::vector<Eigen::Vector3d>{};
  }
  void draw_report(report::Report& report, const RunStatus& status) const override;
};

}  // namespace ontogeny::experiments::reaching
