#include "report/report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/check.h"

namespace ontogeny::report {
namespace {

using ::testing::HasSubstr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kNasty = "<b>&\"'x'\"</b>";
constexpr const char* kNastyEscaped = "&lt;b&gt;&amp;&quot;&#39;x&#39;&quot;&lt;/b&gt;";

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

constexpr auto kIcase = std::regex::ECMAScript | std::regex::icase;

// Whether `text` contains `needle`; on failure it says so without printing a 200 kB page.
::testing::AssertionResult Contains(const std::string& text, const std::string& needle) {
  if (text.find(needle) != std::string::npos) return ::testing::AssertionSuccess() << "contains";
  return ::testing::AssertionFailure() << "page does not contain \"" << needle << "\"";
}

// The page without the inlined Chart.js: what this module itself writes.
std::string own_markup(const std::string& page) {
  const std::string chartjs = read_text(chartjs_path());
  const std::size_t at = page.find(chartjs.substr(0, 4096));
  if (at == std::string::npos) return page;
  return page.substr(0, at) + page.substr(at + chartjs.size());
}

// Sets an environment variable for one scope and restores the old value after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value != nullptr) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// The JSON text of chart `index`'s spec, as embedded in the page.
std::string spec_text(const std::string& page, int index) {
  const std::string open = "id=\"ontogeny-chart-" + std::to_string(index) + "-spec\"";
  std::size_t start = page.find(open);
  if (start == std::string::npos) throw std::runtime_error("no spec for chart " + open);
  start = page.find('>', start) + 1;
  return page.substr(start, page.find("</script>", start) - start);
}

// The JSON spec of chart `index`, parsed back from the page.
nlohmann::json chart_spec(const std::string& page, int index) {
  return nlohmann::json::parse(spec_text(page, index));
}

// Every test sees the build-time Chart.js path, whatever the caller's environment says.
class ReportTest : public ::testing::Test {
 protected:
  ScopedEnv env_{"ONTOGENY_CHARTJS", nullptr};
};

TEST_F(ReportTest, EscapesTitlesHeadingsParagraphsAndTableCells) {
  Report report(kNasty);
  report.add_heading(kNasty);
  report.add_paragraph(kNasty);
  report.add_notice(kNasty);
  report.add_table({kNasty, "b"}, {{"1", kNasty}, {kNasty}}, kNasty);
  report.add_line_chart(kNasty, {kNasty, {}, {}}, {}, {{kNasty, {0.0}, {1.0}}}, kNasty);
  const std::string page = report.html();

  EXPECT_FALSE(Contains(page, kNasty));
  EXPECT_TRUE(Contains(page, "<title>" + std::string(kNastyEscaped) + "</title>"));
  EXPECT_TRUE(Contains(page, "<h1>" + std::string(kNastyEscaped) + "</h1>"));
  EXPECT_TRUE(Contains(page, "<h2>" + std::string(kNastyEscaped) + "</h2>"));
  EXPECT_TRUE(Contains(page, "<p>" + std::string(kNastyEscaped) + "</p>"));
  EXPECT_TRUE(
      Contains(page, "<p class=\"notice\" role=\"alert\">" + std::string(kNastyEscaped) + "</p>"));
  EXPECT_TRUE(Contains(page, "<th>" + std::string(kNastyEscaped) + "</th>"));
  EXPECT_TRUE(Contains(page, "<td>" + std::string(kNastyEscaped) + "</td>"));
  EXPECT_TRUE(Contains(page, "<caption>" + std::string(kNastyEscaped) + "</caption>"));
  EXPECT_TRUE(Contains(page, "<h3>" + std::string(kNastyEscaped) + "</h3>"));
  EXPECT_TRUE(Contains(page, "<figcaption>" + std::string(kNastyEscaped) + "</figcaption>"));
  // Labels drawn on the canvas travel as JSON and come back unchanged.
  const nlohmann::json spec = chart_spec(page, 0);
  EXPECT_EQ(spec["x"]["label"], kNasty);
  EXPECT_EQ(spec["series"][0]["label"], kNasty);
}

TEST_F(ReportTest, LabelsCannotCloseTheScriptThatCarriesThem) {
  const std::string attack = "</script><script>alert(1)</script><!--";
  Report report("t");
  report.add_field_map("f", {attack, {}, {}}, {}, {{0.0, 0.0, 1.0, attack, "", ""}});
  report.add_bar_chart("b", {}, {}, {attack}, {{attack, {}, {1.0}}});
  const std::string page = report.html();
  EXPECT_FALSE(Contains(page, "alert(1)</script>"));
  EXPECT_FALSE(Contains(page, "<!--"));
  EXPECT_EQ(chart_spec(page, 0)["circles"][0]["label"], attack);
  EXPECT_EQ(chart_spec(page, 1)["categories"][0], attack);
}

TEST_F(ReportTest, InlinesChartJsAndReferencesNothingOnline) {
  Report report("offline");
  report.add_line_chart("c", {}, {}, {{"s", {0.0, 1.0}, {1.0, 2.0}}});
  report.add_image("i", {1, 2, 3}, "image/png");
  const std::string page = report.html();

  const std::string chartjs = read_text(chartjs_path());
  ASSERT_GT(chartjs.size(), 10000u) << chartjs_path();
  ASSERT_TRUE(Contains(page, chartjs.substr(0, 4096))) << "Chart.js is not inlined";
  EXPECT_TRUE(Contains(page, "Chart.js v"));
  EXPECT_TRUE(Contains(page, chartjs.substr(chartjs.size() / 2, 200)));
  // No element loads anything by URL: scripts are inline, images are data: URIs, no <link>.
  EXPECT_FALSE(std::regex_search(page, std::regex(R"(<script[^>]*\ssrc\s*=)", kIcase)));
  EXPECT_FALSE(std::regex_search(page, std::regex(R"(<(link|iframe|embed|object)\b)", kIcase)));
  EXPECT_FALSE(std::regex_search(page, std::regex(R"(<img[^>]*\ssrc="(?!data:))", kIcase)));
  // Our own markup, style and script (the page less Chart.js) name no URL and import nothing.
  const std::string ours = own_markup(page);
  EXPECT_FALSE(Contains(ours, "http://"));
  EXPECT_FALSE(Contains(ours, "https://"));
  EXPECT_FALSE(std::regex_search(ours, std::regex(R"(@import|url\(|@font-face)", kIcase)));
  EXPECT_TRUE(Contains(page, "Generated by Ontogeny"));
}

TEST_F(ReportTest, NonFiniteValuesBecomeNull) {
  Report report("nan");
  report.add_line_chart("c", {"x", 0.0, kNaN}, {"y", {}, kInf},
                        {{"s", {0.0, 1.0, kNaN}, {kNaN, -kInf, 2.0}}});
  const std::string page = report.html();
  const std::string text = spec_text(page, 0);
  EXPECT_FALSE(Contains(text, "NaN"));
  EXPECT_FALSE(Contains(text, "nan"));
  EXPECT_FALSE(Contains(text, "Infinity"));
  EXPECT_FALSE(Contains(text, "inf"));
  const nlohmann::json spec = chart_spec(page, 0);
  EXPECT_TRUE(spec["x"]["max"].is_null());
  EXPECT_TRUE(spec["y"]["max"].is_null());
  EXPECT_FALSE(spec["y"].contains("min"));
  EXPECT_EQ(spec["x"]["min"], 0.0);
  const nlohmann::json& s = spec["series"][0];
  EXPECT_TRUE(s["x"][2].is_null());
  EXPECT_TRUE(s["y"][0].is_null());
  EXPECT_TRUE(s["y"][1].is_null());
  EXPECT_EQ(s["y"][2], 2.0);
}

TEST_F(ReportTest, LineChartJsonRoundTripsExactly) {
  // Oracle: the numbers parsed back from the page equal the doubles given, bit for bit.
  std::vector<double> x, y;
  for (int i = 0; i < 50; ++i) {
    x.push_back(0.1 * i);
    y.push_back(std::sin(0.1 * i) * 1e-7 + 1.0 / 3.0);
  }
  x.push_back(-1.7976931348623157e308);
  y.push_back(4.9406564584124654e-324);
  Report report("round trip");
  report.add_line_chart("ignored", {"t"}, {"v"}, {{"a", x, y}});
  report.add_line_chart("c", {"time [s]", -1.0, 6.0}, {"value", {}, {}},
                        {{"ours", x, y}, {"paper", {1.0, 2.0}, {0.25, 0.5}, true, "#123456"}});
  const nlohmann::json spec = chart_spec(report.html(), 1);

  EXPECT_EQ(spec["type"], "line");
  EXPECT_EQ(spec["x"]["label"], "time [s]");
  EXPECT_EQ(spec["x"]["min"].get<double>(), -1.0);
  EXPECT_EQ(spec["x"]["max"].get<double>(), 6.0);
  ASSERT_EQ(spec["series"].size(), 2u);
  EXPECT_EQ(spec["series"][0]["x"].get<std::vector<double>>(), x);
  EXPECT_EQ(spec["series"][0]["y"].get<std::vector<double>>(), y);
  EXPECT_EQ(spec["series"][0]["dashed"], false);
  EXPECT_EQ(spec["series"][1]["label"], "paper");
  EXPECT_EQ(spec["series"][1]["y"].get<std::vector<double>>(), (std::vector<double>{0.25, 0.5}));
  EXPECT_EQ(spec["series"][1]["dashed"], true);
  EXPECT_EQ(spec["series"][1]["color"], "#123456");
}

TEST_F(ReportTest, AStackedBarChartSaysSo) {
  Report report("stacked");
  report.add_bar_chart("bars", {"stage"}, {"trials"}, {"1", "2"},
                       {{"visual", {}, {1.0, 2.0}}, {"grasp", {}, {0.0, 1.0}}}, "", true);
  EXPECT_EQ(chart_spec(report.html(), 0)["stacked"], true);
}

TEST_F(ReportTest, BarChartAndFieldMapSpecsCarryTheirData) {
  Report report("specs");
  report.add_bar_chart("bars", {"arm"}, {"error", 0.0, {}}, {"left", "right"},
                       {{"ours", {}, {1.5, 2.5}}, {"paper", {}, {1.0, kNaN}, true}});
  report.add_field_map("fields", {"u"}, {"v"},
                       {{0.5, -0.25, 0.125, "VMM 1", "", "red"}, {1.0, 1.0, 0.0, "", "", ""}},
                       {{0.5, -0.25, 1.0, 1.0, "#000"}}, "", false);
  const std::string page = report.html();

  const nlohmann::json bars = chart_spec(page, 0);
  EXPECT_EQ(bars["categories"].get<std::vector<std::string>>(),
            (std::vector<std::string>{"left", "right"}));
  EXPECT_EQ(bars["series"][0]["y"].get<std::vector<double>>(), (std::vector<double>{1.5, 2.5}));
  EXPECT_TRUE(bars["series"][1]["y"][1].is_null());
  EXPECT_EQ(bars["stacked"], false);

  const nlohmann::json field = chart_spec(page, 1);
  EXPECT_EQ(field["type"], "field");
  EXPECT_EQ(field["equal_aspect"], false);
  ASSERT_EQ(field["circles"].size(), 2u);
  EXPECT_EQ(field["circles"][0]["x"], 0.5);
  EXPECT_EQ(field["circles"][0]["y"], -0.25);
  EXPECT_EQ(field["circles"][0]["r"], 0.125);
  EXPECT_EQ(field["circles"][0]["label"], "VMM 1");
  EXPECT_EQ(field["circles"][0]["stroke"], "red");
  EXPECT_FALSE(field["circles"][1].contains("label"));
  ASSERT_EQ(field["segments"].size(), 1u);
  EXPECT_EQ(field["segments"][0]["x1"], 1.0);
  EXPECT_EQ(field["segments"][0]["color"], "#000");
}

TEST_F(ReportTest, RejectsMismatchedSizesWithCounts) {
  Report report("bad");
  try {
    report.add_line_chart("c", {}, {}, {{"s", {1.0, 2.0, 3.0}, {1.0, 2.0}}});
    FAIL() << "expected core::InternalError";
  } catch (const core::InternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("expected 3"));
    EXPECT_THAT(e.what(), HasSubstr("got 2"));
  }
  EXPECT_THROW(report.add_bar_chart("b", {}, {}, {"a", "b"}, {{"s", {}, {1.0}}}),
               core::InternalError);
  EXPECT_THROW(report.add_field_map("f", {}, {}, {{0.0, 0.0, -1.0, "", "", ""}}),
               core::InternalError);
  EXPECT_THROW(report.add_image("i", {1}, "text/html"), core::InternalError);
  EXPECT_THROW(report.add_image("i", {1}, "image/png\" onerror=\"x"), core::InternalError);
}

TEST_F(ReportTest, ImagesAreBase64DataUris) {
  Report report("images");
  report.add_image("three", {'M', 'a', 'n'}, "image/png");
  report.add_image("two", {'M', 'a'}, "image/jpeg");
  report.add_image("one", {'M'}, "image/svg+xml");
  report.add_image("high", {0xff, 0xfe, 0x00}, "image/png");
  const std::string page = report.html();
  EXPECT_TRUE(Contains(page, "src=\"data:image/png;base64,TWFu\""));
  EXPECT_TRUE(Contains(page, "src=\"data:image/jpeg;base64,TWE=\""));
  EXPECT_TRUE(Contains(page, "src=\"data:image/svg+xml;base64,TQ==\""));
  EXPECT_TRUE(Contains(page, "src=\"data:image/png;base64,//4A\""));
}

TEST_F(ReportTest, RowsWrapFiguresAndRejectMisuse) {
  Report report("rows");
  report.begin_row();
  EXPECT_THROW(report.begin_row(), core::InternalError);
  report.add_image("paper", {1}, "image/png");
  report.add_image("ours", {2}, "image/png");
  report.end_row();
  EXPECT_THROW(report.end_row(), core::InternalError);
  const std::string page = report.html();
  EXPECT_TRUE(Contains(page, "<div class=\"row\">\n<figure>"));

  Report open_row("open");
  open_row.begin_row();
  open_row.add_paragraph("inside");
  EXPECT_TRUE(Contains(open_row.html(), "<p>inside</p>\n</div>\n"));
}

TEST_F(ReportTest, WriteIsAtomicAndMatchesHtml) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("report_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  Report report("written");
  report.add_paragraph("hello");
  report.write(dir / "report.html");
  report.write(dir / "report.html");  // overwrites
  EXPECT_EQ(read_text(dir / "report.html"), report.html());
  // Only the report is left behind: no temporary files.
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST_F(ReportTest, WriteToUnwritablePathThrowsNamingIt) {
  const std::string path = "/nonexistent-ontogeny-dir/sub/report.html";
  Report report("nowhere");
  try {
    report.write(path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
  }
}

TEST_F(ReportTest, MissingChartJsThrowsNamingPathAndFix) {
  const std::string missing = "/nonexistent-ontogeny-dir/chart.min.js";
  ScopedEnv env("ONTOGENY_CHARTJS", missing.c_str());
  EXPECT_EQ(chartjs_path(), missing);
  Report report("no chart.js");
  try {
    (void)report.html();
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(missing));
    EXPECT_THAT(e.what(), HasSubstr("scripts/setup"));
    EXPECT_THAT(e.what(), HasSubstr("libjs-chart.js"));
  }
  EXPECT_THROW(report.write(std::filesystem::temp_directory_path() / "never.html"),
               std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::temp_directory_path() / "never.html"));
}

TEST_F(ReportTest, EnvironmentOverridesChartJsPath) {
  const std::filesystem::path fake =
      std::filesystem::temp_directory_path() / ("fake_chart_" + std::to_string(::getpid()) + ".js");
  {
    std::ofstream out(fake);
    out << "/* fake chart.js */ var x = '</script>';";
  }
  ScopedEnv env("ONTOGENY_CHARTJS", fake.c_str());
  const std::string page = Report("fake").html();
  EXPECT_TRUE(Contains(page, "/* fake chart.js */ var x = '<\\/script>';"));
  std::filesystem::remove(fake);
}

TEST_F(ReportTest, HtmlIsDeterministic) {
  const auto build = [] {
    Report report("same");
    report.add_line_chart("c", {}, {}, {{"s", {0.0, 1.0}, {2.0, 3.0}}});
    report.add_field_map("f", {}, {}, {{0.0, 0.0, 1.0, "a", "", ""}});
    return report.html();
  };
  EXPECT_EQ(build(), build());
}

}  // namespace
}  // namespace ontogeny::report
