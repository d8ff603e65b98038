#include "core/config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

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
      .add_string_list("robot.locked_joints", {}, "joints held fixed")
      .add_double("noise.sigma", 0.01, 0.0, 1.0, "metres");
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
              HasSubstr(": not valid JSON"));
  std::filesystem::remove(path);
  EXPECT_THAT(error_of([&] { Config::resolve(schema(), path, {}); }),
              HasSubstr("cannot read config file"));
}

// A scratch file holding `text`, removed when the test ends.
struct ScratchFile {
  std::filesystem::path path;
  explicit ScratchFile(const std::string& text)
      : path(std::filesystem::temp_directory_path() /
             ("ontogeny_config_test_" + std::to_string(::getpid()) + ".json")) {
    std::ofstream(path) << text;
  }
  ~ScratchFile() { std::filesystem::remove(path); }
};

TEST(Config, NumbersAtTheEdgesOfADouble) {
  // A denormal is a number (in range here), a value beyond a double's range says so, and an
  // integer with too many digits is never saturated into a different value.
  const Config c = Config::resolve(schema(), std::nullopt, {"noise.sigma=1e-320"});
  EXPECT_GT(c.get_double("noise.sigma"), 0.0);
  EXPECT_LT(c.get_double("noise.sigma"), 1e-300);
  EXPECT_THAT(error_of([] { Config::resolve(schema(), std::nullopt, {"noise.sigma=1e400"}); }),
              HasSubstr("config key 'noise.sigma': '1e400' is too large to be a number"));
  EXPECT_THAT(error_of([] { Config::resolve(schema(), std::nullopt, {"noise.sigma=nan"}); }),
              HasSubstr("nan is out of range"));
  EXPECT_THAT(error_of([] { Config::resolve(schema(), std::nullopt, {"seed=99999999999999999999"}); }),
              HasSubstr("config key 'seed': '99999999999999999999' is too large"));
  EXPECT_THAT(error_of([] { Config::resolve(schema(), std::nullopt, {"seed= 5x"}); }),
              HasSubstr("got '5x'"));
}

TEST(Config, HostileFilesAreRefusedNamingTheFile) {
  {
    // 50,000 levels deep: refused at the depth limit, fast, without recursion on the stack.
    ScratchFile deep(std::string(50000, '[') + std::string(50000, ']'));
    EXPECT_THAT(error_of([&] { Config::resolve(schema(), deep.path, {}); }),
                HasSubstr("nested more than 16 levels deep"));
    ScratchFile deep_objects([] {
      std::string t;
      for (int i = 0; i < 50000; ++i) t += "{\"a\":";
      return t + "1" + std::string(50000, '}');
    }());
    const std::string e = error_of([&] { Config::resolve(schema(), deep_objects.path, {}); });
    EXPECT_THAT(e, HasSubstr("config file '" + deep_objects.path.string() + "'"));
    EXPECT_THAT(e, HasSubstr("nested more than 16 levels deep"));
  }
  {
    ScratchFile huge("{\"seed\": 1" + std::string(2 << 20, ' ') + "}");
    EXPECT_THAT(error_of([&] { Config::resolve(schema(), huge.path, {}); }),
                HasSubstr("is larger than 1048576 bytes"));
  }
  {
    ScratchFile overflow("{\"noise\": {\"sigma\": 1e400}}");
    const std::string e = error_of([&] { Config::resolve(schema(), overflow.path, {}); });
    EXPECT_THAT(e, HasSubstr("config file '" + overflow.path.string() + "': not valid JSON"));
    EXPECT_THAT(e, HasSubstr("number overflow"));
  }
  {
    ScratchFile long_key("{\"" + std::string(100000, 'k') + "\": 1}");
    const std::string e = error_of([&] { Config::resolve(schema(), long_key.path, {}); });
    EXPECT_THAT(e, HasSubstr("unknown config key 'kkkk"));
    EXPECT_LT(e.size(), 400u) << "a hostile key is quoted short";
  }
  EXPECT_THAT(error_of([] {
                Config::resolve(schema(), std::filesystem::temp_directory_path(), {});
              }),
              HasSubstr("is not a regular file (a directory?)"));
  {
    ScratchFile empty("");
    EXPECT_THAT(error_of([&] { Config::resolve(schema(), empty.path, {}); }),
                HasSubstr("not valid JSON"));
    ScratchFile array("[1, 2]");
    EXPECT_THAT(error_of([&] { Config::resolve(schema(), array.path, {}); }),
                HasSubstr("must hold a JSON object"));
  }
}

}  // namespace
}  // namespace ontogeny::core
