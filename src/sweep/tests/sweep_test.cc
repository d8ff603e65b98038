#include "sweep/sweep.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "core/check.h"
#include "core/stats.h"
#include "sweep/process.h"
#include "sweep/sweep_summary.h"

namespace ontogeny::sweep {
namespace {

namespace fs = std::filesystem;

TEST(Sweep, SeedsAndGridsParse) {
  EXPECT_EQ(parse_seeds("1-3,7,9-10"), (std::vector<std::int64_t>{1, 2, 3, 7, 9, 10}));
  EXPECT_EQ(parse_seeds("5"), (std::vector<std::int64_t>{5}));
  EXPECT_THROW(parse_seeds("3-1"), std::invalid_argument);
  EXPECT_THROW(parse_seeds("1,1"), std::invalid_argument);
  EXPECT_THROW(parse_seeds("a"), std::invalid_argument);
  EXPECT_THROW(parse_seeds(""), std::invalid_argument);
  const GridAxis g = parse_grid("learning.targets=uniform,hsm_tour");
  EXPECT_EQ(g.key, "learning.targets");
  EXPECT_EQ(g.values, (std::vector<std::string>{"uniform", "hsm_tour"}));
  EXPECT_THROW(parse_grid("x"), std::invalid_argument);
  EXPECT_THROW(parse_grid("x="), std::invalid_argument);
  EXPECT_THROW(parse_grid("x=1,,2"), std::invalid_argument);
}

// Conditions are the grid's product (the last axis fastest), each over every seed.
TEST(Sweep, ExpandIsTheGridsProductTimesTheSeeds) {
  SweepPlan plan{"e", {1, 2}, {{"a", {"1", "2"}}, {"b", {"x", "y", "z"}}}, {}, "out", 2};
  const auto runs = expand(plan);
  ASSERT_EQ(runs.size(), 12u);
  EXPECT_EQ(runs[0].name, "c0-seed1");
  EXPECT_EQ(runs[1].name, "c0-seed2");
  EXPECT_EQ(condition_label(runs[2]), "a=1 b=y");
  EXPECT_EQ(condition_label(runs[11]), "a=2 b=z");
  EXPECT_EQ(runs[11].folder, fs::path("out") / "runs" / "c5-seed2");
  plan.sets = {"a=3"};
  EXPECT_THROW(expand(plan), std::invalid_argument);  // a key both fixed and swept
  EXPECT_EQ(condition_label(expand({"e", {1}, {}, {}, "o", 1})[0]), "defaults");
}

// The bootstrap interval is reproducible, brackets the median, and collapses on constant data.
TEST(Sweep, BootstrapIntervalOfTheMedian) {
  const std::vector<double> v{3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0};
  const auto a = bootstrap_median_interval(v), b = bootstrap_median_interval(v);
  EXPECT_EQ(a, b);
  const double m = *core::median(v);
  EXPECT_LE(a.first, m);
  EXPECT_GE(a.second, m);
  EXPECT_GE(a.first, 1.0);
  EXPECT_LE(a.second, 9.0);
  EXPECT_EQ(bootstrap_median_interval({2.5, 2.5, 2.5}), std::make_pair(2.5, 2.5));
  EXPECT_THROW(bootstrap_median_interval({}), core::InternalError);
}

// Summaries from run folders: complete runs only, numbers only, medians and quartiles by
// core::stats (the oracle), and the CSV and report written.
TEST(Sweep, SummariesComeFromTheCompleteRunsNumbers) {
  const fs::path dir = fs::temp_directory_path() / "ontogeny-sweep-summary-test";
  fs::remove_all(dir);
  SweepPlan plan{"e", {1, 2, 3, 4}, {{"k", {"a"}}}, {}, dir, 1};
  const auto runs = expand(plan);
  const double x[] = {0.5, 0.25, 1.0, 7.0};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    fs::create_directories(runs[i].folder);
    std::ofstream(runs[i].folder / "summary.json") << nlohmann::json{
        {"complete", i != 3},
        {"x", x[i]},
        {"flag", true},
        {"list", {x[i], nullptr, "a"}},
        {"never", nullptr}}.dump();
  }
  EXPECT_TRUE(run_complete(runs[0]));
  EXPECT_FALSE(run_complete(runs[3]));
  const auto s = summarise(runs);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].runs, 4);
  EXPECT_EQ(s[0].complete, 3);
  // x and the list's one number: no booleans, strings, nulls or incomplete runs.
  ASSERT_EQ(s[0].metrics.size(), 2u);
  EXPECT_EQ(s[0].metrics[0].key, "list[1]");
  EXPECT_EQ(s[0].metrics[1].key, "x");
  for (const MetricSummary& m : s[0].metrics) {
    EXPECT_EQ(m.n, 3);
    EXPECT_DOUBLE_EQ(m.median, 0.5);
    EXPECT_DOUBLE_EQ(m.q1, *core::quantile({0.5, 0.25, 1.0}, 0.25));
  }
  write_sweep_outputs(plan, runs);
  std::ifstream csv(dir / "sweep.csv");
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  EXPECT_EQ(header, "run,condition,seed,complete,k,list[1],x");
  EXPECT_EQ(first, "c0-seed1,0,1,1,a,0.5,0.5");
  EXPECT_TRUE(fs::exists(dir / "summary.csv"));
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  fs::remove_all(dir);
}

