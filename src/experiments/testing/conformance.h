#pragma once
// Conformance kit for experiments: the checks every experiment must pass, in one line.
//
//   ONTOGENY_EXPERIMENT_CONFORMANCE(Handeye, "handeye", {"handeye.movements=4", ...});
//
// defines the GoogleTest cases Handeye.{SameSeedSameSummaryAndEveryKeyRead,
// StopMidRunLeavesAWholeIncompleteFolder, PhysicsFailureMidRunWritesWhatWasMeasured,
// BadInputIsRefusedBeforeAnythingIsWritten}. The settings given are the experiment's shortest
// ones: each case runs the experiment in-process a few times with them.
//  - the same seed and config (the second run from the first's config.json alone) give the same
//    summary.json, wall-clock fields aside, and the run reads every key it declares;
//  - a stop request, and an injected body::PhysicsError, half-way through the run's stop checks
//    leave a whole folder (JSON parses, CSV rows as wide as their header, the report a closed
//    page, no temporary file, summary.json written last) marked complete: false, exit codes 130
//    and 3, the report saying so at its top;
//  - an unknown key, and for every declared key a value out of range, a bad flag or a choice not
//    offered, are refused with exit code 2 and a message naming the key, before anything is
//    written.

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/registry.h"
#include "experiments/runner.h"

