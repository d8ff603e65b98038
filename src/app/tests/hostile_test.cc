// The hostile-input suite: bad command lines, config files, object files, output folders,
// concurrent runs, signals and low memory, each run through the `ontogeny` program in a scratch
// folder of its own. Every case asserts the exit code, what the message says and the state of the
// folder afterwards; none may leave a temporary file, MUJOCO_LOG.TXT or a "Press Enter" prompt.
// (Physics failures injected into each experiment are in experiments/tests/conformance_test.cc.)

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "core/testing/run_program.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// What the run folder ({dir}/out) must look like afterwards.
enum class Folder {
  kAbsent,      // never created: refused before anything was written
  kUntouched,   // exists as the case's setup left it
  kNoSummary,   // exists, holds no summary.json (a failure that could not write results)
  kIncomplete,  // summary.json says complete: false
};

struct Case {
  std::string name;
  std::string args;  // after the program's name; {dir} is the case's folder
  int exit_code = 2;
  std::vector<std::string> says;  // each must appear in the output
  Folder after = Folder::kAbsent;
  std::function<void(const fs::path& dir)> setup = nullptr;
  std::string shell_prefix = "";  // e.g. "ulimit -v 390000; "
};

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

using Result = ontogeny::core::testing::ProgramResult;

// Runs the program in `dir` (its working directory, so a MUJOCO_LOG.TXT would land there) with
// stdin closed, so a prompt cannot wait.
Result run_in(const fs::path& dir, const std::string& prefix, const std::string& args) {
  return ontogeny::core::testing::run_shell("cd '" + dir.string() + "' && " + prefix + "exec " +
                                          ONTOGENY_BINARY + " " + args + " </dev/null 2>&1");
}

fs::path case_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() /
                     ("ontogeny_hostile_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

// The folder is clean of what a mishandled failure leaves: temporary files, MuJoCo's log.
void expect_no_debris(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << "temporary file left: " << e.path();
    EXPECT_NE(name, "MUJOCO_LOG.TXT") << "MuJoCo's log in the user's folder";
  }
}

void expect_folder(const fs::path& out, Folder after) {
  switch (after) {
    case Folder::kAbsent:
      EXPECT_FALSE(fs::exists(out)) << out;
      break;
    case Folder::kUntouched:
      EXPECT_TRUE(fs::exists(out));
      EXPECT_FALSE(fs::exists(out / "config.json"));
      break;
    case Folder::kNoSummary:
      EXPECT_FALSE(fs::exists(out / "summary.json"));
      break;
    case Folder::kIncomplete: {
      ASSERT_TRUE(fs::exists(out / "summary.json"));
      std::ifstream in(out / "summary.json");
      EXPECT_EQ(nlohmann::json::parse(in)["complete"], false);
      break;
    }
  }
}

// --- the cases -------------------------------------------------------------------------------

// An object file holding `body` (the inside of <worldbody>) for objects.extra_dir.
std::function<void(const fs::path&)> object_file(const std::string& name,
                                                 const std::string& body) {
  return [=](const fs::path& dir) {
    write(dir / "objects" / (name + ".xml"),
          "<mujoco>\n  <worldbody>\n" + body + "\n  </worldbody>\n</mujoco>\n");
  };
}
std::function<void(const fs::path&)> raw_file(const std::string& path, const std::string& text) {
  return [=](const fs::path& dir) { write(dir / path, text); };
}

const std::string kScaffoldingExtra =
    "run scaffolding --quiet --out {dir}/out --set objects.extra_dir={dir}/objects";
const std::string kHandeye = "run handeye --quiet --out {dir}/out ";

