// End-to-end tests of the `ontogeny` program: error messages and exit codes, a short `handeye`
// run that must show learning, determinism, config round trip and Ctrl-C.

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "core/testing/run_program.h"

namespace {

namespace fs = std::filesystem;
using ::testing::EndsWith;
using ::testing::HasSubstr;

using Result = ontogeny::core::testing::ProgramResult;

Result run(const std::string& args) {
  return ontogeny::core::testing::run_shell(std::string(ONTOGENY_BINARY) + " " + args + " 2>&1");
}

// Per-process folders, so two test runs on one machine never share files.
fs::path scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("ontogeny_cli_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// The rows of a CSV file written by the app, header first.
std::vector<std::vector<std::string>> read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    rows.emplace_back();
    while (std::getline(ss, cell, ',')) rows.back().push_back(cell);
  }
  return rows;
}

// A short run: one arm, fewer movements and babbling saccades than the paper's protocol.
const std::string kShort =
    " --quiet --set handeye.arms=left --set handeye.movements=80 --set handeye.test_every=40"
    " --set vm.babble_movements=200 --set vm.refinements=80";

TEST(Cli, UnknownExperimentIsABadInput) {
  const fs::path out = scratch("unknown_experiment");
  const Result r = run("run handeyes --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("unknown experiment 'handeyes'; experiments: handeye"));
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, BadConfigValuesNameTheKeyAndWriteNothing) {
  const fs::path out = scratch("bad_config");
  struct Case {
    std::string set, message;
  };
  for (const Case& c : {Case{"robot.forarm_length=0.3",
                             "unknown config key 'robot.forarm_length' (did you mean "
                             "'robot.forearm_length'?)"},
                        Case{"handeye.movements=many",
                             "config key 'handeye.movements': expected an integer in [1, 5000], "
                             "got 'many'"},
                        Case{"robot.forearm_length=5",
                             "config key 'robot.forearm_length': 5 is out of range; allowed: a "
                             "number in [0.1, 0.6]"},
                        Case{"handeye.arms=three", "allowed: one of: left, right, both"}}) {
    const Result r = run("run handeye --out " + out.string() + " --set " + c.set);
    EXPECT_EQ(r.exit_code, 2) << c.set;
    EXPECT_THAT(r.output, HasSubstr(c.message));
    EXPECT_FALSE(fs::exists(out)) << c.set;
  }
}

// A full disk: the write that fails names its file and the reason, leaves no temporary file, and
// the folder holds no summary.json, so it never claims to be whole. Needs root to mount a small
// tmpfs (CI runs as root); skipped otherwise.
TEST(Cli, AFullDiskNamesTheFileAndLeavesNoSummaryNorTemporaryFile) {
  const fs::path disk = scratch("full_disk");
  fs::create_directories(disk);
  const std::string mount = "mount -t tmpfs -o size=48k tmpfs " + disk.string() + " 2>/dev/null";
  if (::geteuid() != 0 || std::system(mount.c_str()) != 0) GTEST_SKIP() << "needs root";
  struct Unmount {
    fs::path dir;
    ~Unmount() { (void)std::system(("umount " + dir.string()).c_str()); }
  } unmount{disk};
  const fs::path out = disk / "run";
  const Result r = run("run handeye --quiet --out " + out.string() +
                       " --set handeye.arms=left --set handeye.movements=2 "
                       "--set handeye.test_positions=1 --set vm.babble_movements=10 "
                       "--set vm.refinements=2");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("could not write the results: cannot write '"));
  EXPECT_THAT(r.output, HasSubstr("No space left on device"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos)
        << "temporary file left: " << entry.path();
  }
}

TEST(Cli, UnwritableOutputFolderFailsBeforeSimulating) {
  const Result r = run("run handeye --out /proc/ontogeny-no-such-place");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("cannot create output folder '/proc/ontogeny-no-such-place'"));
}

TEST(Cli, ListNamesExperimentsAndKeysWithDefaults) {
  const Result r = run("list");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("handeye:"));
  EXPECT_THAT(r.output, HasSubstr("robot.forearm_length"));
  EXPECT_THAT(r.output, HasSubstr("default 0.25"));
}

TEST(Cli, ShortHandEyeRunLearnsAndWritesTheRunFolder) {
  const fs::path out = scratch("short_run");
  const Result r = run("run handeye --seed 3 --out " + out.string() + kShort);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("report: " + (out / "report.html").string()));
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["complete"], true);
  EXPECT_EQ(s["experiment"], "handeye");
  EXPECT_EQ(s["movements_total"], 80);
  // Learning happened: no reach is possible before any link, and reaching succeeds later.
  const auto rows = read_csv(out / "reach_trials.csv");
  int before = 0, after = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& cells = rows[i];
    ASSERT_GE(cells.size(), 7u);
    if (cells[1] == "0") before += cells[6] == "1";
    if (cells[1] == "80") after += cells[6] == "1";
  }
  EXPECT_EQ(before, 0);  // the protocol's baseline: nothing is linked before any movement
  EXPECT_GE(after, 6);   // of 10: learning happened
  EXPECT_TRUE(s.contains("matured"));
  EXPECT_TRUE(fs::exists(out / "memory.json"));
  EXPECT_GT(read_json(out / "memory.json")["arms"]["left"]["links"].size(), 10u);
  EXPECT_GT(s["links_new"].get<double>(), 10);
  EXPECT_GT(s["ignored_movements_total"].get<double>(), 0);
  EXPECT_GT(s["real_time_factor"].get<double>(), 0);
  // config.json is nested by key path and complete.
  const nlohmann::json c = read_json(out / "config.json");
  EXPECT_EQ(c["robot"]["forearm_length"], 0.25);
  EXPECT_EQ(c["seed"], 3);
  EXPECT_TRUE(fs::exists(out / "series.csv"));
  std::ifstream report(out / "report.html");
  const std::string html((std::istreambuf_iterator<char>(report)), {});
  EXPECT_THAT(html, HasSubstr("Fig. 16"));
  EXPECT_THAT(html, HasSubstr("Fig. 9"));
}

