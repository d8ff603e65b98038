#include "core/keys.h"

#include <gtest/gtest.h>

#include "core/check.h"

namespace ontogeny::core {
namespace {

struct Settings {
  double length = 0.25;
  int count = 7;
  std::int64_t seed = 3;
  bool on = true;
  std::string mode = "b";
  std::vector<std::string> objects{"mug", "jug"};
  void bind(Keys& k) {
    k.number("robot.length", length, 0.1, 0.6, "m")
        .integer("run.count", count, 1, 10, "movements")
        .integer("run.seed", seed, 0, 100, "seed")
        .flag("run.on", on, "switch")
        .choice("run.mode", mode, {"a", "b"}, "mode")
        .names("world.objects", objects, "objects");
  }
};

TEST(Keys, DeclaringTakesEachDefaultFromTheStruct) {
  const ConfigSchema schema = declare_keys<Settings>();
  ASSERT_EQ(schema.keys().size(), 6u);
  EXPECT_EQ(std::get<double>(schema.find("robot.length")->default_value), 0.25);
  EXPECT_EQ(std::get<std::int64_t>(schema.find("run.count")->default_value), 7);
  EXPECT_EQ(*schema.find("run.count")->max, 10.0);
  EXPECT_EQ(std::get<std::string>(schema.find("run.mode")->default_value), "b");
  EXPECT_EQ(schema.find("run.mode")->choices, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(std::get<std::vector<std::string>>(schema.find("world.objects")->default_value),
            (std::vector<std::string>{"mug", "jug"}));
}

TEST(Keys, ReadingGivesTheConfigsValuesAndReadsEveryKey) {
  const ConfigSchema schema = declare_keys<Settings>();
  const Config config = Config::resolve(
      schema, std::nullopt, {"robot.length=0.5", "run.count=2", "run.on=false", "run.mode=a"});
  EXPECT_EQ(config.unread_keys().size(), 6u);
  const Settings s = read_keys<Settings>(config);
  EXPECT_EQ(s.length, 0.5);
  EXPECT_EQ(s.count, 2);
  EXPECT_EQ(s.seed, 3);
  EXPECT_FALSE(s.on);
  EXPECT_EQ(s.mode, "a");
  EXPECT_TRUE(config.unread_keys().empty());
}

TEST(Keys, DefaultsReadBackUnchanged) {
  const ConfigSchema schema = declare_keys<Settings>();
  const Settings s = read_keys<Settings>(Config(schema));
  const Settings d;
  EXPECT_EQ(s.length, d.length);
  EXPECT_EQ(s.count, d.count);
  EXPECT_EQ(s.objects, d.objects);
}

TEST(Config, UnreadKeysNamesTheKeysNoGetterRead) {
  ConfigSchema schema;
  schema.add_int("a", 1, 0, 2, "").add_int("b", 1, 0, 2, "").add_bool("c", true, "");
  const Config config(schema);
  config.get_int("b");
  EXPECT_EQ(config.unread_keys(), (std::vector<std::string>{"a", "c"}));
}

struct Checked {
  double radius = 1.0;
  std::string validate() const { return radius > 0 ? "" : "radius must be positive"; }
};

TEST(Keys, RequireValidTurnsAProblemIntoAConfigErrorWithThePrefix) {
  EXPECT_NO_THROW(require_valid(Checked{}));
  try {
    require_valid(Checked{-1.0}, "maps.");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "maps.radius must be positive");
  }
}

TEST(Check, AFailedCheckIsAnInternalErrorNamingTheConditionAndTheMessage) {
  try {
    const int got = 3;
    ONTOGENY_CHECK(got == 2, "expected {}, got {}", 2, got);
    FAIL() << "expected an InternalError";
  } catch (const InternalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("got == 2"), std::string::npos) << what;
    EXPECT_NE(what.find("expected 2, got 3"), std::string::npos) << what;
    EXPECT_NE(what.find("keys_test.cc"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(ONTOGENY_CHECK(true));
}

}  // namespace
}  // namespace ontogeny::core
