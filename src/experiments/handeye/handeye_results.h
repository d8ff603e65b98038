#pragma once
// What one `handeye` run measured, kept for summary.json, series.csv and the report.

#include <optional>
#include <string>
#include <vector>

#include "core/field_map.h"
#include "experiments/experiment.h"
#include "experiments/handeye/handeye_settings.h"
#include "learning/handeye/hand_eye_learner.h"

namespace ontogeny::experiments::handeye {

struct MovementRow {
  int movement = 0;
  int kind = 0;  // 0 repeated, 1 ignored, 2 unseen
  int repeated_total = 0;
  int ignored_total = 0;
  int unseen_total = 0;
  int links_new = 0;
  int links_multiple = 0;
  double sim_time = 0.0;
  int link_kind = 0;  // 0 none, 1 new, 2 multiple
  bool fixated = false, confirmed = false;
  double shoulder = 0.0, elbow = 0.0;  // joint reading after the movement, rad
  int links_made = 0;                  // links this movement added (P1, and P2 if enabled)
};

// Maturity, windowed (issue 15): the smallest movement M such that every window of `window`
// consecutive movements in (M, last_movement] holds at most `allowed` of the movements in
// `events` (1-based, ascending; here the repeated movements that made a link). nullopt if no
// complete window follows M (not mature within the run) or `events` is empty (nothing developed).
std::optional<int> windowed_maturity(const std::vector<int>& events, int last_movement, int window,
                                     int allowed);
inline constexpr int kMaturityWindow = 25;  // movements
inline constexpr int kMaturityAllowed = 1;  // link-making repeats per window once mature

struct ReachTrial {
  double object_x = 0, object_y = 0;  // m, world
  bool seen = false, linked = false, touched = false;
  double error_mm = 0.0;  // fingertip to object centre at the end of the reach, when linked
};

struct ReachTest {
  int movement = 0;
  int planned = 0;  // positions the test meant to try; fewer trials means it was stopped
  std::vector<ReachTrial> trials;
  bool complete() const { return static_cast<int>(trials.size()) == planned; }
  double success_rate() const;
  int linked() const;
  // Successes whose merged motor value missed the object (final error beyond object + probe
  // radius): the probe met the object on the way, which the paper's sweeping probe also counts.
  int hits_en_route(double contact_distance_mm) const;
  std::optional<double> median_error_mm() const;  // over the trials that reached
};

struct ArmResult {
  std::string arm;  // "left" or "right"
  std::vector<MovementRow> rows;
  std::vector<ReachTest> tests;
  int last_repeated_movement = 0;  // 0 if none
  // The movement after which every 25-movement window holds at most one link-making repeat
  // (windowed_maturity). Paper 001's "repeated movements virtually stop" read so that one stray
  // late repeat does not decide it; last_repeated_movement is the strict reading.
  std::optional<int> maturity_movement() const;
  // Repeated movements among the first `count` movements, as a fraction of `count` (Fig. 10:
  // above 90% until about movement 80); nullopt if the arm made fewer movements.
  std::optional<double> repeated_fraction_first(int count) const;
  std::optional<core::FieldMap> vmm, hsm;
  std::vector<learning::handeye::LinkRecord> links;
  int links_new = 0, links_multiple = 0;
  int repeated = 0, ignored = 0, unseen = 0;

  // Success of the last complete test at or before `movement`; nullopt if none.
  std::optional<double> success_at(int movement) const;
};

struct VmResult {
  int babble_movements = 0;
  int samples = 0;
  int fields_learned = 0;
  std::optional<core::FieldMap> vm;
  std::vector<double> one_saccade_error_px;  // evaluation after babbling
  double fixation_rate = 0.0;                // fixated within 2 saccades
};

class HandEyeResults final : public Results {
 public:
  explicit HandEyeResults(HandEyeSettings s) : settings(std::move(s)) {}

  HandEyeSettings settings;
  VmResult vm;
  std::vector<ArmResult> arms;
  std::vector<std::uint8_t> camera_png;  // the eye's view of the workspace at the start

  nlohmann::json summary() const override;
  // series.csv (one row per movement) and reach_trials.csv (one row per reach).
  std::vector<TableFile> tables() const override;
  // memory.json: the learned VM fields, and per arm the VMM and HSM fields and the links.
  std::vector<JsonFile> documents() const override;
  std::string report_title() const override;
  std::string caption() const override;
  void draw_report(report::Report& report, const RunStatus& status) const override;
};

}  // namespace ontogeny::experiments::handeye