// Starts `ontogeny run <experiment>` into `out`, interrupts it with SIGINT once it has been
// simulating for `after`, and returns the exit status (-1 if it did not exit normally).
int interrupted_run(const std::string& experiment, const fs::path& out,
                    std::chrono::milliseconds after) {
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, STDOUT_FILENO);
    dup2(devnull, STDERR_FILENO);
    execl(ONTOGENY_BINARY, ONTOGENY_BINARY, "run", experiment.c_str(), "--quiet", "--out",
          out.c_str(), nullptr);
    _exit(127);
  }
  // Wait until the run has started simulating (config.json is written first), then interrupt.
  for (int i = 0; i < 100 && !fs::exists(out / "config.json"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(after);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Ctrl-C: exit 130 with what was measured so far, marked incomplete.
void expect_partial_results(const fs::path& out) {
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["complete"], false);
  EXPECT_TRUE(fs::exists(out / "report.html"));
  EXPECT_TRUE(fs::exists(out / "series.csv"));
}

// Two runs into one folder: the second is refused, naming the first's process, and the first
// runs on undisturbed (it used to end with one run's config.json beside the other's summary).
TEST(Cli, ASecondRunIntoAFolderInUseIsRefusedNamingTheHolder) {
  const fs::path out = scratch("locked");
  const pid_t first = fork();
  ASSERT_GE(first, 0);
  if (first == 0) {
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, STDOUT_FILENO);
    dup2(devnull, STDERR_FILENO);
    execl(ONTOGENY_BINARY, ONTOGENY_BINARY, "run", "handeye", "--quiet", "--out", out.c_str(),
          nullptr);
    _exit(127);
  }
  for (int i = 0; i < 200 && !fs::exists(out / "config.json"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  const Result second = run("run handeye --quiet --seed 2 --out " + out.string());
  kill(first, SIGINT);
  int status = 0;
  waitpid(first, &status, 0);
  EXPECT_EQ(second.exit_code, 2) << second.output;
  EXPECT_THAT(second.output,
              HasSubstr("is in use by another run (process " + std::to_string(first) + ")"));
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_EQ(read_json(out / "config.json")["seed"], 1);  // the first run's, untouched
  EXPECT_EQ(read_json(out / "summary.json")["seed"], 1);
}

// A folder that holds another run's file is refused before anything is written: never a mixed
// folder (another experiment's memory.json beside the new results).
TEST(Cli, AFolderHoldingAnotherRunsFileIsRefusedAndLeftAlone) {
  const fs::path out = scratch("foreign");
  fs::create_directories(out);
  std::ofstream(out / "memory.json") << "{}";
  const Result r = run("run pas-head --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("holds 'memory.json', which is not a file of a pas-head run"));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(out)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"memory.json"});
}

TEST(Cli, CtrlCStopsTheRunAndKeepsWhatWasMeasured) {
  const fs::path out = scratch("interrupted");
  EXPECT_EQ(interrupted_run("handeye", out, std::chrono::milliseconds(2500)), 130);
  expect_partial_results(out);
}

TEST(Cli, CtrlCStopsSaccadesAndScaffoldingToo) {
  for (const std::string experiment : {"saccades", "scaffolding"}) {
    SCOPED_TRACE(experiment);
    const fs::path out = scratch("interrupted_" + experiment);
    // Both runs take well over 4 s by default (saccades ~1 min, scaffolding ~20 s).
    EXPECT_EQ(interrupted_run(experiment, out, std::chrono::milliseconds(4000)), 130);
    expect_partial_results(out);
  }
}

}  // namespace

namespace {

TEST(Cli, PasHeadLearnsToTrackAndEvade) {
  const fs::path out = scratch("pas_head");
  const Result r = run("run pas-head --quiet --seed 2 --out " + out.string() +
                       " --set tracking.seconds=12 --set evading.seconds=3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["complete"], true);
  EXPECT_EQ(s["sequences"], 5);  // 2N + 1 for the 2-DOF head
  EXPECT_EQ(s["exploration_samples"], 50);
  // Tracking holds the cup near the centre whenever it rests, though the person moves it up to
  // ~0.3 of the view away, within the paper's 1-2 % (0.0145 here; an SMP trained 20 epochs
  // instead of 4000 leaves 0.36); evading pushes it away from the centre (0.17 here).
  ASSERT_FALSE(s["tracking_residual_error"].is_null());
  EXPECT_LT(s["tracking_residual_error"].get<double>(), 0.02);
  ASSERT_FALSE(s["evading_min_distance"].is_null());
  EXPECT_GT(s["evading_min_distance"].get<double>(), 0.1);
  EXPECT_TRUE(fs::exists(out / "report.html"));
}

// Checked with the rest of the config, before anything is written (it used to fail after
// config.json was written, with exit 1 and no key named).
TEST(Cli, PasHeadNeedsAFreeHeadJoint) {
  const fs::path out = scratch("pas_head_all_locked");
  const Result r =
      run("run pas-head --out " + out.string() + " --set robot.locked_joints=HeadYaw,HeadPitch");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("robot.locked_joints: every head joint is locked"));
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, PasHeadRejectsAJointThatDoesNotExist) {
  const fs::path out = scratch("pas_head_bad");
  const Result r = run("run pas-head --out " + out.string() + " --set robot.locked_joints=Neck");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output,
              HasSubstr("'Neck' is not a joint of the NAO platform; its joints are HeadYaw"));
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, PasArmLearnsToReach) {
  const fs::path out = scratch("pas_arm");
  const Result r = run("run pas-arm --quiet --seed 3 --out " + out.string() +
                       " --set reaching.trials=4 --set reaching.wide_trials=2"
                       " --set reaching.trial_seconds=5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["complete"], true);
  EXPECT_EQ(s["sequences"], 11);  // 2N + 1 for the 5-DOF arm
  EXPECT_EQ(s["exploration_samples"], 121);
  EXPECT_EQ(s["reach_trials"], 6);
  // Learning happened: every near reach starts at least 0.2 from the marker (so a still arm
  // fails the strict 0.1) and ends much nearer; the wide reaches start at least 0.4 away (so
  // a still arm fails the paper's 0.2).
  ASSERT_FALSE(s["reach_final_visual_error"].is_null());
  EXPECT_LT(s["reach_final_visual_error"].get<double>(),
            0.5 * s["reach_initial_visual_error"].get<double>());
  // (The person picks places by the tip at home on its own copy of the robot; the robot's
  // resting tip sags a little, so a place may start just short of twice a threshold and go
  // unscored.)
  EXPECT_GE(s["reach_success_strict_scored"].get<int>(), 3);
  EXPECT_GE(s["reach_success_rate_strict"].get<double>(), 0.75);
  EXPECT_GE(s["reach_success_wide_scored"].get<int>(), 1);
  EXPECT_EQ(s["reach_success_rate_wide"], 1.0);
  // The SMP predicts where a move of m steps takes the tip: once the arm has got there, its
  // prediction is well within what "the tip stays" misses by, for the longer moves.
  const auto& predicted = s["smp_open_loop_error_by_m"];
  const auto& unchanged = s["smp_open_loop_no_change_error_by_m"];
  ASSERT_EQ(predicted.size(), 8u);
  for (std::size_t m = 3; m < 8; ++m) {
    EXPECT_LT(predicted[m].get<double>(), 0.5 * unchanged[m].get<double>()) << m + 1;
  }
  // In the closed loop, over the approach, the prediction beats no change by 150 ms.
  EXPECT_GE(s["tip_prediction_beats_no_change_to_ms"].get<int>(), 150);
  const auto trials = read_csv(out / "reach_trials.csv");
  ASSERT_EQ(trials.size(), 7u);
  EXPECT_EQ(trials[0][6], "initial_error");
  EXPECT_TRUE(fs::exists(out / "report.html"));
}

TEST(Cli, PasArmReexploresWhatALockedJointLeaves) {
  const fs::path out = scratch("pas_arm_locked");
  const Result r = run("run pas-arm --quiet --seed 1 --out " + out.string() +
                       " --set robot.locked_joints=RElbowYaw --set reaching.trials=1"
                       " --set reaching.wide_trials=0 --set test.open_loop=false");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["arm_dofs"], 4);
  EXPECT_EQ(s["sequences"], 9);  // 2 (N - 1) + 1
}

TEST(Cli, PasArmNeedsAFreeArmJoint) {
  const fs::path out = scratch("pas_arm_all_locked");
  const Result r = run("run pas-arm --out " + out.string() +
                       " --set robot.locked_joints=RShoulderPitch,RShoulderRoll,RElbowYaw,"
                       "RElbowRoll,RWristYaw");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("every arm joint is locked"));
  EXPECT_FALSE(fs::exists(out));
}

// A valid config under which the protocol cannot do all its parts (arms too short to reach any
// place the person can show) is exit 4 with the folder written, never 130: 130 means a stop.
TEST(Cli, PasArmWithNoPlaceToReachSaysSoAndIsNotAStop) {
  const fs::path out = scratch("pas_arm_no_places");
  const Result r = run("run pas-arm --quiet --out " + out.string() +
                       " --set robot.arm_link_scale=0.5 --set smp.epochs=10");
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_THAT(r.output, HasSubstr("could not carry out every part of its protocol"));
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["complete"], false);
  EXPECT_EQ(s["reach_targets_found"], 0);
  EXPECT_TRUE(fs::exists(out / "report.html"));
}

}  // namespace

