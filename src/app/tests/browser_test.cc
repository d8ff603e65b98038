// Every experiment's report.html, and a sweep's, opened in headless Chromium (CTest label
// `browser`): a short run of each (seconds, not the protocol's minutes) must give a page with no
// JavaScript error, no undrawn or empty chart and no broken image. A screenshot of each page is
// saved under build/browser-screenshots/. Skipped where Chromium is missing.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "report/testing/browser_check.h"
#include "core/testing/run_program.h"

namespace {

namespace fs = std::filesystem;
namespace browser = ontogeny::report::testing;
using ::testing::IsEmpty;

// Each experiment's short run: every phase and figure of its report, in seconds (the conformance
// kit's settings, src/experiments/tests/conformance_test.cc, or a little more where a figure
// needs more than one point).
const std::map<std::string, std::string> kShortRuns = {
    {"handeye",
     "--set handeye.arms=left --set handeye.movements=4 --set handeye.test_every=2"
     " --set handeye.test_positions=2 --set vm.babble_movements=30 --set vm.refinements=5"},
    {"pas-head",
     "--set exploration.steps=2 --set smp.epochs=10 --set trfp.trajectories=1"
     " --set trfp.epochs=10 --set tracking.seconds=2 --set evading.seconds=1"},
    {"pas-arm",
     "--set exploration.steps=2 --set smp.epochs=10 --set reaching.trials=1"
     " --set reaching.wide_trials=1 --set reaching.trial_seconds=1"},
    {"saccades",
     "--set lcas.first_stage=9 --set lcas.last_stage=10 --set lcas.max_fixations=6"
     " --set lcas.window=2 --set saccades.progress_window=2 --set test.stage_targets=2"
     " --set test.final_targets=2"},
    {"scaffolding",
     "--set gravity.step_deg=60 --set gravity.repeats=1 --set guided.trials=1"
     " --set autonomous.trials=1 --set objects.training=mug_medium"
     " --set objects.novel=mug_small,ball"},
    {"grasping", "--set grasping.grasps_per_toy=1 --set grasp.max_seconds=1"},
    {"reaching",
     "--set lcas.first_stage=5 --set lcas.last_stage=6 --set study.max_hand_regard_s=8"
     " --set reaching.requests_per_toy=1 --set reach.max_steps=10"},
    {"infant",
     "--set study.first_stage=9 --set study.last_stage=10 --set study.hand_regard_s=6"
     " --set study.object_s=4 --set study.trials_per_object=1 --set reach.max_steps=10"},
};

std::vector<std::string> short_run_names() {
  std::vector<std::string> names;
  for (const auto& [name, settings] : kShortRuns) names.push_back(name);
  return names;
}

ontogeny::core::testing::ProgramResult ontogeny_program(const std::string& args) {
  return ontogeny::core::testing::run_shell(std::string(ONTOGENY_BINARY) + " " + args + " 2>&1");
}

// Per-process folders, so two test runs on one machine never share files.
fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() /
                     ("ontogeny_browser_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}

// The experiments `ontogeny list` names: its lines that do not start with a space, up to ':'.
std::vector<std::string> listed_experiments() {
  const auto r = ontogeny_program("list");
  std::vector<std::string> names;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) {
    // "name: description"; a heading of keys shared by every experiment has a space in it.
    const std::size_t colon = line.find(':');
    if (line.empty() || line[0] == ' ' || colon == std::string::npos) continue;
    const std::string name = line.substr(0, colon);
    if (name.find(' ') == std::string::npos) names.push_back(name);
  }
  return names;
}

// Checks `page` in the browser and saves its screenshot as browser-screenshots/<name>.png;
// returns what the browser saw.
browser::PageCheck check_and_screenshot(const fs::path& page, const std::string& name) {
  const browser::BrowserOptions options{.chromium = *browser::find_chromium(),
                                        .work_dir = scratch(name + "_browser")};
  const browser::PageCheck check = browser::check_page(page, options);
  const fs::path png = fs::path(ONTOGENY_BROWSER_SCREENSHOTS) / (name + ".png");
  browser::screenshot(page, png, check.page_height_px, options);
  std::printf("%s: %zu charts; screenshot %s\n", name.c_str(), check.charts.size(), png.c_str());
  return check;
}

void skip_without_chromium() {
  if (!browser::find_chromium()) {
    GTEST_SKIP() << "no Chromium (chromium, chromium-browser or google-chrome on PATH, or "
                    "$ONTOGENY_CHROMIUM): scripts/setup installs Debian's chromium";
  }
}

// A new experiment must get a short run here, so that its report is checked too.
TEST(BrowserReports, EveryListedExperimentHasAShortRun) {
  const std::vector<std::string> names = listed_experiments();
  ASSERT_FALSE(names.empty());
  for (const std::string& name : names) {
    EXPECT_TRUE(kShortRuns.contains(name))
        << name << ": add its short run to kShortRuns in " << __FILE__;
  }
}

class ExperimentReport : public ::testing::TestWithParam<std::string> {};

TEST_P(ExperimentReport, OpensInTheBrowserWithNoErrorAndEveryChartDrawn) {
  skip_without_chromium();
  if (::testing::Test::IsSkipped()) return;
  const std::string name = GetParam();
  const fs::path out = scratch(name);
  const auto run = ontogeny_program("run " + name + " --quiet --seed 1 --out " + out.string() +
                                    " " + kShortRuns.at(name));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const browser::PageCheck check = check_and_screenshot(out / "report.html", name);
  EXPECT_THAT(check.problems(), IsEmpty()) << name << "'s report, " << out / "report.html";
  EXPECT_FALSE(check.charts.empty()) << name << "'s report has no chart";
}

INSTANTIATE_TEST_SUITE_P(Every, ExperimentReport, ::testing::ValuesIn(short_run_names()),
                         [](const ::testing::TestParamInfo<std::string>& test) {
                           std::string name = test.param;
                           std::erase(name, '-');
                           return name;
                         });

// A sweep's aggregate report: two conditions of two seeds of the shortest experiment.
TEST(BrowserReports, SweepReportOpensInTheBrowserWithNoErrorAndEveryChartDrawn) {
  skip_without_chromium();
  if (::testing::Test::IsSkipped()) return;
  const fs::path out = scratch("sweep");
  const auto run = ontogeny_program(
      "sweep grasping --seeds 1-2 --grid grasping.grasps_per_toy=1,2 --set grasp.max_seconds=1"
      " --workers 2 --out " +
      out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const browser::PageCheck check = check_and_screenshot(out / "report.html", "sweep");
  EXPECT_THAT(check.problems(), IsEmpty()) << "the sweep's report, " << out / "report.html";
}

}  // namespace
