// The object-file loader fuzzed: every mutated file either loads, and then its body compiles
// spliced into a world, or is refused with a ModelError naming the file; nothing else (no other
// exception, no crash, no hang, no MuJoCo prompt or log file).

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <mujoco/mujoco.h>

#include "core/testing/mutation_fuzzer.h"
#include "sim/mjcf_compiler.h"
#include "sim/object_file.h"

namespace ontogeny::sim {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ObjectFuzz, EveryMutatedFileLoadsOrIsRefusedNamingTheFile) {
  std::vector<std::string> seeds;
  for (const char* name : {"mug_medium", "pan", "box", "ball"}) {
    seeds.push_back(read(objects_dir() / (std::string(name) + ".xml")));
  }
  const std::vector<std::string> tokens{
      "<",         ">",        "/>",          "</body>",   "<body name=\"x\">", "<geom ",
      "size=\"",   "\"",       "nan",         "1e400",     "-1",                "1e-320",
      "type=\"plane\"", "<joint/>", "<asset/>", "<!--", "-->", "pos=\"0 0 -1\"",
      "rgba=\"0 0 0 0\"", "mass=\"0\"", "group=\"5\"", "\xff\xfe", "&amp;", "<![CDATA["};
  core::testing::MutationFuzzer fuzz(seeds, tokens, 20261217);
  const fs::path dir =
      fs::temp_directory_path() / ("ontogeny_object_fuzz_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);  // where a MUJOCO_LOG.TXT would appear
  const fs::path file = dir / "thing.xml";
  const long inputs = core::testing::fuzz_inputs(10000);
  long loaded = 0, refused = 0;
  double slowest = 0.0;
  for (long i = 0; i < inputs; ++i) {
    std::string text = fuzz.next();
    // Most seeds name their body after their own file: rename so that some inputs stay valid.
    for (const char* name : {"mug_medium", "pan", "box", "ball"}) {
      for (std::size_t at = text.find(std::string("\"") + name + "\"");
           at != std::string::npos; at = text.find(std::string("\"") + name + "\"")) {
        text.replace(at + 1, std::string(name).size(), "thing");
      }
    }
    const auto start = std::chrono::steady_clock::now();
    try {
      const ObjectModel object = parse_object_file(text, file);
      ++loaded;
      // A loaded object splices into a platform: its body compiles under a world with the
      // platform's "object" class.
      std::string error;
      mjModel* m = compile_mjcf(
          "<mujoco><default><default class=\"object\"/></default><worldbody>" + object.body_xml +
              "</worldbody></mujoco>",
          "spliced.xml", &error);
      ASSERT_NE(m, nullptr) << "input " << i << " loaded but does not splice: " << error << "\n"
                            << text;
      mj_deleteModel(m);
    } catch (const ModelError& e) {
      ++refused;
      ASSERT_NE(std::string(e.what()).find("object file '" + file.string() + "'"),
                std::string::npos)
          << "input " << i << ": " << e.what();
    } catch (const std::exception& e) {
      FAIL() << "input " << i << " threw " << e.what() << "\n" << text;
    }
    slowest = std::max(
        slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  EXPECT_FALSE(fs::exists(dir / "MUJOCO_LOG.TXT"));
  fs::current_path(cwd);
  fs::remove_all(dir);
  std::printf("object fuzz: %ld inputs, %ld loaded, %ld refused, slowest %.1f ms\n", inputs,
              loaded, refused, 1e3 * slowest);
  EXPECT_GT(refused, 0);
  EXPECT_GT(loaded, 0);
  EXPECT_LT(slowest, 5.0) << "an input took seconds: a hang in the making";
}

// Regression cases from the fuzzer: a worldbody commented out before the real one made the splice
// read an empty worldbody and throw std::out_of_range from substr (an exit 1 "error:" instead of
// a load or a refusal naming the file).
TEST(ObjectFuzzRegression, ACommentedOutWorldbodyIsNotTakenForTheRealOne) {
  const std::string body =
      R"(<body name="thing"><geom name="g" type="box" size="0.03 0.03 0.03" pos="0 0 0.03"/></body>)";
  const ObjectModel plain =
      parse_object_file("<mujoco><worldbody>" + body + "</worldbody></mujoco>", "thing.xml");
  const ObjectModel commented = parse_object_file(
      "<mujoco><!-- <worldbody></worldbody> --><worldbody>" + body + "</worldbody></mujoco>",
      "thing.xml");
  EXPECT_EQ(commented.body_xml, plain.body_xml);
  // A comment opened inside the worldbody and closed after it hides nothing MuJoCo reads.
  EXPECT_NO_THROW(parse_object_file("<mujoco><worldbody><!-- a note -->" + body +
                                        "<!-- </body> --></worldbody></mujoco>",
                                    "thing.xml"));
}

}  // namespace
}  // namespace ontogeny::sim