// summary.csv puts the experiment's headline keys first, the paper's value beside each
// (experiments/headlines.h; handeye's reach success after 80 movements: paper 001's ~0.70), and
// "" beside a headline the paper gives none for and beside every other key.
TEST(Sweep, SummaryShowsThePapersValueBesideEachHeadline) {
  const fs::path dir = fs::temp_directory_path() / "ontogeny-sweep-paper-test";
  fs::remove_all(dir);
  SweepPlan plan{"handeye", {1, 2}, {}, {}, dir, 1};
  const auto runs = expand(plan);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    fs::create_directories(runs[i].folder);
    std::ofstream(runs[i].folder / "summary.json") << nlohmann::json{
        {"complete", true},
        {"arms", 2},
        {"reach_success_final", 1.0},
        {"reach_success_at_80",
         0.5 + 0.5 * static_cast<double>(i)}}.dump();
  }
  write_sweep_outputs(plan, runs);
  std::ifstream csv(dir / "summary.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0],
            "condition,label,runs,complete,key,n,median,q1,q3,ci_low,ci_high,headline,paper");
  EXPECT_EQ(lines[1], "0,defaults,2,2,reach_success_at_80,2,0.75,0.625,0.875,0.5,1,1,~0.70");
  EXPECT_EQ(lines[2], "0,defaults,2,2,reach_success_final,2,1,1,1,1,1,1,");
  EXPECT_EQ(lines[3], "0,defaults,2,2,arms,2,2,2,2,2,2,0,");
  std::ifstream report(dir / "report.html");
  const std::string html((std::istreambuf_iterator<char>(report)), {});
  EXPECT_NE(html.find("<td>~0.70</td>"), std::string::npos);
  fs::remove_all(dir);
}

// Digit runs order as numbers, so a per-stage list's rows run 1, 2, ..., 10.
TEST(Sweep, KeysOrderWithTheirNumbersAsNumbers) {
  const NaturalLess less;
  EXPECT_TRUE(less("x[2]", "x[10]"));
  EXPECT_FALSE(less("x[10]", "x[2]"));
  EXPECT_TRUE(less("x[10]", "x[10]a"));
  EXPECT_TRUE(less("a", "b"));
  EXPECT_FALSE(less("x[3]", "x[3]"));
  EXPECT_TRUE(less("stage9_b", "stage10_a"));
}

