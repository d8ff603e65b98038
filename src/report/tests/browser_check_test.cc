// The browser check against pages made to fail: each kind of breakage a reader would see (a
// JavaScript error, an empty chart, a chart that was never drawn, a broken image) must be found
// in real headless Chromium, and a whole page must pass. Skipped where Chromium is missing.

#include "report/testing/browser_check.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "report/report.h"

namespace ontogeny::report::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A 1x1 red PNG.
const std::vector<std::uint8_t> kRedPixelPng = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
    0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x02, 0x00, 0x00,
    0x00, 0x90, 0x77, 0x53, 0xde, 0x00, 0x00, 0x00, 0x0c, 0x49, 0x44, 0x41, 0x54, 0x78,
    0x9c, 0x63, 0xf8, 0xcf, 0xc0, 0x00, 0x00, 0x03, 0x01, 0x01, 0x00, 0xc9, 0xfe, 0x92,
    0xef, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

// Big-endian 32-bit integer at `at`.
std::uint32_t be32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// `html` with `markup` inserted just before </body>.
std::string before_body_end(std::string html, const std::string& markup) {
  return html.insert(html.rfind("</body>"), markup);
}

Report line_chart_report(const std::vector<double>& x, const std::vector<double>& y,
                         const Axis& x_axis = {.label = "t"}) {
  Report r("one line chart");
  r.add_line_chart("ours", x_axis, {.label = "v"}, {{.label = "ours", .x = x, .y = y}});
  return r;
}

class BrowserCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto chromium = find_chromium();
    if (!chromium) {
      GTEST_SKIP() << "no Chromium (chromium, chromium-browser or google-chrome on PATH, or "
                      "$ONTOGENY_CHROMIUM): scripts/setup installs Debian's chromium";
    }
    work_ = fs::temp_directory_path() /
            ("ontogeny_browser_check_test_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(work_);
    fs::create_directories(work_);
    options_ = {.chromium = *chromium, .work_dir = work_ / "browser"};
  }

  // Writes `html` as a page and checks it in the browser.
  PageCheck check(const std::string& html) {
    const fs::path page = work_ / "report.html";
    std::ofstream(page, std::ios::binary) << html;
    return check_page(page, options_);
  }

  fs::path work_;
  BrowserOptions options_;
};

// A page of every kind of figure passes, each chart shows its data, and the screenshot is a PNG
// of the page's width and height.
TEST_F(BrowserCheck, AWholePageHasNoProblemsAndEveryChartDrawsItsData) {
  Report r("every kind of figure");
  r.add_paragraph("text");
  r.begin_row();
  r.add_line_chart("line", {.label = "t"}, {.label = "v"},
                   {{.label = "ours", .x = {0, 1, 2}, .y = {1, 3, 2}},
                    {.label = "paper", .x = {0, 2}, .y = {0, 2}, .dashed = true}});
  r.add_bar_chart("bars", {.label = "toy"}, {.label = "%"}, {"a", "b"},
                  {{.label = "ours", .y = {50, 70}}});
  r.end_row();
  r.add_field_map("fields", {.label = "x"}, {.label = "y"},
                  {{.x = 0, .y = 0, .radius = 1, .label = "A"}, {.x = 3, .y = 1, .radius = 0.5}},
                  {{.x0 = 0, .y0 = 0, .x1 = 3, .y1 = 1}});
  r.add_image("a pixel", kRedPixelPng, "image/png");
  const fs::path page = work_ / "whole.html";
  r.write(page);
  const PageCheck c = check_page(page, options_);
  EXPECT_THAT(c.problems(), IsEmpty());
  ASSERT_EQ(c.charts.size(), 3u);
  EXPECT_EQ(c.charts[0].type, "line");
  EXPECT_EQ(c.charts[0].title, "line");
  EXPECT_EQ(c.charts[0].points, 5);
  EXPECT_EQ(c.charts[1].type, "bar");
  EXPECT_EQ(c.charts[1].points, 2);
  EXPECT_EQ(c.charts[2].type, "scatter");
  for (const DrawnChart& chart : c.charts) EXPECT_GE(chart.data_pixels, 50) << chart.id;
  EXPECT_GT(c.page_height_px, 900);

  const fs::path png = work_ / "whole.png";
  screenshot(page, png, c.page_height_px, options_);
  const std::string bytes = read_bytes(png);
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_EQ(be32(bytes, 16), 1200u);  // IHDR width and height
  EXPECT_EQ(be32(bytes, 20), static_cast<std::uint32_t>(c.page_height_px));
}

