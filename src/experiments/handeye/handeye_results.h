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
};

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
  // Paper 001: the movement after which no repeated movement occurs. Only observed if the last
  // repeated movement came before the last movement; nullopt otherwise (not mature in the run).
  std::optional<int> maturity_movement() const;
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
  void draw_report(report::Report& report, const RunStatus& status) const override;
};

}  // namespace ontogeny::experiments::handeye