// Where a run names its arms, each `<arm>_<key>` pools into `<key>[arms]`, all arms of all runs
// in one median (oracle: core::median of the values listed); handeye's maturity, a headline
// whose null means never, ranks a null last, and a median that falls on one is "never".
TEST(Sweep, ArmsPoolIntoOneMedianAndANeverMaturityRanksLast) {
  const fs::path dir = fs::temp_directory_path() / "ontogeny-sweep-arms-test";
  fs::remove_all(dir);
  SweepPlan plan{"handeye", {1, 2}, {}, {}, dir, 1};
  const auto runs = expand(plan);
  const nlohmann::json left[] = {100, 120}, right[] = {nullptr, nullptr};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    fs::create_directories(runs[i].folder);
    std::ofstream(runs[i].folder / "summary.json") << nlohmann::json{
        {"complete", true},
        {"arm_names", {"left", "right"}},
        {"maturity_movement", nullptr},
        {"left_maturity_movement", left[i]},
        {"right_maturity_movement", right[i]},
        {"left_links_new", 70 + 2 * static_cast<int>(i)},
        {"right_links_new", 80},
        {"left_only", 1}}.dump();
  }
  const double inf = std::numeric_limits<double>::infinity();
  const auto s = summarise(runs, "handeye");
  ASSERT_EQ(s.size(), 1u);
  std::map<std::string, MetricSummary> by;
  for (const MetricSummary& m : s[0].metrics) by[m.key] = m;
  EXPECT_EQ(by.count("only[arms]"), 0u);  // not every arm has it
  ASSERT_EQ(by.count("links_new[arms]"), 1u);
  EXPECT_EQ(by["links_new[arms]"].n, 4);
  EXPECT_DOUBLE_EQ(by["links_new[arms]"].median, *core::median({70, 80, 72, 80}));
  EXPECT_EQ(by["maturity_movement[arms]"].n, 4);
  EXPECT_EQ(by["maturity_movement[arms]"].median, *core::median({100, inf, 120, inf}));
  EXPECT_DOUBLE_EQ(by["maturity_movement[arms]"].q1, *core::quantile({100, 120, inf, inf}, 0.25));
  EXPECT_EQ(by["maturity_movement"].median, inf);  // the runs' own: null in both
  write_sweep_outputs(plan, runs);
  std::ifstream runs_csv(dir / "sweep.csv");
  std::string header, first;
  std::getline(runs_csv, header);
  std::getline(runs_csv, first);
  // Per run: the arm that never matured reads "never" as the run's own maturity does.
  EXPECT_EQ(header,
            "run,condition,seed,complete,left_links_new,left_maturity_movement,left_only,"
            "maturity_movement,right_links_new,right_maturity_movement");
  EXPECT_EQ(first, "c0-seed1,0,1,1,70,100,1,never,80,never");
  std::ifstream csv(dir / "summary.csv");
  const std::string text((std::istreambuf_iterator<char>(csv)), {});
  EXPECT_NE(text.find("maturity_movement,2,never,never,never,never,never,1,~110-125"),
            std::string::npos);
  // The pooled arms are a headline too, beside the run's own, with the paper's value.
  EXPECT_NE(text.find("maturity_movement[arms],4,never,115,never,"), std::string::npos);
  EXPECT_NE(text.find(",1,~110-125\n0,defaults,2,2,maturity_movement[arms],"), std::string::npos);
  EXPECT_NE(text.find("links_new[arms],4,76,71.5,80,70,80,1,77"), std::string::npos);
  fs::remove_all(dir);
}

// The backends' commands: both outputs read back apart, the exit status, and PATH searched as
// the shell would (the Slurm backend names a missing sbatch by this).
TEST(Sweep, CommandsReportTheirOutputAndStatus) {
  const fs::path sh = find_on_path("sh");
  ASSERT_FALSE(sh.empty());
  EXPECT_TRUE(find_on_path("ontogeny-no-such-program").empty());
  const CommandResult r = run_command(sh, {"-c", "echo out; echo err >&2; exit 3"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.out, "out\n");
  EXPECT_EQ(r.err, "err\n");
  // More than a pipe holds, stderr first: read together, neither pipe blocks the child (stdout
  // read to its end first would wait for ever on a child stuck writing stderr).
  const CommandResult big = run_command(sh, {"-c",
                                             "head -c 200000 /dev/zero | tr '\\0' b >&2; "
                                             "head -c 200000 /dev/zero | tr '\\0' a"});
  EXPECT_EQ(big.exit_code, 0);
  EXPECT_EQ(big.out, std::string(200000, 'a'));
  EXPECT_EQ(big.err, std::string(200000, 'b'));
  EXPECT_EQ(run_command(sh, {"-c", "kill -TERM $$"}).exit_code, 128 + 15);
  EXPECT_EQ(run_command("/nonexistent/program", {}).exit_code, 127);
}

}  // namespace
}  // namespace ontogeny::sweep