TEST_F(BrowserCheck, ALineChartWithNoPointsIsEmpty) {
  const PageCheck c = check(line_chart_report({}, {}).html());
  EXPECT_THAT(c.problems(), Contains(AllOf(HasSubstr("chart 'ours'"), HasSubstr("is empty"),
                                           HasSubstr("0 data points"))));
}

TEST_F(BrowserCheck, ASeriesOfOnlyNaNIsEmpty) {
  const PageCheck c = check(line_chart_report({0, 1, 2}, {kNaN, kNaN, kNaN}).html());
  EXPECT_THAT(c.problems(), Contains(HasSubstr("is empty")));
}

// The check looks at what is drawn, not at the data: points outside fixed axes draw nothing.
TEST_F(BrowserCheck, DataOutsideFixedAxesIsEmpty) {
  const PageCheck c =
      check(line_chart_report({0, 1}, {5, 6}, {.label = "t", .min = 10.0, .max = 20.0}).html());
  ASSERT_EQ(c.charts.size(), 1u);
  EXPECT_EQ(c.charts[0].points, 2);
  EXPECT_THAT(c.problems(), Contains(HasSubstr("is empty")));
}

TEST_F(BrowserCheck, AFieldMapWithNoCirclesIsEmpty) {
  Report r("no fields");
  r.add_field_map("fields", {.label = "x"}, {.label = "y"}, {});
  EXPECT_THAT(check(r.html()).problems(), Contains(HasSubstr("chart 'fields'")));
}

TEST_F(BrowserCheck, AnUncaughtExceptionIsAJavaScriptError) {
  const std::string page = before_body_end(line_chart_report({0, 1}, {0, 1}).html(),
                                           "<script>notDefinedAnywhere();</script>\n");
  EXPECT_THAT(check(page).problems(),
              Contains(AllOf(HasSubstr("JavaScript error"), HasSubstr("notDefinedAnywhere"))));
}

TEST_F(BrowserCheck, ASyntaxErrorIsAJavaScriptError) {
  const std::string page =
      before_body_end(line_chart_report({0, 1}, {0, 1}).html(), "<script>var = ;</script>\n");
  EXPECT_THAT(check(page).problems(),
              Contains(HasSubstr("JavaScript error: Uncaught SyntaxError")));
}

TEST_F(BrowserCheck, AConsoleErrorIsAJavaScriptError) {
  const std::string page = before_body_end(line_chart_report({0, 1}, {0, 1}).html(),
                                           "<script>console.error('bad', 42);</script>\n");
  EXPECT_THAT(check(page).problems(), Contains("JavaScript error: console.error: bad 42"));
}

TEST_F(BrowserCheck, ARejectedPromiseIsAJavaScriptError) {
  const std::string page =
      before_body_end(line_chart_report({0, 1}, {0, 1}).html(),
                      "<script>Promise.reject(new Error('never handled'));</script>\n");
  EXPECT_THAT(check(page).problems(), Contains(HasSubstr("never handled")));
}

// A broken Chart.js: its syntax error, the report's own note under each chart, and a canvas
// without a chart are all reported.
TEST_F(BrowserCheck, AChartJsThatDoesNotLoadBreaksEveryChart) {
  const fs::path broken = work_ / "chart.min.js";
  std::ofstream(broken) << "this is not JavaScript (";
  const char* old = std::getenv("ONTOGENY_CHARTJS");
  const std::string saved = old != nullptr ? old : "";
  ::setenv("ONTOGENY_CHARTJS", broken.c_str(), 1);
  const std::string page = line_chart_report({0, 1}, {0, 1}).html();
  if (old != nullptr) {
    ::setenv("ONTOGENY_CHARTJS", saved.c_str(), 1);
  } else {
    ::unsetenv("ONTOGENY_CHARTJS");
  }
  const auto problems = check(page).problems();
  EXPECT_THAT(problems, Contains(HasSubstr("JavaScript error: Uncaught SyntaxError")));
  EXPECT_THAT(problems, Contains(HasSubstr("Chart.js did not load")));
  EXPECT_THAT(problems, Contains(HasSubstr("drew no chart on this canvas")));
}

TEST_F(BrowserCheck, AnImageThatDoesNotDecodeIsReported) {
  const std::string page =
      before_body_end(line_chart_report({0, 1}, {0, 1}).html(),
                      "<img alt=\"camera view\" src=\"data:image/png;base64,AAAA\">\n");
  EXPECT_THAT(check(page).problems(), Contains(HasSubstr("image 'camera view' did not load")));
}

}  // namespace
}  // namespace ontogeny::report::testing
