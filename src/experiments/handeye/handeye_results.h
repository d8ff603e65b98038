#pragma once
// What one `handeye` run measured, kept for summary.json, series.csv and the report.

#include <optional>
#include <string>
#include <vector>

#include "core/field_map.h"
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
  std::vector<ReachTrial> trials;
  double success_rate() const;
  std::optional<double> median_error_mm() const;  // over the trials that reached
};

struct ArmResult {
  std::string arm;  // "left" or "right"
  std::vector<MovementRow> rows;
  std::vector<ReachTest> tests;
  int maturity_movement = 0;  // the last movement that was a repeated movement
  std::optional<core::FieldMap> vmm, hsm;
  std::vector<learning::handeye::LinkRecord> links;
  int links_new = 0, links_multiple = 0;
  int repeated = 0, ignored = 0, unseen = 0;

  // Success of the last test at or before `movement`; nullopt if none.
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

struct HandEyeResults {
  VmResult vm;
  std::vector<ArmResult> arms;
  std::vector<std::uint8_t> camera_png;  // the eye's view of the workspace at the start
  bool complete = false;
  std::string error;  // physics failure, if any
};

}  // namespace ontogeny::experiments::handeye
