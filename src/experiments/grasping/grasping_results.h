#pragma once
// What `grasping` measures: one row per grasp, and per toy the hand closure's mean and standard
// deviation beside Table IV's.

#include <string>
#include <vector>

#include "experiments/experiment.h"
#include "experiments/grasping/grasping_settings.h"

namespace ontogeny::experiments::grasping {

// Alg. 2's grasp joints: thumb oppose, proximal, distal; index proximal, distal; middle
// proximal, distal; the coupled ring and little finger.
inline constexpr int kGraspJoints = 8;

struct GraspRecord {
  int toy = 0;          // index into GraspingResults::toys
  int grasp = 0;        // from 0, per toy
  bool reflex = false;  // the palm felt the toy within a second and the grasp ran; else unmeasured
  double closure_percent = 0.0;
  bool held = false;       // a digit or the palm still touched the toy at the end
  int digits_touched = 0;  // grasp joints stopped by their digit's touch
  int stalled = 0;         // grasp joints stopped against a surface untouched
  bool timed_out = false;
  double seconds = 0.0;
  double offset_x = 0.0, offset_z = 0.0, turn_deg = 0.0;  // the experimenter's placement error
  std::vector<double> joints_deg = {};                    // the grasp joints at the end
};

// Table IV, paper 000: mean closure and its sigma (unit not stated; read as points), by toy.
struct PaperClosure {
  const char* toy;
  double mean, sd;
};
inline constexpr PaperClosure kTableIV[] = {
    {"hammer", 97.0, 1.156}, {"cube", 55.0, 0.267}, {"ball", 78.0, 0.610}};

class GraspingResults final : public Results {
 public:
  explicit GraspingResults(GraspingSettings s) : settings(std::move(s)) {}
  GraspingSettings settings;
  std::vector<std::string> toys;  // by file name, in the order grasped
  std::vector<GraspRecord> grasps;

  nlohmann::json summary() const override;
  std::vector<TableFile> tables() const override;
  std::string report_title() const override;
  std::string caption() const override;
  void draw_report(report::Report& report, const RunStatus& status) const override;

  // The closures of toy `t`'s grasps that ran (the palm felt the toy).
  std::vector<double> closures(int t) const;
};

}  // namespace ontogeny::experiments::grasping