namespace {

// A short `saccades` run: vision stages 8-10 only, fewer fixations and test targets.
const std::string kShortSaccades =
    " --quiet --set lcas.first_stage=8 --set lcas.max_fixations=120 --set lcas.window=30"
    " --set test.stage_targets=12 --set test.final_targets=24 --set stimuli.kinds=colour,bright";

TEST(Cli, SaccadesLearnAcrossVisionStagesAndWriteTheRunFolder) {
  const fs::path out = scratch("saccades");
  const Result r = run("run saccades --seed 2 --out " + out.string() + kShortSaccades);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["experiment"], "saccades");
  EXPECT_EQ(s["complete"], true);
  ASSERT_EQ(s["stages"].size(), 3u);
  EXPECT_EQ(s["stage_transitions"].size(), 2u);
  for (const auto& t : s["stage_transitions"]) EXPECT_FALSE(t["reason"].get<std::string>().empty());
  // The maps grow as the field widens; the saccades improve with learning.
  const auto& fields = s["fields_per_stage"];
  EXPECT_GT(fields[2].get<int>(), fields[0].get<int>());
  // The learner's own error after one movement: babbling at first (no saccade yet), learned
  // saccades by the last stage.
  const auto& learning = s["learning_error_px_per_stage"];
  EXPECT_LT(learning[2].get<double>(), learning[0].get<double>());
  // Scored at the learner's fovea: 23 of 24 here; with 15 learning fixations per stage instead
  // of up to 120, 21 of 24 (0.875).
  ASSERT_FALSE(s["fixation_success_rate_final"].is_null());
  EXPECT_GE(s["fixation_success_rate_final"].get<double>(), 0.9);
  EXPECT_EQ(s["fixation_scoring_radius_foveas"], 1.0);
  EXPECT_TRUE(fs::exists(out / "series.csv"));
  std::ifstream report(out / "report.html");
  const std::string html((std::istreambuf_iterator<char>(report)), {});
  EXPECT_THAT(html, HasSubstr("Fig. 2"));
  EXPECT_THAT(html, HasSubstr("Retina map"));
}

