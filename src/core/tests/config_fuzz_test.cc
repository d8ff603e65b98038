// The config-file parser fuzzed: every mutated file is either applied or refused with a
// ConfigError naming the file; nothing else (no other exception, no crash, no hang). In memory
// (Config::apply_text, what apply_file calls after reading the bounded file).

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/config.h"
#include "core/testing/mutation_fuzzer.h"

namespace ontogeny::core {
namespace {

ConfigSchema schema() {
  ConfigSchema s;
  s.add_int("seed", 1, 0, 1000000, "random seed")
      .add_double("robot.forearm_length", 0.25, 0.05, 1.0, "metres")
      .add_double("noise.sigma", 0.01, 0.0, 1.0, "metres")
      .add_bool("report.enabled", true, "write report.html")
      .add_string("vision.mode", "fovea", {"fovea", "periphery"}, "which sensor")
      .add_string_list("robot.locked_joints", {}, "joints held fixed");
  return s;
}

TEST(ConfigFuzz, EveryMutatedFileIsAppliedOrRefusedNamingTheFile) {
  const std::vector<std::string> seeds{
      R"({"seed": 3, "robot": {"forearm_length": 0.3, "locked_joints": ["a", "b"]}})",
      R"({"noise": {"sigma": 1e-3}, "vision": {"mode": "periphery"}, "report": {"enabled": false}})",
      R"({})"};
  const std::vector<std::string> tokens{"{",    "}",      "[",     "]",       "\"",     ":",
                                        ",",    "1e400",  "-0",    "1e-320",  "nan",    "null",
                                        "true", "\\u0000", "\xff", "{\"a\":", "[[[[", "\"seed\""};
  testing::MutationFuzzer fuzz(seeds, tokens, 20261217);
  const std::string file = "fuzzed.json";
  const long inputs = testing::fuzz_inputs(10000);
  long applied = 0, refused = 0;
  double slowest = 0.0;
  for (long i = 0; i < inputs; ++i) {
    const std::string text = fuzz.next();
    const auto start = std::chrono::steady_clock::now();
    try {
      Config config(schema());
      config.apply_text(text, file);
      ++applied;
    } catch (const ConfigError& e) {
      ++refused;
      ASSERT_NE(std::string(e.what()).find("config file '" + file + "'"), std::string::npos)
          << "input " << i << ": " << e.what();
    }
    slowest = std::max(
        slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::printf("config fuzz: %ld inputs, %ld applied, %ld refused, slowest %.1f ms\n", inputs,
              applied, refused, 1e3 * slowest);
  EXPECT_GT(refused, 0);
  EXPECT_GT(applied, 0);  // the mutations are small enough that some files stay valid
  EXPECT_LT(slowest, 5.0) << "an input took seconds: a hang in the making";
}

}  // namespace
}  // namespace ontogeny::core
