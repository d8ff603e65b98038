#include "report/testing/browser_check.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace ontogeny::report::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Chromium renders at most this tall a screenshot in one piece.
constexpr int kMaxScreenshotHeightPx = 16000;
// The window the check loads the page in; its height only sets the first viewport.
constexpr int kCheckWindowHeightPx = 900;
// Virtual time the page gets after loading (timers run, nothing waits in real time).
constexpr int kVirtualTimeBudgetMs = 5000;
constexpr const char* kResultId = "ontogeny-browser-check";

// Injected as the first script of the page. It must not throw itself: a probe error would read
// as the page's. After the load event it writes its findings as JSON into a
// <script type="application/json" id="ontogeny-browser-check">, with < > & and non-ASCII as
// \u escapes so the DOM dump shows the JSON verbatim.
constexpr const char* kProbe = R"js(
(function () {
  'use strict';
  var errors = [];
  window.addEventListener('error', function (e) {
    var t = e.target;
    if (t && t !== window && t.tagName) {
      errors.push('failed to load <' + t.tagName.toLowerCase() + '> ' +
                  String(t.src || t.href || '').slice(0, 80));
    } else {
      var message = String(e.message);  // Chromium's begins "Uncaught"
      if (message.indexOf('Uncaught') !== 0) message = 'Uncaught ' + message;
      errors.push(message + ' (' + String(e.filename).split('/').pop() + ':' + e.lineno + ')');
    }
  }, true);
  window.addEventListener('unhandledrejection', function (e) {
    var r = e.reason;
    errors.push('unhandled promise rejection: ' + (r && r.message ? r.message : String(r)));
  });
  var consoleError = console.error;
  console.error = function () {
    errors.push('console.error: ' + Array.prototype.map.call(arguments, String).join(' '));
    return consoleError.apply(console, arguments);
  };

  // Opaque pixels inside the plot area, in canvas (device) pixels.
  function dataPixels(chart) {
    var a = chart.chartArea, r = chart.currentDevicePixelRatio || 1;
    if (!a) return 0;
    var x0 = Math.ceil(a.left * r), y0 = Math.ceil(a.top * r);
    var w = Math.floor(a.right * r) - x0, h = Math.floor(a.bottom * r) - y0;
    if (w <= 0 || h <= 0) return 0;
    var d = chart.ctx.getImageData(x0, y0, w, h).data, n = 0;
    for (var i = 3; i < d.length; i += 4) if (d[i] >= 128) n++;
    return n;
  }

  function dataPoints(chart) {
    var n = 0;
    chart.data.datasets.forEach(function (ds) {
      (ds.data || []).forEach(function (p) {
        var y = (p !== null && typeof p === 'object') ? p.y : p;
        if (typeof y === 'number' && isFinite(y)) n++;
      });
    });
    return n;
  }

  function describeCanvas(canvas) {
    var chart = typeof Chart !== 'undefined' && Chart.getChart ? Chart.getChart(canvas) : undefined;
    var figure = canvas.closest('figure'), h = figure ? figure.querySelector('h3') : null;
    return { id: canvas.id, title: h ? h.textContent : '', has_chart: !!chart,
             type: chart ? chart.config.type : '',
             datasets: chart ? chart.data.datasets.length : 0,
             points: chart ? dataPoints(chart) : 0, data_pixels: chart ? dataPixels(chart) : 0 };
  }

  function texts(selector) {
    return Array.prototype.map.call(document.querySelectorAll(selector),
                                    function (e) { return e.textContent; });
  }

  function report() {
    var result = { errors: errors, chart_errors: texts('.chart-error'),
                   page_height: document.documentElement.scrollHeight };
    try {
      result.charts = Array.prototype.map.call(document.querySelectorAll('canvas'),
                                               describeCanvas);
      result.broken_images = Array.prototype.filter.call(document.images, function (img) {
        return !(img.complete && img.naturalWidth > 0);
      }).map(function (img) { return img.alt || img.src.slice(0, 40); });
    } catch (e) {
      errors.push('the browser check itself failed: ' + e.message);
    }
    var out = document.createElement('script');
    out.type = 'application/json';
    out.id = 'ontogeny-browser-check';
    out.textContent = JSON.stringify(result).replace(/[<>&\u007f-\uffff]/g, function (c) {
      return '\\u' + ('0000' + c.charCodeAt(0).toString(16)).slice(-4);
    });
    document.documentElement.appendChild(out);
  }
  window.addEventListener('load', function () { setTimeout(report, 0); });
})();
)js";

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("browser check: cannot read '" + path.string() + "'");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("browser check: cannot write '" + path.string() + "'");
}