TEST(Cli, SaccadesSameSeedSameSummary) {
  const fs::path a = scratch("saccades_a"), b = scratch("saccades_b");
  const std::string tiny =
      " --quiet --set lcas.first_stage=9 --set lcas.max_fixations=25 --set test.stage_targets=4"
      " --set test.final_targets=4 --set camera.dropout_rate=0.05";
  ASSERT_EQ(run("run saccades --seed 5 --out " + a.string() + tiny).exit_code, 0);
  ASSERT_EQ(
      run("run saccades --quiet --config " + (a / "config.json").string() + " --out " + b.string())
          .exit_code,
      0);
  nlohmann::json sa = read_json(a / "summary.json"), sb = read_json(b / "summary.json");
  EXPECT_GT(sa["camera_frames_dropped"].get<int>(), 0);  // survived camera outages
  for (auto* s : {&sa, &sb}) {
    s->erase("wall_seconds");
    s->erase("real_time_factor");
  }
  EXPECT_EQ(sa, sb);
}

TEST(Cli, SaccadesRejectABadStageOrVisionTable) {
  const fs::path out = scratch("saccades_bad");
  Result r = run("run saccades --out " + out.string() + " --set lcas.first_stage=11");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("lcas.first_stage"));
  EXPECT_THAT(r.output, HasSubstr("[1, 10]"));
  r = run("run saccades --out " + out.string() +
          " --set vision.field_deg=30,45,60,70,80,60,105,125,150,180");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("stage 6 field_deg = 60 is below stage 5's 80"));
  r = run("run saccades --out " + out.string() + " --set vision.acuity_cpd=1,2,3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("expected 10 numbers (stages 1-10), got 3"));
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

namespace {

TEST(Cli, PasArmWithAMarkerThatIsNeverSeenDegradesAndSaysSo) {
  // The green tip painted over: the exploration is blind, the SMP predicts no effect of any
  // move, and the PAS keeps the arm still rather than moving on recall noise.
  const fs::path out = scratch("pas_arm_blind");
  const Result r = run("run pas-arm --quiet --seed 2 --out " + out.string() +
                       " --set world.arm_tip_marker=false --set reaching.trials=2"
                       " --set reaching.wide_trials=1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["complete"], true);
  EXPECT_EQ(s["arm_tip_ever_seen"], false);
  EXPECT_EQ(s["exploration_feature_missing"], s["exploration_samples"]);
  EXPECT_EQ(s["tip_hidden_fraction"], 1.0);
  EXPECT_EQ(s["reach_success_rate"], 0.0);
  // Still: a reach changes this error by tenths (0.26 at the start here); the blind arm's moves
  // by about a pixel at most (0.0012 with the 16 x 8 spheres of the NAO model, 0 before them).
  EXPECT_NEAR(s["reach_final_visual_error"].get<double>(),
              s["reach_initial_visual_error"].get<double>(), 0.01);
  // No goal shown: nothing to reach for, reported as such.
  const fs::path out2 = scratch("pas_arm_no_goal");
  ASSERT_EQ(run("run pas-arm --quiet --seed 2 --out " + out2.string() +
                " --set world.person_marker=false --set reaching.trials=1"
                " --set reaching.wide_trials=0 --set test.open_loop=false")
                .exit_code,
            0);
  EXPECT_EQ(read_json(out2 / "summary.json")["person_marker_ever_seen"], false);
}

}  // namespace

namespace {

// Table IV's order comes out of the grasp physics on the default toys and placement (20 grasps
// each; medians 90 > 70 > 63 on seeds 1-5, the same order on 11-14), and the run folder holds one
// row per grasp.
TEST(Cli, GraspingClosesTheHandFurthestOnTheHammerAndLeastOnTheCube) {
  const fs::path out = scratch("grasping");
  const Result r = run("run grasping --quiet --seed 3 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["complete"], true);
  EXPECT_EQ(s["toys"], nlohmann::json({"ball", "cube", "hammer"}));
  EXPECT_EQ(s["closure_order"], "hammer > ball > cube");
  EXPECT_GT(s["closure_percent_cube"].get<double>(), 30.0);    // the cube stopped the fingers
  EXPECT_LT(s["closure_percent_hammer"].get<double>(), 95.0);  // and so did the handle
  EXPECT_EQ(s["grasps"], 60);
  for (const char* toy : {"ball", "cube", "hammer"}) {
    EXPECT_EQ(s[std::string("reflex_missed_") + toy], 0) << toy;  // the palm felt every toy
  }
  std::ifstream csv(out / "grasps.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 61);  // header and 60 grasps
  // A folder without object files is refused before anything is written.
  const fs::path empty = scratch("grasping_no_toys");
  fs::create_directories(empty / "toys");
  const Result bad = run("run grasping --quiet --set objects.dir=" + (empty / "toys").string() +
                         " --out " + (empty / "out").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("objects.dir: no object files"));
  EXPECT_FALSE(fs::exists(empty / "out" / "summary.json"));
}

// The summary of a short grasping run (seed 12, 4 grasps per toy) with `sets` added; an empty
// object, and a failure, if it does not complete.
nlohmann::json short_grasping(const std::string& name, const std::string& sets) {
  const fs::path out = scratch("grasping_" + name);
  const Result r = run("run grasping --quiet --seed 12 --set grasping.grasps_per_toy=4 " + sets +
                       " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return r.exit_code == 0 ? read_json(out / "summary.json") : nlohmann::json::object();
}

// A handle held obliquely across the palm (a power grip's hold) lets the thumb close over it: the
// hammer closes further than held straight across, where the thumb meets the handle's end; toys
// without a handle are held the same either way.
TEST(Cli, AnObliqueHandleClosesTheHandFurtherAndLeavesOtherToysAsTheyWere) {
  nlohmann::json s[2] = {short_grasping("angle_0", "--set grasping.handle_angle_deg=0"),
                         short_grasping("angle_22", "--set grasping.handle_angle_deg=22.5")};
  EXPECT_GT(s[1]["closure_percent_hammer"].get<double>(),
            s[0]["closure_percent_hammer"].get<double>() + 8.0);
  EXPECT_EQ(s[0]["closure_percent_ball"], s[1]["closure_percent_ball"]);
  EXPECT_EQ(s[0]["closure_percent_cube"], s[1]["closure_percent_cube"]);
}

// Grasps are independent when the experimenter takes the toy away and the arm settles before
// each hold: the same hold, four times over, closes the hand the same each time. Held again at
// once, the hand starts from where the last squeeze pushed the arm, and the closures spread.
TEST(Cli, TheSameHoldClosesTheSameWhenTheArmSettlesBetweenGrasps) {
  const std::string same_hold =
      "--set grasping.position_jitter=0 --set grasping.rotation_jitter_deg=0 ";
  nlohmann::json s[2] = {short_grasping("settle_1", same_hold + "--set grasping.settle_seconds=1"),
                         short_grasping("settle_0", same_hold + "--set grasping.settle_seconds=0")};
  double spread_unsettled = 0.0;
  for (const char* toy : {"ball", "cube", "hammer"}) {
    const std::string key = std::string("closure_sd_") + toy;
    EXPECT_LT(s[0][key].get<double>(), 0.1) << toy;
    spread_unsettled = std::max(spread_unsettled, s[1][key].get<double>());
  }
  EXPECT_GT(spread_unsettled, 2.0);  // measured: 7.2 (ball), 14.8 (cube), 2.4 (hammer)
}

// Table II's hand posture: at stage 3 ("open/closed/open") every reflex and elbow-locked movement
// closes the hand to 50-100 % and the visually elicited ones keep it open; at stage 6 ("open") no
// movement does, and with reflexes.hand_posture=open none at all.
TEST(Cli, ReachingClosesTheHandDuringReflexesInTheOpenClosedOpenStages) {
  const auto fists = [&](const std::string& sets, const std::string& name) {
    const fs::path out = scratch(name);
    const Result r =
        run("run reaching --quiet --seed 4 --set study.max_hand_regard_s=15"
            " --set reaching.requests_per_toy=1 " +
            sets + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto rows = read_csv(out / "movements.csv");
    const auto col = [&](const std::string& c) {
      return std::find(rows[0].begin(), rows[0].end(), c) - rows[0].begin();
    };
    std::map<int, std::pair<int, int>> by_kind;  // kind -> (movements, with a fist)
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const auto at = static_cast<std::size_t>(col("fist_percent"));  // last: an empty one is cut
      const std::string f = at < rows[i].size() ? rows[i][at] : "";
      const bool fist = !f.empty() && f != "nan";
      auto& [n, with] = by_kind[std::stoi(rows[i][static_cast<std::size_t>(col("kind"))])];
      ++n;
      with += fist ? 1 : 0;
      if (fist) {
        EXPECT_GE(std::stod(f), 50.0);
        EXPECT_LE(std::stod(f), 100.0);
      }
    }
    return by_kind;
  };
  const std::string stage3 = "--set lcas.first_stage=3 --set lcas.last_stage=3";
  auto table = fists(stage3, "reaching_fists_3");
  for (const int kind : {0, 1}) {  // R and E: every one
    EXPECT_GT(table[kind].first, 0) << kind;
    EXPECT_EQ(table[kind].second, table[kind].first) << kind;
  }
  EXPECT_EQ(table[2].second, 0);  // V
  for (const auto& [kind, counts] :
       fists(stage3 + " --set reflexes.hand_posture=open", "reaching_fists_open")) {
    EXPECT_EQ(counts.second, 0) << kind;
  }
  for (const auto& [kind, counts] :
       fists("--set lcas.first_stage=6 --set lcas.last_stage=6", "reaching_fists_6")) {
    EXPECT_EQ(counts.second, 0) << kind;
  }
}

// Two late stages of hand regard: every movement visually elicited (Table II's rows 6+), K fields
// grow from empty, the robot looks at its hand after most movements and what it fixates is its
// hand (ground truth, which the learner never sees); with a wrist that barely wiggles (1 deg) the
// motion detector finds the hand less often.
TEST(Cli, ReachingLooksAtItsHandAfterItsMovementsAndLearnsWhereItSawIt) {
  const fs::path out = scratch("reaching");
  const std::string base =
      "run reaching --quiet --seed 2 --set lcas.first_stage=9"
      " --set lcas.last_stage=10 --set study.max_hand_regard_s=60"
      " --set reaching.requests_per_toy=1";
  const Result r = run(base + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["complete"], true);
  for (const int stage : {8, 9}) {  // stages 9 and 10
    EXPECT_EQ(s["visual_share_per_stage"][stage], 1.0);
    EXPECT_GE(s["hand_fixated_per_stage"][stage].get<double>(), 0.5) << stage + 1;
  }
  // Over both stages' fixations, most fixated points lie within 50 px of the hand's centre (the
  // summary's "on hand"); a point anywhere in the image would be that near by chance in about
  // 1 of 10 (the disc's share of 320 x 240).
  const auto rows = read_csv(out / "movements.csv");
  const auto column = [&](const std::string& name) {
    return std::find(rows[0].begin(), rows[0].end(), name) - rows[0].begin();
  };
  int fixated = 0, on_hand = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i][column("request")] != "0" || rows[i][column("hand_fixated")] != "1") continue;
    ++fixated;
    on_hand += std::stod(rows[i][column("fixation_truth_px")]) <= 50.0 ? 1 : 0;
  }
  EXPECT_GE(fixated, 6);
  EXPECT_GE(on_hand, 0.6 * fixated) << on_hand << " of " << fixated;
  EXPECT_TRUE(s["hand_fixated_per_stage"][0].is_null());  // stage 1 did not run
  EXPECT_GE(s["left_k_fields_per_stage"][9].get<int>(), 5);
  EXPECT_GE(
      s["left_v_fields_per_stage"][9].get<int>() + s["right_v_fields_per_stage"][9].get<int>(), 3);
  EXPECT_EQ(s["reach_requests_per_stage"][9], 3);
  EXPECT_EQ(s["stage_transitions"].size(), 1u);
  const fs::path stiff = scratch("reaching_stiff_wrist");
  ASSERT_EQ(run(base + " --set eyes.wiggle_deg=1 --out " + stiff.string()).exit_code, 0);
  const nlohmann::json t = read_json(stiff / "summary.json");
  EXPECT_LT(t["hand_fixated_per_stage"][9].get<double>(),
            s["hand_fixated_per_stage"][9].get<double>());
}

}  // namespace

namespace {

// A sweep runs every condition and seed in its own folder and aggregates them; run again after
// one run lost its summary, it runs that one alone, to the same summary, and keeps the rest.
TEST(Cli, SweepRunsEveryConditionAndSeedAndResumes) {
  const fs::path out = scratch("sweep");
  const std::string args =
      "sweep grasping --seeds 1-2 --grid grasping.grasps_per_toy=1,2 "
      "--set grasping.hand=left --workers 2 --out " +
      out.string();
  const Result first = run(args);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_THAT(first.output, HasSubstr("4 runs; 4 run now, 0 already complete, 0 failed"));
  const nlohmann::json before = read_json(out / "runs" / "c1-seed2" / "summary.json");
  EXPECT_EQ(before["hand"], "left");
  EXPECT_EQ(before["grasps_per_toy"], 2);
  fs::remove(out / "runs" / "c1-seed2" / "summary.json");
  const Result again = run(args);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("4 runs; 1 run now, 3 already complete, 0 failed"));
  nlohmann::json after = read_json(out / "runs" / "c1-seed2" / "summary.json");
  for (const char* wall : {"wall_seconds", "real_time_factor"}) {
    after.erase(wall);
  }
  nlohmann::json expected = before;
  expected.erase("wall_seconds");
  expected.erase("real_time_factor");
  EXPECT_EQ(after, expected);
  std::ifstream csv(out / "sweep.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 5);  // header and 4 runs
  // summary.csv: the paper's value beside a headline, Table IV's hammer closure (97 %), in the
  // last two columns (headline, paper) of both conditions' rows.
  std::ifstream summary(out / "summary.csv");
  int hammer_rows = 0;
  for (std::string line; std::getline(summary, line);) {
    if (line.find(",closure_percent_hammer,") == std::string::npos) continue;
    ++hammer_rows;
    EXPECT_THAT(line, EndsWith(",1,97"));
  }
  EXPECT_EQ(hammer_rows, 2);
  EXPECT_TRUE(fs::exists(out / "report.html"));
  // Bad input is refused before any run: a key no experiment has, an unknown backend, a Slurm
  // option on the local backend, the Slurm backend where Slurm's commands are not on PATH.
  const Result bad =
      run("sweep grasping --seeds 1 --grid nosuch.key=1 --out " + (out / "bad").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("unknown config key 'nosuch.key'"));
  const std::string bad_out = " --out " + (out / "bad").string();
  const Result backend = run("sweep grasping --seeds 1 --backend pbs" + bad_out);
  EXPECT_EQ(backend.exit_code, 2);
  EXPECT_THAT(backend.output, HasSubstr("--backend 'pbs': expected local or slurm"));
  const Result partition = run("sweep grasping --seeds 1 --partition debug" + bad_out);
  EXPECT_EQ(partition.exit_code, 2);
  EXPECT_THAT(partition.output, HasSubstr("--partition and --time-limit are for --backend slurm"));
  const Result no_slurm = ontogeny::core::testing::run_shell(
      "PATH=/nonexistent " + std::string(ONTOGENY_BINARY) +
      " sweep grasping --seeds 1 --backend slurm" + bad_out + " 2>&1");
  EXPECT_EQ(no_slurm.exit_code, 2);
  EXPECT_THAT(no_slurm.output, HasSubstr("--backend slurm: 'sbatch' is not on PATH"));
  // Where Slurm is installed, a SLURM_CONF naming no file (sbatch would retry it for a minute).
  const Result which = ontogeny::core::testing::run_shell("command -v sbatch squeue scancel");
  if (which.exit_code == 0) {
    const Result no_conf = ontogeny::core::testing::run_shell(
        "SLURM_CONF=/nonexistent/slurm.conf " + std::string(ONTOGENY_BINARY) +
        " sweep grasping --seeds 1 --backend slurm" + bad_out + " 2>&1");
    EXPECT_EQ(no_conf.exit_code, 2);
    EXPECT_THAT(no_conf.output,
                HasSubstr("SLURM_CONF is '/nonexistent/slurm.conf', which is not a file"));
  }
  EXPECT_FALSE(fs::exists(out / "bad"));
  // The same folder with another grid would mistake its runs for other conditions: refused.
  const Result other =
      run("sweep grasping --seeds 1-2 --grid grasping.grasps_per_toy=3 --out " + out.string());
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.output, HasSubstr("holds a sweep of another experiment, grid or --set"));
}

}  // namespace

namespace {

// A short `scaffolding` run: a coarse gravity scan, few trials.
const std::string kShortScaffolding =
    " --quiet --set gravity.step_deg=30 --set gravity.repeats=20 --set guided.trials=10"
    " --set autonomous.trials=2";

TEST(Cli, ScaffoldingLearnsFromGuidanceAndWritesTheRunFolder) {
  const fs::path out = scratch("scaffolding");
  const Result r = run("run scaffolding --seed 2 --out " + out.string() + kShortScaffolding);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["complete"], true);
  for (const char* key :
       {"gravity_force_rel_error", "gravity_moment_rel_error", "guided_trials",
        "guided_lift_success_rate", "unguided_lift_success_rate", "first_touch_on_handle_fraction",
        "handle_precision_train", "handle_recall_train", "handle_precision_novel",
        "handle_recall_novel", "false_handle_fraction_no_handle", "autonomous_lift_success",
        "objects"}) {
    EXPECT_TRUE(s.contains(key)) << key;
  }
  // The learned compensation predicts the hand's load within a few percent.
  EXPECT_LT(s["gravity_force_rel_error"].get<double>(), 0.1);
  EXPECT_LT(s["gravity_moment_rel_error"].get<double>(), 0.1);
  // Guided lifts beat the default centre grasp, which never lifts a mug by its handle (0 of 10
  // here; 3 of 10 guided).
  EXPECT_EQ(s["guided_trials"], 10);
  EXPECT_EQ(s["unguided_lift_success_rate"], 0.0);
  EXPECT_GE(s["guided_lift_success_rate"].get<double>(), 0.2);
  EXPECT_GE(s["classifier_interactions"].get<int>(), 1);
  // The first touches are on the handle, and the classifier learned from them finds handles on
  // the novel mugs and calls almost nothing a handle on the box and the ball (0.94 and 0.007
  // here); a classifier calling points at random would score the handles' small share of the
  // points, and call as large a share of the box and ball handle.
  EXPECT_GE(s["first_touch_on_handle_fraction"].get<double>(), 0.8);
  EXPECT_GE(s["handle_precision_novel"].get<double>(), 0.8);
  EXPECT_LE(s["false_handle_fraction_no_handle"].get<double>(), 0.05);
  EXPECT_EQ(s["classifier_labels"], "first_touch");  // the robot's own labels, not the truth
  EXPECT_EQ(s["objects"].size(), 6u);                // the novel objects, mug_small first
  for (const char* file : {"config.json", "series.csv", "trials.csv", "report.html"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  std::ifstream report(out / "report.html");
  const std::string html((std::istreambuf_iterator<char>(report)), {});
  EXPECT_THAT(html, HasSubstr("Fig. 2"));
  EXPECT_THAT(html, HasSubstr("image/png"));
}

// The true-label diagnostic changes what the classifier is trained on and nothing else, and
// says so in the summary.
TEST(Cli, ScaffoldingTrueLabelDiagnosticIsLabelledAndLeavesTheTrialsAlone) {
  const fs::path a = scratch("scaffolding_touch"), b = scratch("scaffolding_truth");
  const std::string args = kShortScaffolding + " --seed 2 --set autonomous.trials=0";
  ASSERT_EQ(run("run scaffolding --out " + a.string() + args).exit_code, 0);
  ASSERT_EQ(run("run scaffolding --out " + b.string() + args +
                " --set classifier.diagnostic_true_labels=true")
                .exit_code,
            0);
  const nlohmann::json sa = read_json(a / "summary.json"), sb = read_json(b / "summary.json");
  EXPECT_EQ(sa["classifier_labels"], "first_touch");
  EXPECT_EQ(sb["classifier_labels"], "true_handle_diagnostic");
  ASSERT_GE(sa["classifier_interactions"].get<int>(), 1);
  for (const char* key : {"guided_lifts", "classifier_interactions",
                          "first_touch_on_handle_fraction", "unguided_lift_success_rate"}) {
    EXPECT_EQ(sa[key], sb[key]) << key;
  }
}

// Barring the points whose neighbourhood a nearer surface hides (the default) lifts the precision
// on the training mug over the paper's classifier (`none`, 0.67 here: below the 0.8 target; 1.00
// barred) at no cost in recall (0.62 -> 0.64), and changes nothing but the classifier.
TEST(Cli, ScaffoldingBarringOccludedPointsLiftsPrecisionAndLeavesTheTrialsAlone) {
  const fs::path a = scratch("scaffolding_occluders"), b = scratch("scaffolding_paper_classifier");
  const std::string args = kShortScaffolding + " --seed 2 --set autonomous.trials=0";
  ASSERT_EQ(run("run scaffolding --out " + a.string() + args).exit_code, 0);
  ASSERT_EQ(run("run scaffolding --out " + b.string() + args + " --set classifier.occlusion=none")
                .exit_code,
            0);
  const nlohmann::json sa = read_json(a / "summary.json"), sb = read_json(b / "summary.json");
  EXPECT_EQ(sa["classifier_occlusion"], "occluders");
  EXPECT_EQ(sb["classifier_occlusion"], "none");
  EXPECT_GE(sa["handle_precision_train"].get<double>(), 0.8);
  EXPECT_LT(sb["handle_precision_train"].get<double>(), 0.8);
  EXPECT_GE(sa["handle_recall_train"].get<double>(), 0.55);
  EXPECT_GE(sa["handle_precision_novel"].get<double>(), sb["handle_precision_novel"].get<double>());
  EXPECT_GT(sa["occluded_voxel_fraction_train"].get<double>(), 0.0);
  for (const char* key : {"guided_lifts", "classifier_interactions",
                          "first_touch_on_handle_fraction", "occluded_voxel_fraction_train"}) {
    EXPECT_EQ(sa[key], sb[key]) << key;
  }
}

// Guided lifts of the training mug (object 0 of trials.csv, condition 1) in a run folder: all of
// them, and those that began with a first touch.
struct TrainingMugLifts {
  int lifted = 0, lifted_after_touch = 0;
};
TrainingMugLifts training_mug_lifts(const fs::path& out) {
  // Columns: trial, condition, object, yaw_deg, seen, touched, lifted, ...
  const auto rows = read_csv(out / "trials.csv");
  TrainingMugLifts n;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& cells = rows[i];
    if (cells.size() < 7 || cells[1] != "1" || cells[2] != "0" || cells[6] != "1") continue;
    ++n.lifted;
    n.lifted_after_touch += cells[5] == "1";
  }
  return n;
}

// The lookup table's key: by default (the paper) only lifts that began with a first touch are
// entries; keyed by the classifier, every lift of the training mug is (seed 3 has a lift without
// a touch), and the trials before the autonomous lifts are the same.
TEST(Cli, ScaffoldingClassifierKeyedTableTakesEveryLiftOfTheTrainingMug) {
  const fs::path a = scratch("scaffolding_key_touch"), b = scratch("scaffolding_key_classifier");
  const std::string args = kShortScaffolding + " --seed 3";
  ASSERT_EQ(run("run scaffolding --out " + a.string() + args).exit_code, 0);
  ASSERT_EQ(
      run("run scaffolding --out " + b.string() + args + " --set autonomous.table_key=classifier")
          .exit_code,
      0);
  const nlohmann::json sa = read_json(a / "summary.json"), sb = read_json(b / "summary.json");
  const TrainingMugLifts la = training_mug_lifts(a), lb = training_mug_lifts(b);
  EXPECT_EQ(la.lifted, lb.lifted);
  EXPECT_EQ(sa["guided_lifts"], sb["guided_lifts"]);
  ASSERT_GT(la.lifted, la.lifted_after_touch);  // the seed shows the difference
  EXPECT_EQ(sa["lookup_entries"].get<int>(), la.lifted_after_touch);
  EXPECT_EQ(sb["lookup_entries"].get<int>(), lb.lifted);
}

TEST(Cli, ScaffoldingMalformedObjectFileNamesTheFile) {
  const fs::path dir = scratch("scaffolding_objects"), out = scratch("scaffolding_bad");
  fs::create_directories(dir);
  std::ofstream(dir / "cup.xml") << "<mujoco><worldbody><body name=\"cup\"><geom type=\"box\"";
  const Result r = run("run scaffolding --quiet --out " + out.string() +
                       " --set objects.extra_dir=" + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("cup.xml"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

TEST(Cli, ScaffoldingObjectOutOfViewIsReportedAndSkipped) {
  const fs::path out = scratch("scaffolding_away");
  const Result r = run("run scaffolding --out " + out.string() + kShortScaffolding +
                       " --set guided.trials=1 --set autonomous.trials=0 --set objects.y=1.5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("outside the range camera's view"));
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["guided_trials"], 0);
  EXPECT_FALSE(s["objects_skipped"].empty());
}

TEST(Cli, ScaffoldingCaregiverForceBeyondTheSafetyLimitAbortsTheTrial) {
  const fs::path out = scratch("scaffolding_push");
  const Result r = run("run scaffolding --out " + out.string() + kShortScaffolding +
                       " --set guided.trials=1 --set autonomous.trials=0"
                       " --set caregiver.max_force=200 --set caregiver.force_gain=5000"
                       " --set caregiver.help_probability=1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["complete"], true);
  EXPECT_GE(s["trials_aborted"].get<int>(), 1);
}

}  // namespace