std::vector<Case> command_line_cases() {
  return {
      {"NoCommand", "", 2, {"A subcommand is required"}},
      {"UnknownCommand", "frobnicate", 2, {"unknown command 'frobnicate'; commands: run, sweep, view, list"}},
      {"RunWithoutExperiment", "run", 2, {"experiment is required"}},
      {"UnknownExperiment", "run handeyes --out {dir}/out", 2,
       {"unknown experiment 'handeyes'; experiments: handeye"}},
      {"UnknownFlag", kHandeye + "--bogus", 2, {"--bogus"}},
      {"NegativeSeed", kHandeye + "--seed -1", 2, {"config key 'seed'", "out of range"}},
      {"OverlongSeed", kHandeye + "--seed 99999999999999999999999", 2,
       {"config key 'seed': '99999999999999999999999' is too large"}},
      {"WordySeed", kHandeye + "--seed abc", 2, {"config key 'seed': expected an integer"}},
      {"SetWithoutValue", kHandeye + "--set seed", 2, {"--set expects key=value, got 'seed'"}},
      {"SetWithoutKey", kHandeye + "--set =3", 2, {"--set expects key=value"}},
      {"SetEmptyInteger", kHandeye + "--set seed=", 2, {"config key 'seed': expected an integer"}},
  };
}

std::vector<Case> key_cases() {
  return {
      {"UnknownKeyIsSpelledOut", kHandeye + "--set robot.forarm_length=0.3", 2,
       {"unknown config key 'robot.forarm_length' (did you mean 'robot.forearm_length'?)"}},
      {"UnknownKeyPasHead", "run pas-head --out {dir}/out --set smp.epoch=10", 2,
       {"unknown config key 'smp.epoch' (did you mean 'smp.epochs'?)"}},
      {"OutOfRangePasArm", "run pas-arm --out {dir}/out --set robot.arm_link_scale=10", 2,
       {"config key 'robot.arm_link_scale': 10 is out of range"}},
      {"BadBool", "run scaffolding --out {dir}/out --set gravity.offset=maybe", 2,
       {"config key 'gravity.offset': expected true or false, got 'maybe'"}},
      {"BadChoice", kHandeye + "--set handeye.arms=three", 2, {"allowed: one of: left, right"}},
      {"NumberBeyondADouble", kHandeye + "--set robot.forearm_length=1e400", 2,
       {"'1e400' is too large to be a number"}},
      {"NotANumber", kHandeye + "--set robot.forearm_length=nan", 2, {"nan is out of range"}},
      {"Infinity", kHandeye + "--set robot.forearm_length=inf", 2, {"inf is out of range"}},
      {"DenormalIsANumber", kHandeye + "--set robot.forearm_length=1e-320", 2,
       {"config key 'robot.forearm_length': 9.99989e-321 is out of range"}},
      {"HugeValueIsQuotedShort", kHandeye + "--set handeye.arms=" + std::string(100000, 'x'), 2,
       {"allowed: one of"}},
      {"StagesOutOfOrder",
       "run saccades --out {dir}/out --set lcas.first_stage=5 --set lcas.last_stage=2", 2,
       {"the first stage (5) is after the last (2)"}},
      {"YawRangeReversed",
       "run scaffolding --out {dir}/out --set guided.yaw_min=10 --set guided.yaw_max=-10", 2,
       {"guided.yaw_min must not exceed guided.yaw_max"}},
      {"NoTrainingMug", "run scaffolding --out {dir}/out --set objects.training=", 2,
       {"objects.training: at least one training mug is needed"}},
      {"NoSuchTrainingMug", "run scaffolding --out {dir}/out --set objects.training=teapot", 2,
       {"object file", "teapot.xml", "cannot be read: no such file"}},
      {"EveryHeadJointLocked",
       "run pas-head --out {dir}/out --set robot.locked_joints=HeadYaw,HeadPitch", 2,
       {"robot.locked_joints: every head joint is locked"}},
      {"EveryArmJointLocked",
       "run pas-arm --out {dir}/out --set "
       "robot.locked_joints=RShoulderPitch,RShoulderRoll,RElbowYaw,RElbowRoll,RWristYaw",
       2, {"every arm joint is locked"}},
      {"LockedJointThatDoesNotExist", "run pas-head --out {dir}/out --set robot.locked_joints=Tail",
       2, {"Tail"}},
  };
}