// The page with the probe as the first script of its <head> (or of the document, if it has none).
std::string with_probe(const std::string& page) {
  const std::string probe = std::string("<script>") + kProbe + "</script>\n";
  const std::size_t head = page.find("<head>");
  if (head == std::string::npos) return probe + page;
  const std::size_t at = head + std::string("<head>").size();
  return page.substr(0, at) + "\n" + probe + page.substr(at);
}

// `text` in single quotes for /bin/sh.
std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// A file:// URL of an absolute path, bytes outside the unreserved set percent-encoded.
std::string file_url(const fs::path& path) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string url = "file://";
  for (unsigned char c : fs::absolute(path).string()) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      url += static_cast<char>(c);
    } else {
      url += '%';
      url += kHex[c >> 4];
      url += kHex[c & 15];
    }
  }
  return url;
}

// The shell command line that runs Chromium headless on `url` with `flags`, its stderr to `log`.
std::string chromium_command(const BrowserOptions& options, const std::string& flags,
                             const std::string& url, int window_height_px, const fs::path& log) {
  std::ostringstream command;
  // Chromium's own config and cache (crash reports among them) go to the scratch folder too.
  command << "XDG_CONFIG_HOME=" << shell_quoted((options.work_dir / "config").string())
          << " XDG_CACHE_HOME=" << shell_quoted((options.work_dir / "cache").string())
          << " timeout --kill-after=5 " << options.timeout_s << " "
          << shell_quoted(options.chromium.string())
          << " --headless --disable-gpu --disable-dev-shm-usage --no-first-run"
          << " --disable-crash-reporter"
          << " --no-default-browser-check --disable-extensions --disable-sync"
          << " --disable-background-networking --disable-component-update --mute-audio"
          << " --hide-scrollbars" << (::geteuid() == 0 ? " --no-sandbox" : "")
          << " --user-data-dir=" << shell_quoted((options.work_dir / "profile").string())
          << " --window-size=" << options.window_width_px << "," << window_height_px << " " << flags
          << " " << shell_quoted(url) << " 2>" << shell_quoted(log.string());
  return command.str();
}

// Runs Chromium headless on `url` with `flags`; returns its stdout. Its stderr goes to
// work_dir/chromium.log.
std::string run_chromium(const BrowserOptions& options, const std::string& flags,
                         const std::string& url, int window_height_px) {
  fs::create_directories(options.work_dir);
  const fs::path log = options.work_dir / "chromium.log";
  const std::string command = chromium_command(options, flags, url, window_height_px, log);
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("browser check: cannot start " + command);
  std::string out;
  std::array<char, 65536> buffer{};
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) {
    out.append(buffer.data(), n);
  }
  const int status = pclose(pipe);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    throw std::runtime_error(
        "browser check: Chromium exited with " + std::to_string(code) +
        (code == 124 ? " (ran past " + std::to_string(options.timeout_s) + " s)" : std::string()) +
        "; command: " + command + "; its log: " + log.string());
  }
  return out;
}

