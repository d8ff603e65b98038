// Opens a report.html in a real browser (headless Chromium, Debian's `chromium`) and says what a
// reader would see broken: JavaScript errors, charts that could not be drawn or drew no data,
// images that did not decode. Also takes a screenshot of the whole page.
//
// How: a copy of the page gets a probe <script> as the first element of its <head>, so it sees
// every later script. The probe records uncaught exceptions (window 'error' events, syntax errors
// included), failed loads, unhandled promise rejections and console.error calls; after the load
// event it inspects every <canvas> through Chart.js (Chart.getChart) and counts the opaque pixels
// inside each chart's plot area, where only data is drawn (grid lines are 10% black, below the
// threshold). Chromium's --dump-dom prints the DOM, from which the probe's JSON is read back.
//
// Contracts:
//  * Needs no network and no display: --headless, --disable-gpu, a throwaway profile (and
//    Chromium's config and cache) in `work_dir`, --no-sandbox when run as root.
//  * Chromium failing to start or run (or running past its time limit) throws std::runtime_error
//    naming the command and its log file; a page with problems is a value, not an error.
//  * Sizes are CSS pixels at device scale 1 unless `scale` says otherwise.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ontogeny::report::testing {

/// A chart's plot area holding fewer opaque pixels than this drew no data.
inline constexpr long kMinDataPixels = 4;

/// One <canvas> of the page as the browser drew it.
struct DrawnChart {
  std::string id{};        // the canvas id, e.g. "ontogeny-chart-3"
  std::string title{};     // its figure's <h3>, if any
  bool has_chart = false;  // Chart.js made a chart on it
  std::string type{};      // Chart.js type: line, bar, scatter (the field maps)
  int datasets = 0;
  int points = 0;        // finite y values over all datasets (0 for field maps: they use a plugin)
  long data_pixels = 0;  // pixels with alpha >= 128 inside the plot area
};

/// What the browser saw on one page.
struct PageCheck {
  std::vector<std::string> js_errors{};      // exceptions, failed loads, console.error
  std::vector<DrawnChart> charts{};          // every <canvas>, in page order
  std::vector<std::string> chart_errors{};   // the report's own "could not be drawn" notes
  std::vector<std::string> broken_images{};  // alt text of <img> that did not decode
  int page_height_px = 0;                    // document height at the check's window width

  /// One line per thing a reader would see broken; empty when the page is whole.
  std::vector<std::string> problems() const;
};

/// How to run the browser.
struct BrowserOptions {
  std::filesystem::path chromium{};  // the executable; find_chromium() gives one
  std::filesystem::path work_dir{};  // scratch: the probed copy, the profile, Chromium's log
  int window_width_px = 1200;        // the report's own page width
  double scale = 1.0;                // device scale factor of screenshots
  int timeout_s = 90;                // per Chromium process
};

/// Chromium's executable: $ONTOGENY_CHROMIUM when set and non-empty, else the first of
/// chromium, chromium-browser, google-chrome found on $PATH; nullopt when there is none.
std::optional<std::filesystem::path> find_chromium();

/// Loads `page` (a report.html) in the browser with the probe and returns what it saw.
PageCheck check_page(const std::filesystem::path& page, const BrowserOptions& options);

/// Saves a PNG screenshot of `page` at the options' width and `height_px` tall (a page height
/// from check_page() gives the whole page; capped at 16000 px). Throws std::runtime_error when
/// Chromium writes no PNG.
void screenshot(const std::filesystem::path& page, const std::filesystem::path& png, int height_px,
                const BrowserOptions& options);

}  // namespace ontogeny::report::testing