std::vector<Case> config_file_cases() {
  const std::string run = kHandeye + "--config {dir}/c.json";
  std::string deep;
  for (int i = 0; i < 50000; ++i) deep += "{\"a\":";
  deep += '1';
  deep.append(50000, '}');
  return {
      {"ConfigMissing", kHandeye + "--config {dir}/none.json", 2,
       {"cannot read config file", "none.json"}},
      {"ConfigIsADirectory", kHandeye + "--config {dir}", 2,
       {"is not a regular file (a directory?)"}},
      {"ConfigEmpty", run, 2, {"c.json': not valid JSON"}, Folder::kAbsent,
       raw_file("c.json", "")},
      {"ConfigNotJson", run, 2, {"c.json': not valid JSON"}, Folder::kAbsent,
       raw_file("c.json", "robot: {forearm_length: 0.3}")},
      {"ConfigAnArray", run, 2, {"c.json': must hold a JSON object"}, Folder::kAbsent,
       raw_file("c.json", "[1, 2, 3]")},
      {"ConfigNested50000Deep", run, 2, {"c.json': nested more than 16 levels deep"},
       Folder::kAbsent, raw_file("c.json", deep)},
      {"ConfigTwoMebibytes", run, 2, {"c.json' is larger than 1048576 bytes"}, Folder::kAbsent,
       raw_file("c.json", "{\"seed\": 1" + std::string(2 << 20, ' ') + "}")},
      {"ConfigNumberBeyondADouble", run, 2, {"c.json': not valid JSON", "number overflow"},
       Folder::kAbsent, raw_file("c.json", R"({"robot": {"forearm_length": 1e400}})")},
      {"ConfigUnknownKey", run, 2, {"c.json': unknown config key 'robot.forarm_length'"},
       Folder::kAbsent, raw_file("c.json", R"({"robot": {"forarm_length": 0.3}})")},
      {"ConfigWrongType", run, 2,
       {"c.json': config key 'robot.forearm_length': expected a number"}, Folder::kAbsent,
       raw_file("c.json", R"({"robot": {"forearm_length": "long"}})")},
      {"ConfigHugeKey", run, 2, {"c.json': unknown config key 'kkkk"}, Folder::kAbsent,
       raw_file("c.json", "{\"" + std::string(200000, 'k') + "\": 1}")},
      {"ConfigBinaryGarbage", run, 2, {"c.json': not valid JSON"}, Folder::kAbsent,
       raw_file("c.json", std::string("\x00\xff\xfe{\x01\"", 7))},
  };
}

