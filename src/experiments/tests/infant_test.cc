// The study's resume and its experimenter's legs.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/icub_toys.h"
#include "experiments/infant/experimenter.h"
#include "experiments/infant/infant_results.h"
#include "experiments/testing/conformance.h"
#include "sim/icub_platform.h"

namespace ontogeny::experiments {
namespace {

namespace kit = testing::detail;

// Three short stages: the stop lands in the middle of them.
const testing::Settings kShortStudy = {"study.first_stage=8",       "study.last_stage=10",
                                       "study.hand_regard_s=6",     "study.object_s=4",
                                       "study.trials_per_object=1", "reach.max_steps=10"};

RunOutcome resume(const std::filesystem::path& folder) {
  RunRequest request;
  request.experiment = "infant";
  request.resume = folder;
  const std::atomic<bool> never{false};
  return run_command(request, StopRequest(never));
}

TEST(InfantResume, AStudyStoppedMidStageAndResumedEndsWithTheUninterruptedSummary) {
  const std::atomic<bool> never{false};
  const auto whole = kit::fresh_folder("infant", "whole");
  ASSERT_EQ(kit::run("infant", kShortStudy, whole, StopRequest(never)).exit_code, kExitComplete);
  const std::int64_t checks = kit::checks_of_a_whole_run("infant", kShortStudy);

  const auto cut = kit::fresh_folder("infant", "cut");
  // Past the first stage's checkpoint, before the last stage's end.
  const RunOutcome stopped =
      kit::run("infant", kShortStudy, cut, StopRequest(never, checks * 3 / 5, false));
  ASSERT_EQ(stopped.exit_code, kExitStopped);
  ASSERT_TRUE(std::filesystem::exists(cut / kCheckpointFile)) << "the stop kept no checkpoint";
  const RunOutcome resumed = resume(cut);
  ASSERT_EQ(resumed.exit_code, kExitComplete) << resumed.message;
  EXPECT_EQ(kit::summary_without_wall_clock(cut), kit::summary_without_wall_clock(whole));
  // All that was learned, the saccade maps included, ends the same too.
  EXPECT_EQ(kit::read_file(cut / "memory.json"), kit::read_file(whole / "memory.json"));
  std::filesystem::remove_all(whole);
  std::filesystem::remove_all(cut);
}

// The saccade phase runs in its own world on its own random numbers: with it or without it the
// rest of the study is the same computation, and only the saccade keys (and the body time) tell
// them apart; with it, each stage's test scored some targets.
TEST(InfantSaccadePhase, LeavesTheRestOfTheStudyAsItWasAndScoresEachStage) {
  const std::atomic<bool> never{false};
  const testing::Settings two = {"study.first_stage=9",       "study.last_stage=10",
                                 "study.hand_regard_s=6",     "study.object_s=4",
                                 "study.trials_per_object=1", "reach.max_steps=10"};
  testing::Settings without = two;
  without.push_back("study.saccade_phase=false");
  const auto on = kit::fresh_folder("infant", "saccades_on");
  const auto off = kit::fresh_folder("infant", "saccades_off");
  ASSERT_EQ(kit::run("infant", two, on, StopRequest(never)).exit_code, kExitComplete);
  ASSERT_EQ(kit::run("infant", without, off, StopRequest(never)).exit_code, kExitComplete);
  nlohmann::json a = kit::summary_without_wall_clock(on), b = kit::summary_without_wall_clock(off);
  for (const int stage : {8, 9}) {
    EXPECT_GT(a["saccade_fixations_per_stage"][stage].get<double>(), 30.0) << stage + 1;
    EXPECT_GE(a["saccade_fixation_rate_per_stage"][stage].get<double>(), 0.0);
    EXPECT_LE(a["saccade_fixation_rate_per_stage"][stage].get<double>(), 1.0);
  }
  EXPECT_EQ(a["saccade_fixation_rate_final"], a["saccade_fixation_rate_per_stage"][9]);
  EXPECT_TRUE(b["saccade_fixation_rate_final"].is_null());
  EXPECT_GT(a["sim_seconds"].get<double>(), b["sim_seconds"].get<double>());
  for (const char* key : {"saccade_fixation_rate_final", "saccade_fixation_rate_per_stage",
                          "saccade_fixations_per_stage", "sim_seconds"}) {
    a.erase(key), b.erase(key);
  }
  EXPECT_EQ(a, b);
  std::filesystem::remove_all(on);
  std::filesystem::remove_all(off);
}

TEST(InfantResume, AFreshRunInTheFolderForgetsTheOldCheckpoint) {
  const std::atomic<bool> never{false};
  const auto dir = kit::fresh_folder("infant", "fresh");
  ASSERT_EQ(kit::run("infant", kShortStudy, dir, StopRequest(never, 5, false)).exit_code,
            kExitStopped);
  std::filesystem::create_directories(dir);
  kit::run("infant", kShortStudy, dir, StopRequest(never, 1, false));
  EXPECT_FALSE(std::filesystem::exists(dir / kCheckpointFile));
  std::filesystem::remove_all(dir);
}

TEST(InfantResume, ResumeIsRefusedWithKeysForAnExperimentWithoutCheckpointsOrWithoutAFolder) {
  const auto dir = kit::fresh_folder("infant", "refused");
  std::filesystem::create_directories(dir);
  const std::atomic<bool> never{false};
  RunRequest request;
  request.experiment = "infant";
  request.resume = dir;
  EXPECT_EQ(run_command(request, StopRequest(never)).exit_code, kExitBadInput);  // no config.json
  request.sets = {"seed=2"};
  EXPECT_EQ(run_command(request, StopRequest(never)).exit_code, kExitBadInput);
  request.sets.clear();
  request.experiment = "grasping";
  const RunOutcome grasping = run_command(request, StopRequest(never));
  EXPECT_EQ(grasping.exit_code, kExitBadInput);
  EXPECT_NE(grasping.message.find("cannot be resumed"), std::string::npos) << grasping.message;
  std::filesystem::remove_all(dir);
}

// The rows of a run's recognition_trials.csv, each by its column names.
std::vector<std::map<std::string, double>> trial_rows(const std::filesystem::path& folder) {
  std::ifstream in(folder / "recognition_trials.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream header(line); std::getline(header, line, ',');) names.push_back(line);
  std::vector<std::map<std::string, double>> rows;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    auto& row = rows.emplace_back();
    for (const std::string& name : names) {
      std::string cell;
      std::getline(cells, cell, ',');
      row[name] = cell.empty() ? std::nan("") : std::stod(cell);
    }
  }
  return rows;
}

// Spec §4.13's test places (experimenter.close_to=hand): a close toy's centre 6-15 cm from a
// hand's grasp point, a far one at least 20 cm from both (far_m is 25 cm from the hands'
// centres, which lie 2-5 cm from their grasp points); two stages, two close trials and one far
// per toy.
TEST(InfantPlacement, CloseTestToysLieNearAHandAndFarOnesFarFromBoth) {
  const std::atomic<bool> never{false};
  const auto folder = kit::fresh_folder("infant", "placement");
  const testing::Settings settings = {"study.first_stage=9",       "study.last_stage=10",
                                      "study.hand_regard_s=4",     "study.object_s=2",
                                      "study.trials_per_object=3", "reach.max_steps=10",
                                      "experimenter.close_to=hand"};
  ASSERT_EQ(kit::run("infant", settings, folder, StopRequest(never)).exit_code, kExitComplete);
  const auto rows = trial_rows(folder);
  ASSERT_EQ(rows.size(), 18u);
  for (const auto& r : rows) {
    if (r.at("close") == 1.0) {
      EXPECT_GE(r.at("hand_distance_m"), 0.06 - 1e-9) << "stage " << r.at("stage");
      EXPECT_LE(r.at("hand_distance_m"), 0.15 + 1e-9) << "stage " << r.at("stage");
    } else {
      EXPECT_GE(r.at("hand_distance_m"), 0.20) << "stage " << r.at("stage");
    }
  }
  std::filesystem::remove_all(folder);
}

// The platform's four saccade toys stand on the table in view of the home pose; the study's world
// takes them off it, so that no eye sees them.
TEST(InfantWorld, ThePlatformsOwnToysLeaveBothEyesView) {
  namespace names = sim::icub_names;
  auto body = sim::make_icub_platform();
  auto in_view = [&](const char* camera) {
    int n = 0;
    for (const char* toy : names::kToyBodies) {
      const auto px = body->world().project_to_pixels(camera, body->world().body_position(toy));
      n += px && px->x() >= 0.0 && px->x() < 320.0 && px->y() >= 0.0 && px->y() < 240.0;
    }
    return n;
  };
  ASSERT_GE(in_view(names::kLeftCamera) + in_view(names::kRightCamera), 1);
  clear_platform_toys(*body);
  EXPECT_EQ(in_view(names::kLeftCamera), 0);
  EXPECT_EQ(in_view(names::kRightCamera), 0);
}

TEST(InfantSettings, AnUpsideDownRangeOfTheExperimentersIsRefusedByName) {
  const std::atomic<bool> never{false};
  const auto dir = kit::fresh_folder("infant", "upside-down");
  for (const testing::Settings& sets :
       {testing::Settings{"experimenter.leg_min_s=5", "experimenter.leg_max_s=1"},
        testing::Settings{"experimenter.turn_min_deg=50", "experimenter.turn_max_deg=10"}}) {
    const RunOutcome out = kit::run("infant", sets, dir, StopRequest(never));
    EXPECT_EQ(out.exit_code, kExitBadInput);
    EXPECT_NE(out.message.find(sets[0].substr(0, sets[0].find('='))), std::string::npos)
        << out.message;
    EXPECT_FALSE(std::filesystem::exists(dir)) << "nothing is written";
  }
  infant::ExperimenterOptions fine;
  EXPECT_EQ(fine.validate(), "");
}

// Which reaches a power grasp follows (grasp.after): the paper's every visually elicited reach
// carried out, or only those that end with the hand feeling the toy; never one not carried out.
TEST(InfantSettings, APowerGraspFollowsEveryReachCarriedOutOrOnlyThoseThatTouch) {
  infant::InfantSettings s;
  EXPECT_EQ(s.grasp_after, "reach");
  EXPECT_TRUE(s.grasps_after(true, false));
  EXPECT_TRUE(s.grasps_after(true, true));
  EXPECT_FALSE(s.grasps_after(false, true));
  s.grasp_after = "touch";
  EXPECT_FALSE(s.grasps_after(true, false));
  EXPECT_TRUE(s.grasps_after(true, true));
  EXPECT_FALSE(s.grasps_after(false, true));
}

// Hand-counted records: stage 3 with two trials (a confident success, a wrong guess), one
// object-session request carried out that reached the toy and whose grasp did not hold, one PO
// of the cube made there.
TEST(InfantSummary, PerStageFiguresAreTheRecordsCountedByStage) {
  infant::InfantResults r{infant::InfantSettings{}};
  r.toys = {"ball", "cube", "hammer"};
  infant::StageRecord st;
  st.stage = 3, st.hand_in_view_frames = 8, st.hand_recognised_frames = 2;
  st.features_sum = 9, st.features_graphs = 3;
  st.saccade_fixations = 120, st.saccade_targets = 20, st.saccade_within_two = 19;
  r.stages.push_back(st);
  infant::TrialRecord good, bad;
  good.stage = bad.stage = 3;
  good.success = true, good.how = "visual", good.answer = 1, good.answer_label = "cube";
  bad.how = "guess", bad.ambiguous = true, bad.answer = 2, bad.answer_label = "ball";
  r.trials = {good, bad};
  infant::StudyRequest q;
  q.reach.stage = 3, q.reach.carried_out = true, q.reach.success = true, q.held = false;
  r.requests = {q, infant::StudyRequest{.reach = {.stage = 3}}};
  r.po_events.push_back({.stage = 3, .po = 0, .created = true, .features = 3, .label = "cube"});
  r.grasps.push_back({.stage = 3, .toy = 1, .po = 0, .held = true, .closure_percent = 40.0});
  r.grasps.push_back({.stage = 3, .toy = 1, .po = 0, .held = true, .closure_percent = 60.0});
  const nlohmann::json s = r.summary();
  EXPECT_EQ(s["hand_recognised_per_stage"][2], 0.25);
  EXPECT_TRUE(s["hand_recognised_per_stage"][1].is_null());  // stage 2 did not run
  EXPECT_EQ(s["features_per_graph_per_stage"][2], 3.0);
  EXPECT_EQ(s["recognition_success_per_stage"][2], 0.5);
  EXPECT_EQ(s["recognition_certainty_per_stage"][2], 0.5);
  EXPECT_EQ(s["ambiguous_share_per_stage"][2], 0.5);
  EXPECT_EQ(s["recognition_failures_per_stage"]["guess"][2], 1.0);
  EXPECT_EQ(s["recognition_failures_per_stage"]["vision"][2], 0.0);
  EXPECT_EQ(s["reach_requests_per_stage"][2], 2.0);
  EXPECT_EQ(s["reaches_carried_out_per_stage"][2], 1.0);
  EXPECT_EQ(s["reach_success_per_stage"][2], 1.0);  // it reached the toy
  EXPECT_EQ(s["reach_held_per_stage"][2], 0.0);     // and its grasp did not hold
  EXPECT_EQ(s["new_proto_objects_per_stage"]["cube"][2], 1.0);
  EXPECT_EQ(s["new_proto_objects_per_stage"]["ball"][2], 0.0);
  EXPECT_EQ(s["closure_percent_cube"], 50.0);
  EXPECT_NEAR(s["closure_sd_cube"].get<double>(), std::sqrt(200.0), 1e-12);
  EXPECT_EQ(s["recognition_success_total"], 0.5);
  EXPECT_EQ(s["saccade_fixation_rate_per_stage"][2], 0.95);
  EXPECT_EQ(s["saccade_fixations_per_stage"][2], 120.0);
  EXPECT_EQ(s["saccade_fixation_rate_final"], 0.95);  // the last stage run's
}

// Hand-counted requests by the proto-object that asked: stage 2, POs 0, 0 and 1 (3 requests, 2
// asking); stage 3, PO 1; stage 4, none; stage 8, POs 2, 2, 2 and 3; stage 9, PO 4; stage 10,
// none. A stage without requests has no ratio; a pool with a stage that did not run has none.
TEST(InfantSummary, RequestsPerAskingProtoObjectCountEachAskerOncePerStage) {
  infant::InfantResults r{infant::InfantSettings{}};
  for (int s : {2, 3, 4, 8, 9, 10}) r.stages.push_back({.stage = s});
  auto ask = [&](int stage, int po) {
    r.requests.push_back(infant::StudyRequest{.po = po, .reach = {.stage = stage}});
  };
  for (const auto& [stage, po] : std::vector<std::pair<int, int>>{
           {2, 0}, {2, 0}, {2, 1}, {3, 1}, {8, 2}, {8, 2}, {8, 2}, {8, 3}, {9, 4}}) {
    ask(stage, po);
  }
  nlohmann::json s = r.summary();
  const nlohmann::json& asking = s["reach_asking_proto_objects_per_stage"];
  const nlohmann::json& per = s["reach_requests_per_asking_proto_object_per_stage"];
  EXPECT_TRUE(asking[0].is_null());  // stage 1 did not run
  EXPECT_EQ(asking[1], 2.0);
  EXPECT_EQ(asking[3], 0.0);
  EXPECT_EQ(asking[7], 2.0);
  EXPECT_EQ(per[1], 1.5);
  EXPECT_EQ(per[2], 1.0);
  EXPECT_TRUE(per[3].is_null());  // no request at stage 4
  EXPECT_EQ(per[7], 2.0);
  EXPECT_EQ(per[8], 1.0);
  EXPECT_DOUBLE_EQ(s["reach_requests_per_asking_proto_object_stages_2_to_4"].get<double>(),
                   4.0 / 3);
  EXPECT_DOUBLE_EQ(s["reach_requests_per_asking_proto_object_stages_8_to_10"].get<double>(),
                   5.0 / 3);
  r.stages.pop_back();  // stage 10 did not run
  s = r.summary();
  EXPECT_TRUE(s["reach_requests_per_asking_proto_object_stages_8_to_10"].is_null());
}

// The later stages' reach success pools their reaches: of those carried out at 7-10, the ones
// that reached the toy (stage 3's reach and a request not carried out do not count), the ones
// whose grasp held, and the reached ones of every request.
TEST(InfantSummary, TheLaterStagesReachSuccessPoolsTheirReaches) {
  infant::InfantResults r{infant::InfantSettings{}};
  auto request = [](int stage, bool carried_out, bool reached, bool held) {
    infant::StudyRequest q;
    q.reach.stage = stage, q.reach.carried_out = carried_out, q.reach.success = reached;
    q.held = held;
    return q;
  };
  r.requests = {request(3, true, true, true), request(7, true, false, false),
                request(8, true, true, false), request(10, true, true, true),
                request(10, false, false, false)};
  const nlohmann::json s = r.summary();
  EXPECT_EQ(s["reaches_carried_out_stages_7_to_10"], 3);
  EXPECT_DOUBLE_EQ(s["reach_success_stages_7_to_10"].get<double>(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s["reach_held_stages_7_to_10"].get<double>(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(s["reach_success_per_request_stages_7_to_10"].get<double>(), 2.0 / 4.0);
}

TEST(InfantSummary, ResultsRoundTripThroughTheCheckpointExactly) {
  infant::InfantResults r{infant::InfantSettings{}};
  infant::TrialRecord t;
  t.certainty = std::nan("");  // NaN must come back as NaN: CBOR keeps it
  t.closure_percent = 0.1 + 0.2;
  r.trials = {t};
  r.transitions = {{{"from", 1}, {"to", 2}, {"reason", "x"}}};
  const auto bytes = nlohmann::json::to_cbor(r.to_json());
  infant::InfantResults back{infant::InfantSettings{}};
  back.restore(nlohmann::json::from_cbor(bytes));
  ASSERT_EQ(back.trials.size(), 1u);
  EXPECT_TRUE(std::isnan(back.trials[0].certainty));
  EXPECT_EQ(back.trials[0].closure_percent, 0.1 + 0.2);
  EXPECT_EQ(back.transitions, r.transitions);
}

TEST(ExperimenterLeg, StartsWhereTheToyIsAndEndsAtTheWaypointTurnedByItsAngle) {
  std::mt19937_64 rng(7);
  infant::ExperimenterOptions o;
  infant::ToyPose from;
  from.centre = Eigen::Vector3d(0.1, 0.2, 0.3);
  from.turn = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()));
  const Eigen::Vector3d to(0.3, -0.1, 0.5);
  const infant::Leg leg(from, to, o, rng);
  EXPECT_GE(leg.seconds(), o.leg_min_s);
  EXPECT_LE(leg.seconds(), o.leg_max_s + o.pause_max_s);
  EXPECT_LT((leg.at(0.0).centre - from.centre).norm(), 1e-12);
  EXPECT_LT(leg.at(0.0).turn.angularDistance(from.turn), 1e-9);
  const infant::ToyPose end = leg.at(leg.seconds());
  EXPECT_LT((end.centre - to).norm(), 1e-12);
  const double turned = end.turn.angularDistance(from.turn) * 180.0 / M_PI;
  EXPECT_GE(turned, o.turn_min_deg - 1e-9);
  EXPECT_LE(turned, o.turn_max_deg + 1e-9);
}

TEST(ExperimenterLeg, HalfWayThroughTheMoveIsHalfWayThere) {
  infant::ExperimenterOptions o;
  o.pause_probability = 0.0;  // so that seconds() is the move alone
  std::mt19937_64 rng(3);
  const infant::ToyPose from;
  const Eigen::Vector3d to(1.0, 2.0, -1.0);
  const infant::Leg leg(from, to, o, rng);
  EXPECT_LT((leg.at(0.5 * leg.seconds()).centre - 0.5 * to).norm(), 1e-12);
}

TEST(ExperimenterTurn, RandomTurnsAreUnitQuaternionsSpreadOverTheSphere) {
  std::mt19937_64 rng(11);
  Eigen::Vector3d mean_x = Eigen::Vector3d::Zero();
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Quaterniond q = infant::random_turn(rng);
    EXPECT_NEAR(q.norm(), 1.0, 1e-12);
    mean_x += q * Eigen::Vector3d::UnitX();
  }
  // A uniform rotation sends x anywhere on the sphere: the mean direction is near zero.
  EXPECT_LT((mean_x / n).norm(), 0.05);
}

}  // namespace
}  // namespace ontogeny::experiments