namespace ontogeny::experiments::testing {

using Settings = std::vector<std::string>;

namespace detail {

// A folder of this process's own: CTest runs each test in its own process, two at a time, and
// two tests of one experiment both make a "count" run.
inline std::filesystem::path fresh_folder(const std::string& experiment, const std::string& test) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("ontogeny-conformance-" + experiment + "-" + test + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The summary less its wall-clock fields: real_time_factor and every key ending in wall_seconds.
inline nlohmann::json summary_without_wall_clock(const std::filesystem::path& folder) {
  nlohmann::json j = nlohmann::json::parse(read_file(folder / "summary.json"));
  nlohmann::json out;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const bool wall = k == "real_time_factor" ||
                      (k.size() >= 12 && k.compare(k.size() - 12, 12, "wall_seconds") == 0);
    if (!wall) out[k] = it.value();
  }
  return out;
}

// A run with `sets` into `out`; `stop` decides when it stops or fails.
inline RunOutcome run(const std::string& experiment, const Settings& sets,
                      const std::filesystem::path& out, const StopRequest& stop) {
  RunRequest request;
  request.experiment = experiment;
  request.out = out;
  request.sets = sets;
  return run_command(request, stop);
}

// Every file is whole: JSON parses, each CSV row has the header's width, the report is a closed
// page, no temporary file is left, and summary.json was written last.
inline void expect_whole_folder(const std::filesystem::path& folder) {
  ASSERT_TRUE(std::filesystem::exists(folder / "summary.json")) << folder;
  ASSERT_TRUE(std::filesystem::exists(folder / "report.html")) << folder;
  const auto summary_time = std::filesystem::last_write_time(folder / "summary.json");
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    const std::string ext = entry.path().extension().string();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << "temporary file left: " << name;
    EXPECT_LE(entry.last_write_time(), summary_time) << name << " written after summary.json";
    const std::string text = read_file(entry.path());
    if (ext == ".json") {
      EXPECT_TRUE(nlohmann::json::accept(text)) << name << " is not whole JSON";
    } else if (ext == ".csv") {
      std::stringstream lines(text);
      std::string line;
      ASSERT_TRUE(std::getline(lines, line)) << name << " has no header";
      const auto width = std::count(line.begin(), line.end(), ',');
      while (std::getline(lines, line)) {
        EXPECT_EQ(std::count(line.begin(), line.end(), ','), width) << name << ": " << line;
      }
    } else if (ext == ".html") {
      EXPECT_NE(text.find("</html>"), std::string::npos) << name << " is not a whole page";
    }
  }
}

inline std::int64_t checks_of_a_whole_run(const std::string& experiment, const Settings& sets) {
  const std::atomic<bool> never{false};
  const StopRequest stop(never);
  const auto out = fresh_folder(experiment, "count");
  const RunOutcome outcome = run(experiment, sets, out, stop);
  std::filesystem::remove_all(out);
  EXPECT_EQ(outcome.exit_code, kExitComplete) << outcome.message;
  return stop.checks();
}

inline void same_seed_same_summary_and_every_key_read(const std::string& name,
                                                      const Settings& sets) {
  const std::unique_ptr<Experiment> experiment = find_experiment(name);
  ASSERT_TRUE(experiment) << name;
  const core::Config config = core::Config::resolve(experiment->schema(), std::nullopt, sets);
  experiment->validate(config);
  const std::atomic<bool> never{false};
  const auto first = fresh_folder(name, "first");
  const core::RunFolder folder = core::RunFolder::open(first);
  folder.write_json("config.json", config.to_json());
  const RunOutcome a = run_in_folder(*experiment, config, folder, StopRequest(never), false);
  ASSERT_EQ(a.exit_code, kExitComplete) << a.message;
  EXPECT_EQ(config.unread_keys(), std::vector<std::string>{})
      << "declared keys that the run never read: they change nothing";

  // The second run repeats the first from its config.json alone.
  const auto second = fresh_folder(name, "second");
  RunRequest again;
  again.experiment = name;
  again.out = second;
  again.config_file = first / "config.json";
  const RunOutcome b = run_command(again, StopRequest(never));
  ASSERT_EQ(b.exit_code, kExitComplete) << b.message;
  EXPECT_EQ(summary_without_wall_clock(first), summary_without_wall_clock(second));
  expect_whole_folder(first);
  std::filesystem::remove_all(first);
  std::filesystem::remove_all(second);
}

inline void interrupted_mid_run(const std::string& name, const Settings& sets, bool fail) {
  const std::int64_t checks = checks_of_a_whole_run(name, sets);
  ASSERT_GE(checks, 2) << "the protocol never checks for a stop request";
  const std::atomic<bool> never{false};
  const StopRequest stop(never, checks / 2, fail);
  const auto out = fresh_folder(name, fail ? "fail" : "stop");
  const RunOutcome outcome = run(name, sets, out, stop);
  EXPECT_EQ(outcome.exit_code, fail ? kExitSimulationFailed : kExitStopped) << outcome.message;
  EXPECT_FALSE(outcome.complete);
  expect_whole_folder(out);
  const nlohmann::json summary = summary_without_wall_clock(out);
  EXPECT_EQ(summary.at("complete"), false);
  EXPECT_EQ(summary.at("experiment"), name);
  if (fail) {
    EXPECT_TRUE(summary.contains("error"));
  }
  EXPECT_NE(read_file(out / "report.html").find("class=\"notice\""), std::string::npos)
      << "the report does not say at its top that the run is incomplete";
  std::filesystem::remove_all(out);
}

inline void bad_input_refused(const std::string& name, const Settings& sets) {
  const std::unique_ptr<Experiment> experiment = find_experiment(name);
  ASSERT_TRUE(experiment) << name;
  const std::atomic<bool> never{false};
  std::vector<Settings> bad{{"no.such.key=1"}};
  const core::ConfigSchema schema = experiment->schema();
  for (const core::KeySpec& k : schema.keys()) {
    if (k.max) bad.push_back({fmt::format("{}={}", k.key, *k.max + 1.0)});
    if (k.type == core::ValueType::kBool) bad.push_back({k.key + "=maybe"});
    if (!k.choices.empty()) bad.push_back({k.key + "=not-a-choice"});
  }
  for (Settings b : bad) {
    Settings all = sets;
    all.insert(all.end(), b.begin(), b.end());
    const auto out = fresh_folder(name, "bad");
    const RunOutcome outcome = run(name, all, out, StopRequest(never));
    EXPECT_EQ(outcome.exit_code, kExitBadInput) << b.front();
    EXPECT_NE(outcome.message.find(b.front().substr(0, b.front().find('='))), std::string::npos)
        << "the message does not name the key: " << outcome.message;
    EXPECT_FALSE(std::filesystem::exists(out)) << "written despite bad input: " << b.front();
  }
}

}  // namespace detail

// The four cases, for experiment `name` run with `sets` (its shortest settings).
#define ONTOGENY_EXPERIMENT_CONFORMANCE(Suite, name, ...)                                    \
  TEST(Suite, SameSeedSameSummaryAndEveryKeyRead) {                                          \
    ::ontogeny::experiments::testing::detail::same_seed_same_summary_and_every_key_read(     \
        name, __VA_ARGS__);                                                                  \
  }                                                                                          \
  TEST(Suite, StopMidRunLeavesAWholeIncompleteFolder) {                                      \
    ::ontogeny::experiments::testing::detail::interrupted_mid_run(name, __VA_ARGS__, false); \
  }                                                                                          \
  TEST(Suite, PhysicsFailureMidRunWritesWhatWasMeasured) {                                   \
    ::ontogeny::experiments::testing::detail::interrupted_mid_run(name, __VA_ARGS__, true);  \
  }                                                                                          \
  TEST(Suite, BadInputIsRefusedBeforeAnythingIsWritten) {                                    \
    ::ontogeny::experiments::testing::detail::bad_input_refused(name, __VA_ARGS__);          \
  }

}  // namespace ontogeny::experiments::testing