std::vector<Case> object_file_cases() {
  const auto bad = [](const std::string& name, const std::string& body,
                      std::vector<std::string> says) {
    return Case{"Object" + name, kScaffoldingExtra, 2, std::move(says), Folder::kAbsent,
                object_file("thing", body)};
  };
  const std::string ok_geom = R"(<geom name="g" type="box" size="0.03 0.03 0.03" pos="0 0 0.03"/>)";
  return {
      {"ObjectDirMissing", kScaffoldingExtra, 2, {"is not a readable directory"}},
      {"ObjectDirIsAFile", kScaffoldingExtra, 2, {"is not a readable directory"}, Folder::kAbsent,
       raw_file("objects", "not a folder")},
      {"ObjectFileEmpty", kScaffoldingExtra, 2, {"object file", "empty.xml': is empty"},
       Folder::kAbsent, raw_file("objects/empty.xml", "")},
      {"ObjectFileNotXml", kScaffoldingExtra, 2, {"junk.xml': MuJoCo rejects it"},
       Folder::kAbsent, raw_file("objects/junk.xml", "this is not XML <<<")},
      bad("UnknownAttribute", R"(<body name="thing"><geom name="g" size="0.03" colour="red"/></body>)",
          {"thing.xml': MuJoCo rejects it"}),
      bad("TwoBodies",
          R"(<body name="thing">)" + ok_geom + R"(</body><body name="other">)" +
              R"(<geom name="h" type="box" size="0.03 0.03 0.03" pos="0 0 0.03"/></body>)",
          {"must hold exactly one <body>, found 2"}),
      bad("MisnamedBody", R"(<body name="widget">)" + ok_geom + "</body>",
          {"its body is named 'widget' but must be named like the file, 'thing'"}),
      bad("WithAJoint", R"(<body name="thing"><joint name="j"/>)" + ok_geom + "</body>",
          {"it has 1 joint(s)"}),
      bad("NaNGeometry",
          R"(<body name="thing"><geom name="g" type="box" size="nan 0.03 0.03" pos="0 0 0.03"/></body>)",
          {"not finite"}),
      bad("ThousandMetres",
          R"(<body name="thing"><geom name="g" type="box" size="500 500 500" pos="0 0 500" mass="1"/></body>)",
          {"1000 m across, not a plausible object"}),
      bad("BelowItsBase",
          R"(<body name="thing"><geom name="g" type="sphere" size="0.04"/></body>)",
          {"reaches 0.04 m below its base plane"}),
      bad("Transparent",
          R"(<body name="thing"><geom name="g" type="box" size="0.03 0.03 0.03" pos="0 0 0.03" rgba="1 0 0 0"/></body>)",
          {"no geom can be seen by the camera"}),
      bad("HiddenGroup",
          R"(<body name="thing"><geom name="g" type="box" size="0.03 0.03 0.03" pos="0 0 0.03" group="4"/></body>)",
          {"no geom can be seen by the camera"}),
      bad("APlane", R"(<body name="thing"><geom name="g" type="plane" size="1 1 0.1"/></body>)",
          {"geom 'g' has a type an object cannot use"}),
      bad("Heavy",
          R"(<body name="thing"><geom name="g" type="box" size="0.03 0.03 0.03" pos="0 0 0.03" mass="1e6"/></body>)",
          {"its mass 1e+06 kg is not plausible"}),
      bad("UnnamedGeom",
          R"(<body name="thing"><geom type="box" size="0.03 0.03 0.03" pos="0 0 0.03"/></body>)",
          {"geom 0 has no name"}),
      bad("ClassThePlatformLacks",
          R"(<body name="thing" childclass="nosuch">)" + ok_geom + "</body>",
          {"MuJoCo rejects it"}),
      {"ObjectUnsupportedElement", kScaffoldingExtra, 2,
       {"<asset> is not supported in an object file"}, Folder::kAbsent,
       raw_file("objects/thing.xml", "<mujoco><asset/><worldbody><body name=\"thing\">" + ok_geom +
                                         "</body></worldbody></mujoco>")},
      {"ObjectFileTwoMebibytes", kScaffoldingExtra, 2, {"is larger than 1048576 bytes"},
       Folder::kAbsent,
       raw_file("objects/thing.xml", "<mujoco>" + std::string(2 << 20, ' ') + "</mujoco>")},
  };
}

std::vector<Case> folder_cases() {
  const auto foreign = [](const fs::path& dir) { write(dir / "out" / "memory.json", "{}"); };
  const auto a_file = [](const fs::path& dir) { write(dir / "out", "a file, not a folder"); };
  return {
      {"OutUnderProc", "run handeye --out /proc/ontogeny-no-such-place", 2,
       {"cannot create output folder '/proc/ontogeny-no-such-place'"}},
      {"OutIsAFile", kHandeye, 2, {"out'"}, Folder::kUntouched, a_file},
      {"OutHoldsAnotherRunsFile", "run pas-head --out {dir}/out", 2,
       {"holds 'memory.json', which is not a file of a pas-head run"}, Folder::kUntouched,
       foreign},
  };
}

