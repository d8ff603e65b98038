// build/ontogeny_report_check: opens a report.html in headless Chromium, prints what a reader
// would see broken (JavaScript errors, empty or undrawn charts, broken images) and optionally
// saves a screenshot of the whole page. scripts/report-screenshots uses it for docs/screenshots/.
//
// Exit codes: 0 the page is whole, 1 it has problems, 2 bad arguments or Chromium failed,
// 77 no Chromium installed (run scripts/setup).

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "report/testing/browser_check.h"

namespace {

namespace fs = std::filesystem;
namespace browser = ontogeny::report::testing;

struct Arguments {
  fs::path page;
  fs::path screenshot;
  int width_px = 1200;
  int max_height_px = 16000;
  double scale = 1.0;
};

// Checks the page, saves the screenshot if asked; returns the exit code.
int check(const Arguments& args, const fs::path& chromium) {
  const fs::path work =
      fs::temp_directory_path() / ("ontogeny_report_check_" + std::to_string(::getpid()));
  const browser::BrowserOptions options{.chromium = chromium,
                                        .work_dir = work,
                                        .window_width_px = args.width_px,
                                        .scale = args.scale};
  const browser::PageCheck page = browser::check_page(args.page, options);
  if (!args.screenshot.empty()) {
    browser::screenshot(args.page, args.screenshot,
                        std::min(page.page_height_px, args.max_height_px), options);
  }
  fs::remove_all(work);
  const auto problems = page.problems();
  for (const std::string& p : problems) std::printf("%s: %s\n", args.page.c_str(), p.c_str());
  std::printf("%s: %zu charts, %zu problems%s%s\n", args.page.c_str(), page.charts.size(),
              problems.size(), args.screenshot.empty() ? "" : "; screenshot ",
              args.screenshot.c_str());
  return problems.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Opens a report.html in headless Chromium and says what is broken"};
  Arguments args;
  app.add_option("page", args.page, "the report.html")->required()->check(CLI::ExistingFile);
  app.add_option("--screenshot", args.screenshot, "save a PNG of the page here");
  app.add_option("--width", args.width_px, "window width, CSS px")->check(CLI::Range(320, 4000));
  app.add_option("--max-height", args.max_height_px, "cut the screenshot at this height, CSS px")
      ->check(CLI::Range(100, 16000));
  app.add_option("--scale", args.scale, "device scale factor of the screenshot")
      ->check(CLI::Range(0.25, 3.0));
  CLI11_PARSE(app, argc, argv);
  const auto chromium = browser::find_chromium();
  if (!chromium) {
    std::fprintf(stderr,
                 "ontogeny_report_check: no Chromium found (chromium, chromium-browser or "
                 "google-chrome on PATH, or $ONTOGENY_CHROMIUM); scripts/setup installs it\n");
    return 77;
  }
  try {
    return check(args, *chromium);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ontogeny_report_check: %s\n", e.what());
    return 2;
  }
}
