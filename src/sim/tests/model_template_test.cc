#include "sim/model_template.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

namespace ontogeny::sim {
namespace {

using ::testing::HasSubstr;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(no ModelError)";
}

TEST(ModelTemplate, ReplacesEveryPlaceholder) {
  EXPECT_EQ(render_model_template_text("a=${a} b=${b} a=${a}", {{"a", "1"}, {"b", "x y"}}, "t"),
            "a=1 b=x y a=1");
  EXPECT_EQ(render_model_template_text("no placeholders $ {x} $", {}, "t"),
            "no placeholders $ {x} $");
}

TEST(ModelTemplate, MissingValueIsNamed) {
  EXPECT_THAT(message_of([] { render_model_template_text("<a x='${forearm}'/>", {}, "t"); }),
              HasSubstr("${forearm}"));
}

TEST(ModelTemplate, UnusedValueIsNamed) {
  EXPECT_THAT(message_of([] {
                render_model_template_text("${a}", {{"a", "1"}, {"fore_arm", "2"}}, "t");
              }),
              HasSubstr("fore_arm"));
}

TEST(ModelTemplate, MalformedPlaceholderIsNamed) {
  EXPECT_THAT(message_of([] { render_model_template_text("${bad name}", {}, "t"); }),
              HasSubstr("bad name"));
  EXPECT_THAT(message_of([] { render_model_template_text("x ${open", {}, "t"); }),
              HasSubstr("unterminated"));
}

TEST(ModelTemplate, UnreadableFileIsNamed) {
  EXPECT_THAT(message_of([] { render_model_template("/nonexistent/dir/model.xml", {}); }),
              HasSubstr("/nonexistent/dir/model.xml"));
}

TEST(ModelTemplate, ReadsFiles) {
  const auto path = std::filesystem::temp_directory_path() / "ontogeny_template_test.xml";
  std::ofstream(path) << "<m v='${v}'/>";
  EXPECT_EQ(render_model_template(path, {{"v", "3"}}), "<m v='3'/>");
  std::filesystem::remove(path);
}

TEST(ModelsDir, HonoursEnvironment) {
  const char* original = std::getenv("ONTOGENY_MODELS_DIR");
  const std::string saved = original ? original : "";
  unsetenv("ONTOGENY_MODELS_DIR");
  const std::filesystem::path built_in = models_dir();
  EXPECT_TRUE(std::filesystem::exists(built_in / "handeye" / "platform.xml")) << built_in;
  setenv("ONTOGENY_MODELS_DIR", "/tmp/elsewhere", 1);
  EXPECT_EQ(models_dir(), std::filesystem::path("/tmp/elsewhere"));
  unsetenv("ONTOGENY_MODELS_DIR");
  EXPECT_EQ(models_dir(), built_in);
  if (original) setenv("ONTOGENY_MODELS_DIR", saved.c_str(), 1);
}

}  // namespace
}  // namespace ontogeny::sim