std::vector<Case> low_memory_cases() {
  // The address space runs out during the run: one line and exit 1, never a bare segfault.
  // (With llvmpipe's rasteriser threads, 430 MB crashed inside the rasteriser; rasterising in
  // the calling thread needs less, and at 390-400 MB an allocation fails. 410 MB fails in
  // pthread_create, also one line; 420 MB runs. Near a boundary the place varies from run to
  // run, so only 390 MB is a case here.)
  const std::string short_run =
      kHandeye + "--set handeye.movements=2 --set vm.babble_movements=10 --set vm.refinements=2";
  return {
      {"AddressSpace390MB", short_run, 1, {"ontogeny: ", "ulimit -v"}, Folder::kNoSummary,
       nullptr, "ulimit -v 390000; "},
  };
}

std::vector<Case> all_cases() {
  std::vector<Case> all;
  for (auto part : {command_line_cases(), key_cases(), config_file_cases(), object_file_cases(),
                    folder_cases(), low_memory_cases()}) {
    all.insert(all.end(), part.begin(), part.end());
  }
  return all;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class Hostile : public ::testing::TestWithParam<Case> {};

TEST_P(Hostile, IsHandledWithOneClearMessage) {
  const Case& c = GetParam();
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer reserves terabytes of address space: no run starts under ulimit -v.
  if (!c.shell_prefix.empty()) GTEST_SKIP() << "address-space limits and ASan do not mix";
#endif
  const fs::path dir = case_dir(c.name);
  if (c.setup) c.setup(dir);
  const Result r = run_in(dir, c.shell_prefix, replace_all(c.args, "{dir}", dir.string()));
  EXPECT_EQ(r.exit_code, c.exit_code) << r.output;
  for (const std::string& s : c.says) EXPECT_THAT(r.output, HasSubstr(s));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("Press Enter")));
  EXPECT_LT(r.output.size(), 2000u) << "a hostile input is quoted short";
  expect_folder(dir / "out", c.after);
  expect_no_debris(dir);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Cases, Hostile, ::testing::ValuesIn(all_cases()),
                         [](const auto& param_info) { return param_info.param.name; });

// --- signals and concurrent runs -------------------------------------------------------------