// The probe's JSON out of the DOM dump.
json probe_result(const std::string& dom, const fs::path& log) {
  const std::string open = std::string("id=\"") + kResultId + "\">";
  const std::size_t start = dom.find(open);
  const std::size_t end = start == std::string::npos ? start : dom.find("</script>", start);
  if (end == std::string::npos) {
    throw std::runtime_error(
        "browser check: the page never finished loading (no probe result in Chromium's DOM "
        "dump); Chromium's log: " +
        log.string());
  }
  return json::parse(dom.substr(start + open.size(), end - start - open.size()));
}

std::vector<std::string> strings(const json& array) {
  std::vector<std::string> out;
  for (const json& s : array) out.push_back(s.get<std::string>());
  return out;
}

DrawnChart drawn_chart(const json& c) {
  return {.id = c.at("id"),
          .title = c.at("title"),
          .has_chart = c.at("has_chart"),
          .type = c.at("type"),
          .datasets = c.at("datasets"),
          .points = c.at("points"),
          .data_pixels = c.at("data_pixels")};
}

std::string chart_name(const DrawnChart& chart) {
  return "chart '" + (chart.title.empty() ? chart.id : chart.title) + "' (" + chart.id + ")";
}

}  // namespace

std::vector<std::string> PageCheck::problems() const {
  std::vector<std::string> out;
  for (const std::string& e : js_errors) out.push_back("JavaScript error: " + e);
  for (const std::string& e : chart_errors) out.push_back("the page says: " + e);
  for (const std::string& alt : broken_images) out.push_back("image '" + alt + "' did not load");
  for (const DrawnChart& c : charts) {
    if (!c.has_chart) {
      out.push_back(chart_name(c) + ": Chart.js drew no chart on this canvas");
    } else if (c.data_pixels < kMinDataPixels) {
      out.push_back(
          chart_name(c) + " is empty: " + std::to_string(c.datasets) + " datasets, " +
          std::to_string(c.points) + " data points, " + std::to_string(c.data_pixels) +
          " pixels drawn in its plot area (expected >= " + std::to_string(kMinDataPixels) + ")");
    }
  }
  return out;
}

std::optional<fs::path> find_chromium() {
  if (const char* env = std::getenv("ONTOGENY_CHROMIUM"); env != nullptr && *env != '\0') {
    return fs::path(env);
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
      const fs::path candidate = fs::path(dir) / name;
      if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
  }
  return std::nullopt;
}

PageCheck check_page(const fs::path& page, const BrowserOptions& options) {
  fs::create_directories(options.work_dir);
  const fs::path probed = options.work_dir / ("probed-" + page.filename().string());
  write_text(probed, with_probe(read_text(page)));
  const std::string dom = run_chromium(
      options, "--dump-dom --virtual-time-budget=" + std::to_string(kVirtualTimeBudgetMs),
      file_url(probed), kCheckWindowHeightPx);
  const json r = probe_result(dom, options.work_dir / "chromium.log");
  PageCheck check;
  check.js_errors = strings(r.at("errors"));
  check.chart_errors = strings(r.at("chart_errors"));
  check.broken_images = strings(r.value("broken_images", json::array()));
  for (const json& c : r.value("charts", json::array())) check.charts.push_back(drawn_chart(c));
  check.page_height_px = r.at("page_height");
  return check;
}

void screenshot(const fs::path& page, const fs::path& png, int height_px,
                const BrowserOptions& options) {
  if (png.has_parent_path()) fs::create_directories(png.parent_path());
  fs::remove(png);
  const int height = std::clamp(height_px, 1, kMaxScreenshotHeightPx);
  std::ostringstream flags;
  flags << "--force-device-scale-factor=" << options.scale
        << " --virtual-time-budget=" << kVirtualTimeBudgetMs
        << " --screenshot=" << shell_quoted(fs::absolute(png).string());
  run_chromium(options, flags.str(), file_url(page), height);
  if (!fs::exists(png) || fs::file_size(png) == 0) {
    throw std::runtime_error("browser check: Chromium wrote no screenshot to '" + png.string() +
                             "'; its log: " + (options.work_dir / "chromium.log").string());
  }
}

}  // namespace ontogeny::report::testing
