#include "core/config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

namespace ontogeny::core {
namespace {

using ::testing::HasSubstr;

ConfigSchema schema() {
  ConfigSchema s;
  s.add_int("seed", 1, 0, 1000000, "random seed")
      .add_double("robot.forearm_length", 0.25, 0.05, 1.0, "metres")
      .add_bool("report.enabled", true, "write report.html")
      .add_string("vision.mode", "fovea", {"fovea", "periphery"}, "which sensor")
      .add_string_list("robot.locked_joints", {}, "joints held fixed");
  return s;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultsThenOverrides) {
  const Config c = Config::resolve(
      schema(), std::nullopt,
      {"robot.forearm_length=0.3", "seed=5", "report.enabled=false", "robot.locked_joints=a, b"});
  EXPECT_EQ(c.get_double("robot.forearm_length"), 0.3);
  EXPECT_EQ(c.get_int("seed"), 5);
  EXPECT_FALSE(c.get_bool("report.enabled"));
  EXPECT_EQ(c.get_string("vision.mode"), "fovea");
  EXPECT_EQ(c.get_string_list("robot.locked_joints"), (std::vector<std::string>{"a", "b"}));
}

TEST(Config, ErrorsNameTheKeyAndWhatIsAllowed) {
  EXPECT_THAT(error_of([] { Config::resolve(schema(), std::nullopt, {"robot.forarm_length=1"}); }),
              HasSubstr("unknown config key 'robot.forarm_length' (did you mean "
                        "'robot.forearm_length'?)"));
  EXPECT_THAT(
      error_of([] { Config::resolve(schema(), std::nullopt, {"robot.forearm_length=abc"}); }),
      HasSubstr("config key 'robot.forearm_length': expected a number in [0.05, 1], got 'abc'"));
  EXPECT_THAT(error_of([] { Config::resolve(schema(), std::nullopt, {"robot.forearm_length=5"}); }),
              HasSubstr("5 is out of range; allowed: a number in [0.05, 1]"));
  EXPECT_THAT(error_of([] { Config::resolve(schema(), std::nullopt, {"seed=1.5"}); }),
              HasSubstr("expected an integer"));
  EXPECT_THAT(error_of([] { Config::resolve(schema(), std::nullopt, {"vision.mode=both"}); }),
              HasSubstr("allowed: one of: fovea, periphery"));
  EXPECT_THAT(error_of([] { Config::resolve(schema(), std::nullopt, {"seed"}); }),
              HasSubstr("--set expects key=value"));
  EXPECT_THAT(
      error_of([] { Config::resolve(schema(), std::nullopt, {"robot.forearm_length=nan"}); }),
      HasSubstr("out of range"));
}

TEST(Config, NestedJsonRoundTrips) {
  // Property: writing config.json and reading it back reproduces the same configuration.
  const Config c = Config::resolve(schema(), std::nullopt,
                                   {"robot.forearm_length=0.31", "vision.mode=periphery"});
  const nlohmann::json j = c.to_json();
  EXPECT_EQ(j["robot"]["forearm_length"], 0.31);
  const auto path = std::filesystem::temp_directory_path() / "ontogeny_config_test.json";
  { std::ofstream(path) << j.dump(); }
  const Config back = Config::resolve(schema(), path, {});
  EXPECT_EQ(back.to_json(), j);
  std::filesystem::remove(path);
}

TEST(Config, FileErrorsNameTheFile) {
  const auto path = std::filesystem::temp_directory_path() / "ontogeny_bad_config.json";
  { std::ofstream(path) << "{\"robot\": {\"forearm_length\": \"long\"}}"; }
  EXPECT_THAT(error_of([&] { Config::resolve(schema(), path, {}); }),
              HasSubstr("config key 'robot.forearm_length': expected a number"));
  { std::ofstream(path) << "{not json"; }
  EXPECT_THAT(error_of([&] { Config::resolve(schema(), path, {}); }),
              HasSubstr("is not valid JSON"));
  std::filesystem::remove(path);
  EXPECT_THAT(error_of([&] { Config::resolve(schema(), path, {}); }),
              HasSubstr("cannot read config file"));
}

}  // namespace
}  // namespace ontogeny::core