pid_t start(const fs::path& dir, const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    ::chdir(dir.c_str());
    const int devnull = open("/dev/null", O_RDWR);
    dup2(devnull, STDIN_FILENO);
    dup2(devnull, STDOUT_FILENO);
    dup2(devnull, STDERR_FILENO);
    std::vector<char*> argv{const_cast<char*>(ONTOGENY_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(ONTOGENY_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

struct Stopped {
  int exit_code = -1;
  double seconds_after_signal = 0.0;
};

// Sends `signal` `delay` after the run has begun (its config.json is written: the program has
// loaded and installed its handlers, which a loaded machine can take seconds to reach), and again
// `second_after` later if set, then waits.
Stopped signal_after(pid_t pid, const fs::path& out, std::chrono::milliseconds delay, int signal,
                     std::chrono::milliseconds second_after = std::chrono::milliseconds(-1)) {
  for (int i = 0; i < 2000 && !fs::exists(out / "config.json"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(delay);
  const auto sent = std::chrono::steady_clock::now();
  kill(pid, signal);
  if (second_after.count() >= 0) {
    std::this_thread::sleep_for(second_after);
    kill(pid, signal);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  Stopped s;
  s.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);  // -N: killed
  s.seconds_after_signal =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  return s;
}

struct SignalCase {
  std::string name;
  std::vector<std::string> args;  // after "run"; --out is added
  int delay_ms;  // after the run has begun
  int signal = SIGINT;
  int second_after_ms = -1;
};

void PrintTo(const SignalCase& c, std::ostream* os) { *os << c.name; }

class StopSignal : public ::testing::TestWithParam<SignalCase> {};

// A stop is honoured within a second wherever it lands (every phase polls at least every ~0.5 s;
// the bound is loose for a busy machine, and far below the 7-20 s that MTRNN training and the
// gravity cross-validation once ignored a stop for), with exit 130 and the folder marked
// incomplete; a second Ctrl-C exits at once, leaving no temporary file.
TEST_P(StopSignal, EndsTheRunPromptlyAndLeavesAnHonestFolder) {
  const SignalCase& c = GetParam();
  const fs::path dir = case_dir("signal_" + c.name);
  std::vector<std::string> args{"run"};
  args.insert(args.end(), c.args.begin(), c.args.end());
  args.insert(args.end(), {"--quiet", "--out", (dir / "out").string()});
  const pid_t pid = start(dir, args);
  const Stopped s = signal_after(pid, dir / "out", std::chrono::milliseconds(c.delay_ms), c.signal,
                                 std::chrono::milliseconds(c.second_after_ms));
  EXPECT_EQ(s.exit_code, 130);
  EXPECT_LT(s.seconds_after_signal, 2.0);
  if (c.second_after_ms < 0) expect_folder(dir / "out", Folder::kIncomplete);
  if (fs::exists(dir / "out" / "summary.json")) expect_folder(dir / "out", Folder::kIncomplete);
  expect_no_debris(dir);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Phases, StopSignal,
    ::testing::Values(
        SignalCase{"HandeyeBabbling", {"handeye"}, 200},
        SignalCase{"HandeyeSaccadeTest", {"handeye", "--set", "vm.babble_movements=20"}, 900},
        SignalCase{"HandeyeDeveloping", {"handeye"}, 3000},
        // Long trainings, so the signal lands in them: once ignored until training ended.
        SignalCase{"PasHeadTraining", {"pas-head", "--set", "smp.epochs=100000"}, 1500},
        SignalCase{"PasArmTraining", {"pas-arm", "--set", "smp.epochs=100000"}, 2500},
        // A long evading phase, so that the stop lands in the tracking loop on a fast machine
        // too (at the default 8 s an idle machine had finished the run 2.4 s after it began).
        SignalCase{"PasHeadTracking",
                   {"pas-head", "--set", "smp.epochs=50", "--set", "trfp.epochs=50", "--set",
                    "evading.seconds=600"},
                   2500},
        SignalCase{"SaccadesBabbling", {"saccades"}, 1500},
        SignalCase{"ScaffoldingScan", {"scaffolding"}, 1500},
        SignalCase{"ScaffoldingTrial",
                   {"scaffolding", "--set", "gravity.step_deg=60", "--set", "gravity.repeats=5"},
                   2500},
        SignalCase{"Sigterm", {"handeye"}, 1000, SIGTERM},
        SignalCase{"SecondCtrlC", {"pas-arm", "--set", "smp.epochs=100000"}, 1500, SIGINT, 20}),
    [](const auto& param_info) { return param_info.param.name; });

TEST(HostileConcurrency, ARunIntoAFolderAnotherProcessHoldsIsRefusedNamingIt) {
  const fs::path dir = case_dir("held");
  fs::create_directories(dir / "out");
  // Hold the folder's lock the way a run does (flock on .ontogeny.lock, our pid inside).
  const int fd = open((dir / "out" / ".ontogeny.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string pid = std::to_string(::getpid()) + "\n";
  ASSERT_EQ(::write(fd, pid.data(), pid.size()), static_cast<ssize_t>(pid.size()));
  const Result r = run_in(dir, "", "run saccades --quiet --out " + (dir / "out").string());
  close(fd);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output,
              HasSubstr("is in use by another run (process " + std::to_string(::getpid()) + ")"));
  EXPECT_FALSE(fs::exists(dir / "out" / "config.json"));
  fs::remove_all(dir);
}

}  // namespace
