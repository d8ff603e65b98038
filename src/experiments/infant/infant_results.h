#pragma once
// What `infant` (paper 000's whole study) measures: per arm movement and reach request (the
// rows `reaching` writes), per proto-object event, per grasp and per recognition trial, and per
// stage the counterparts of Fig. 7-12 and Table IV.

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiments/experiment.h"
#include "experiments/infant/infant_settings.h"
#include "experiments/reaching/reaching_results.h"

namespace ontogeny::experiments::infant {

// Where a proto-object event or a grasp happened.
enum class Phase { kHandRegard = 0, kObjects = 1, kTests = 2 };
const char* phase_name(Phase p);  // "hand_regard", "objects", "tests"

// One proto-object generated or triggered in a learning frame.
struct PoEvent {
  int stage = 0;
  int phase = 0;
  double time_s = 0.0;   // study time
  int session_toy = -1;  // the toy of the object session, -1 in hand regard
  int po = -1;
  bool created = false;
  int features = 0;              // N^o of the graph
  std::string label;             // ground truth of the graph: a toy's name, "hand" or "background"
  bool hand_associated = false;  // the PO, after this event
};

// One reach request of an object session or a test: the reach (reaching's row) and the grasp.
struct StudyRequest {
  int phase = 0;
  int po = -1;  // the proto-object it was for (-1 in a test: the test's candidates decide)
  reaching::RequestRecord reach;
  bool grasped = false;  // the hand felt the toy and the reflex closed it
  bool held = false;
  double closure_percent = 0.0;  // NaN when not grasped
};

// One power grasp of a toy, by a reach or by the reflex.
struct GraspRow {
  int stage = 0;
  int phase = 0;
  int toy = -1;
  int po = -1;  // the proto-object it was associated with; -1 if none
  bool held = false;
  double closure_percent = 0.0;
};

// One recognition trial (spec §4.12-4.13).
struct TrialRecord {
  int stage = 0;
  int toy = 0;
  int trial = 0;
  bool close = false;    // placed near a hand (trials 1, 3, 5), else far
  double hand_distance_m = 0.0;  // from the toy's centre to the nearer hand's grasp point, placed
  bool fixated = false;  // the eyes found and fixated it
  int features_seen = 0;   // detections in the test image
  int features_known = 0;  // those that fall in a learned field
  // The largest S^p among the known features' pairs (a graph needs 0.5).
  double strongest_pair = 0.0;
  int graphs = 0;        // observed graphs after the microsaccades
  int candidates = 0;
  int guess = -1;  // p1; -1 when nothing was recognised
  int runner_up = -1;           // p2; -1 with one candidate or none
  std::string runner_up_label;  // its ground truth, "" for none
  bool ambiguous = false;
  double certainty = 0.0;  // 1 - cPO_2 / cPO_1; NaN when nothing was recognised
  bool reached = false;    // a reach was carried out to resolve the ambiguity
  bool held = false;
  double closure_percent = 0.0;  // NaN without a held grasp
  int answer = -1;               // the PO answered; -1 for none
  std::string answer_label;      // its ground truth, "" for none
  std::string how;               // "visual", "guess", "grasp" or "none"
  bool success = false;          // the answer's label is the toy's name
};

struct StageRecord {
  int stage = 0;
  double hand_regard_s = 0.0;
  int learning_frames = 0, valid_frames = 0;
  int hand_in_view_frames = 0;     // hand regard, ground truth: a hand inside the developed field
  int hand_recognised_frames = 0;  // hand regard: a hand-associated PO from a hand graph
  int k_left = 0, k_right = 0, v_left = 0, v_right = 0;
  int features_sum = 0, features_graphs = 0;  // Fig. 10: N^o over graphs that made or hit a PO
  double seconds = 0.0;                       // body time of the stage
  // The saccade phase (0 when skipped): learning fixations, whether the learner saturated, and
  // its test's targets seen and fixated within two saccades.
  int saccade_fixations = 0, saccade_saturated = 0, saccade_targets = 0, saccade_within_two = 0;
};

class InfantResults final : public Results {
 public:
  explicit InfantResults(InfantSettings s) : settings(std::move(s)) {}
  InfantSettings settings;
  std::vector<std::string> toys;
  std::vector<reaching::MovementRecord> movements;
  std::vector<reaching::RequestRecord> reaching_rows;  // what the reaching session writes
  std::vector<StudyRequest> requests;
  std::vector<PoEvent> po_events;
  std::vector<GraspRow> grasps;
  std::vector<TrialRecord> trials;
  std::vector<StageRecord> stages;
  std::optional<Eigen::Vector3d> target;    // the arm's current target (the viewer marks it)
  std::vector<nlohmann::json> transitions;  // {from, to, time, reason}
  nlohmann::json memory;                    // the learned state at the end (memory.json)

  // Everything measured so far, exactly (a checkpoint's half), and back.
  nlohmann::json to_json() const;
  void restore(const nlohmann::json& j);

  nlohmann::json summary() const override;
  std::vector<TableFile> tables() const override;
  std::vector<JsonFile> documents() const override;
  std::string report_title() const override;
  std::string caption() const override;
  std::vector<Eigen::Vector3d> targets() const override {
    return target ? std::vector<Eigen::Vector3d>{*target} : std::vector<Eigen::Vector3d>{};
  }
  void draw_report(report::Report& report, const RunStatus& status) const override;

  // The record of stage `s`, if it completed.
  const StageRecord* stage(int s) const;
  struct RequestCounts {
    int requests = 0, carried_out = 0, reached = 0, held = 0;
    int asking = 0;  // the proto-objects that asked for them
  };
  RequestCounts request_counts(int s) const;           // the object sessions' reach requests
  std::optional<double> hand_recognised(int s) const;  // Fig. 7: of the frames with a hand in view
  std::vector<double> closures(int toy) const;         // of the held grasps, %

 private:
  template <class Pred>
  int count_trials(int s, Pred pred) const;  // stage s's trials for which pred holds
  void add_recognition(nlohmann::json& j) const;
  void add_proto_objects(nlohmann::json& j) const;
  void add_body(nlohmann::json& j) const;
  void add_requests_per_proto_object(nlohmann::json& j) const;
};

// Fig. 12's cause of a failed trial: "vision", "guess" or "grasp"; "" for a success.
std::string failure_cause(const TrialRecord& t);

}  // namespace ontogeny::experiments::infant
