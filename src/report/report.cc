#include "report/report.h"

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <utility>

#include "core/check.h"
#include "core/run_folder.h"

#ifndef ONTOGENY_CHARTJS_PATH
#define ONTOGENY_CHARTJS_PATH "/usr/share/javascript/chart.js/chart.min.js"
#endif
#ifndef ONTOGENY_VERSION
#define ONTOGENY_VERSION ""
#endif

namespace ontogeny::report {
namespace {

// A caller's bug (a misused argument): core::InternalError, as ONTOGENY_CHECK throws.
[[noreturn]] void throw_bug(const std::string& message) { throw core::InternalError(message); }

using nlohmann::json;

// Figure sizes in CSS pixels: two charts fit side by side in the 1200 px page.
constexpr int kChartWidth = 544;
constexpr int kChartHeight = 360;
constexpr int kFieldMapHeight = 544;

constexpr const char* kStyle = R"css(
:root { color-scheme: light; }
* { box-sizing: border-box; }
body { margin: 0; background: #f4f5f7; color: #1f2328; line-height: 1.5;
  font-family: system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, sans-serif; }
main { max-width: 1200px; margin: 0 auto; padding: 24px 32px 8px; background: #fff;
  min-height: 100vh; }
h1 { font-size: 1.75em; margin: 0 0 0.6em; padding-bottom: 0.3em; border-bottom: 2px solid #d0d7de; }
h2 { font-size: 1.3em; margin: 1.6em 0 0.5em; padding-bottom: 0.2em; border-bottom: 1px solid #eaeef2; }
h3 { font-size: 1em; margin: 0 0 6px; }
p { max-width: 80ch; }
figure { margin: 16px 0; max-width: 100%; }
figcaption { font-size: 0.9em; color: #57606a; margin-top: 6px; }
.row { display: flex; flex-wrap: wrap; gap: 24px; align-items: flex-start; margin: 16px 0; }
.row > figure { margin: 0; }
.chart { position: relative; }
.chart-error { color: #cf222e; font-size: 0.9em; }
.notice { max-width: none; padding: 10px 14px; border: 1px solid #cf222e; border-radius: 6px;
  background: #fff5f5; color: #82071e; font-weight: 600; }
img { max-width: 100%; height: auto; display: block; }
table { border-collapse: collapse; margin: 16px 0; font-size: 0.92em;
  font-variant-numeric: tabular-nums; }
caption { caption-side: bottom; text-align: left; color: #57606a; padding-top: 6px; }
th, td { border: 1px solid #d0d7de; padding: 4px 10px; text-align: left; vertical-align: top; }
th { background: #f6f8fa; }
tbody tr:nth-child(even) { background: #fafbfc; }
footer { margin-top: 32px; padding: 8px 0; border-top: 1px solid #eaeef2; font-size: 0.8em;
  color: #8c959f; }
)css";

// Builds every chart from its JSON spec; the field map's circles, segments and labels come from
// a small plugin that maps data units to pixels through the chart's own scales.
constexpr const char* kBootstrap = R"js(
(function () {
  'use strict';
  var PALETTE = ['#0072B2', '#D55E00', '#009E73', '#CC79A7', '#E69F00', '#56B4E9', '#8C6D1F',
                 '#000000'];
  var probe = document.createElement('canvas').getContext('2d');

  function isNum(v) { return typeof v === 'number' && isFinite(v); }
  function pick(css, i) { return css || PALETTE[i % PALETTE.length]; }

  // Any CSS colour as rgba() with alpha a, using the canvas' own colour parser.
  function withAlpha(css, a) {
    probe.fillStyle = '#000000';
    probe.fillStyle = css;
    var c = probe.fillStyle;
    if (c.charAt(0) !== '#') return c;  // already rgba(), keep its own alpha
    var n = parseInt(c.slice(1), 16);
    return 'rgba(' + ((n >> 16) & 255) + ',' + ((n >> 8) & 255) + ',' + (n & 255) + ',' + a + ')';
  }

  function linearScale(axis, extra) {
    var s = { type: 'linear', title: { display: !!axis.label, text: axis.label || '' } };
    if (isNum(axis.min)) s.min = axis.min;
    if (isNum(axis.max)) s.max = axis.max;
    return Object.assign(s, extra || {});
  }

  function baseOptions(datasets) {
    var labelled = datasets.some(function (d) { return !!d.label; });
    return { responsive: true, maintainAspectRatio: false, animation: false,
             plugins: { legend: { display: labelled, position: 'top' } } };
  }

  function lineChart(canvas, spec) {
    var datasets = spec.series.map(function (s, i) {
      var colour = pick(s.color, i);
      var points = s.x.map(function (x, j) { return { x: x, y: s.y[j] }; });
      return { label: s.label, data: points, borderColor: colour, backgroundColor: colour,
               borderWidth: 2, borderDash: s.dashed ? [6, 4] : [], tension: 0, spanGaps: false,
               pointRadius: points.length > 40 ? 0 : 2.5, pointHoverRadius: 4 };
    });
    var options = baseOptions(datasets);
    options.scales = { x: linearScale(spec.x), y: linearScale(spec.y) };
    options.interaction = { mode: 'nearest', intersect: false };
    options.plugins.legend.labels = { usePointStyle: true, pointStyle: 'line' };
    return new Chart(canvas, { type: 'line', data: { datasets: datasets }, options: options });
  }

  function barChart(canvas, spec) {
    var datasets = spec.series.map(function (s, i) {
      var colour = pick(s.color, i);
      return { label: s.label, data: s.y, borderColor: colour,
               backgroundColor: s.dashed ? withAlpha(colour, 0.2) : colour,
               borderWidth: s.dashed ? 2 : 0 };
    });
    var options = baseOptions(datasets);
    options.scales = {
      x: { type: 'category', stacked: !!spec.stacked,
           title: { display: !!spec.x.label, text: spec.x.label || '' } },
      y: linearScale(spec.y, { beginAtZero: true, stacked: !!spec.stacked })
    };
    return new Chart(canvas, { type: 'bar', data: { labels: spec.categories, datasets: datasets },
                               options: options });
  }

  // Draws circles (radius in data units), then segments, then labels, clipped to the plot area.
  function fieldPlugin(circles, segments) {
    return {
      id: 'ontogenyField',
      afterDatasetsDraw: function (chart) {
        var ctx = chart.ctx, area = chart.chartArea, sx = chart.scales.x, sy = chart.scales.y;
        ctx.save();
        ctx.beginPath();
        ctx.rect(area.left, area.top, area.right - area.left, area.bottom - area.top);
        ctx.clip();
        ctx.lineWidth = 1.25;
        var centres = [];
        circles.forEach(function (c) {
          if (!isNum(c.x) || !isNum(c.y) || !isNum(c.r)) return;
          var px = sx.getPixelForValue(c.x), py = sy.getPixelForValue(c.y);
          var rx = Math.abs(sx.getPixelForValue(c.x + c.r) - px);
          var ry = Math.abs(sy.getPixelForValue(c.y + c.r) - py);
          ctx.beginPath();
          ctx.ellipse(px, py, rx, ry, 0, 0, 2 * Math.PI);
          ctx.fillStyle = c.fill || 'rgba(0,114,178,0.12)';
          ctx.fill();
          ctx.strokeStyle = c.stroke || '#0072B2';
          ctx.stroke();
          if (c.label) centres.push([c.label, px, py]);
        });
        // One path per run of segments that share a colour.
        ctx.lineWidth = 1.5;
        var colour = null;
        segments.forEach(function (s) {
          if (!isNum(s.x0) || !isNum(s.y0) || !isNum(s.x1) || !isNum(s.y1)) return;
          var next = s.color || '#444c56';
          if (next !== colour) {
            if (colour !== null) ctx.stroke();
            ctx.beginPath();
            ctx.strokeStyle = colour = next;
          }
          ctx.moveTo(sx.getPixelForValue(s.x0), sy.getPixelForValue(s.y0));
          ctx.lineTo(sx.getPixelForValue(s.x1), sy.getPixelForValue(s.y1));
        });
        if (colour !== null) ctx.stroke();
        // Labels on top, with a white halo so they stay readable over lines.
        ctx.font = '11px ' + Chart.defaults.font.family;
        ctx.textAlign = 'center';
        ctx.textBaseline = 'middle';
        ctx.lineJoin = 'round';
        ctx.lineWidth = 3;
        ctx.strokeStyle = 'rgba(255,255,255,0.85)';
        ctx.fillStyle = '#1f2328';
        centres.forEach(function (t) {
          ctx.strokeText(t[0], t[1], t[2]);
          ctx.fillText(t[0], t[1], t[2]);
        });
        ctx.restore();
      }
    };
  }

  // The [min, max] shown on each axis: the caller's bounds, else the drawn items plus 5%.
  function fieldRange(spec) {
    var lo = { x: Infinity, y: Infinity }, hi = { x: -Infinity, y: -Infinity };
    function grow(x, y, r) {
      if (!isNum(x) || !isNum(y) || !isNum(r)) return;
      lo.x = Math.min(lo.x, x - r); hi.x = Math.max(hi.x, x + r);
      lo.y = Math.min(lo.y, y - r); hi.y = Math.max(hi.y, y + r);
    }
    spec.circles.forEach(function (c) { grow(c.x, c.y, c.r); });
    spec.segments.forEach(function (s) { grow(s.x0, s.y0, 0); grow(s.x1, s.y1, 0); });
    var range = {};
    ['x', 'y'].forEach(function (k) {
      var a = lo[k], b = hi[k];
      if (!(a <= b)) { a = 0; b = 1; }
      var pad = b > a ? 0.05 * (b - a) : 0.5;
      var min = isNum(spec[k].min) ? spec[k].min : a - pad;
      var max = isNum(spec[k].max) ? spec[k].max : b + pad;
      if (!(max > min)) max = min + 1;
      range[k] = [min, max];
    });
    return range;
  }

  // Widens one axis about its centre until a data unit spans equal pixels on both axes. New
  // ranges can move tick labels and so the plot area; repeat until the scales agree.
  function equalise(chart, range) {
    var cx = (range.x[0] + range.x[1]) / 2, cy = (range.y[0] + range.y[1]) / 2;
    var wx = range.x[1] - range.x[0], wy = range.y[1] - range.y[0];
    for (var pass = 0; pass < 8; pass++) {
      var a = chart.chartArea, w = a.right - a.left, h = a.bottom - a.top;
      if (!(w > 0 && h > 0)) return;
      var sx = chart.scales.x, sy = chart.scales.y;
      var px = (sx.max - sx.min) / w, py = (sy.max - sy.min) / h;  // data units per pixel
      if (pass > 0 && Math.abs(px - py) <= 1e-4 * Math.max(px, py)) return;
      var u = Math.max(wx / w, wy / h);
      var ox = chart.options.scales.x, oy = chart.options.scales.y;
      ox.min = cx - u * w / 2; ox.max = cx + u * w / 2;
      oy.min = cy - u * h / 2; oy.max = cy + u * h / 2;
      chart.update('none');
    }
  }

  function fieldChart(canvas, spec) {
    var range = fieldRange(spec);
    var options = baseOptions([]);
    options.plugins.tooltip = { enabled: false };
    // Room for the outermost tick labels, so that they do not resize the plot as ranges change.
    options.layout = { padding: { top: 8, right: 28 } };
    options.scales = {
      x: linearScale(spec.x, { min: range.x[0], max: range.x[1], ticks: { includeBounds: false } }),
      y: linearScale(spec.y, { min: range.y[0], max: range.y[1], ticks: { includeBounds: false } })
    };
    var chart = new Chart(canvas, { type: 'scatter', data: { datasets: [] }, options: options,
                                    plugins: [fieldPlugin(spec.circles, spec.segments)] });
    if (spec.equal_aspect) equalise(chart, range);
    return chart;
  }

  var builders = { line: lineChart, bar: barChart, field: fieldChart };
  if (typeof Chart !== 'undefined') {
    Chart.defaults.font.family = getComputedStyle(document.body).fontFamily;
    Chart.defaults.color = '#3d444d';
  }
  var specs = document.querySelectorAll('script.ontogeny-chart-spec');
  for (var i = 0; i < specs.length; i++) {
    var canvas = document.getElementById(specs[i].getAttribute('data-canvas'));
    try {
      if (typeof Chart === 'undefined') throw new Error('Chart.js did not load');
      var spec = JSON.parse(specs[i].textContent);
      builders[spec.type](canvas, spec);
    } catch (e) {
      var p = document.createElement('p');
      p.className = 'chart-error';
      p.textContent = 'This chart could not be drawn: ' + e.message;
      canvas.parentNode.parentNode.insertBefore(p, canvas.parentNode.nextSibling);
    }
  }
})();
)js";

// A number for JSON: non-finite values become null, so JSON.parse never fails on the page.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json numbers(const std::vector<double>& values) {
  json out = json::array();
  for (double v : values) out.push_back(number(v));
  return out;
}

json axis_json(const Axis& axis) {
  json out = {{"label", axis.label}};
  if (axis.min) out["min"] = number(*axis.min);
  if (axis.max) out["max"] = number(*axis.max);
  return out;
}

// JSON text safe inside <script>: '<', '>' and '&' can only occur inside JSON strings, where
// their \u escapes mean the same, so "</script>" and "<!--" cannot appear.
std::string script_safe_json(const json& value) {
  const std::string text = value.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '<':
        out += "\\u003c";
        break;
      case '>':
        out += "\\u003e";
        break;
      case '&':
        out += "\\u0026";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// JavaScript source safe to inline in <script>: "</script" (any case) becomes "<\/script", which
// means the same inside a JS string or regex, the only places it can occur in valid code.
std::string script_safe_js(const std::string& js) {
  static constexpr std::string_view kTag = "script";
  std::string out;
  out.reserve(js.size());
  for (std::size_t i = 0; i < js.size(); ++i) {
    out += js[i];
    if (js[i] != '<' || i + 2 + kTag.size() > js.size() || js[i + 1] != '/') continue;
    bool is_end_tag = true;
    for (std::size_t k = 0; is_end_tag && k < kTag.size(); ++k) {
      is_end_tag = std::tolower(static_cast<unsigned char>(js[i + 2 + k])) == kTag[k];
    }
    if (is_end_tag) out += '\\';
  }
  return out;
}

std::string read_chartjs() {
  const std::filesystem::path path = chartjs_path();
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) text.clear();
  if (!in.is_open() || text.empty()) {
    throw std::runtime_error("report: cannot read Chart.js from '" + path.string() +
                             "'; run scripts/setup (it installs Debian's package libjs-chart.js), "
                             "or set $ONTOGENY_CHARTJS to a readable chart.min.js");
  }
  return text;
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t n = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    out += kDigits[(n >> 18) & 63];
    out += kDigits[(n >> 12) & 63];
    out += kDigits[(n >> 6) & 63];
    out += kDigits[n & 63];
  }
  if (i + 1 == bytes.size()) {
    const std::uint32_t n = bytes[i] << 16;
    out += kDigits[(n >> 18) & 63];
    out += kDigits[(n >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const std::uint32_t n = (bytes[i] << 16) | (bytes[i + 1] << 8);
    out += kDigits[(n >> 18) & 63];
    out += kDigits[(n >> 12) & 63];
    out += kDigits[(n >> 6) & 63];
    out += '=';
  }
  return out;
}

}  // namespace

std::filesystem::path chartjs_path() {
  const char* env = std::getenv("ONTOGENY_CHARTJS");
  if (env != nullptr && *env != '\0') return env;
  return ONTOGENY_CHARTJS_PATH;
}

std::string escape_html(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

Report::Report(std::string title) : title_(std::move(title)) {}

void Report::add_heading(const std::string& text) {
  body_ += "<h2>" + escape_html(text) + "</h2>\n";
}

void Report::add_paragraph(const std::string& text) {
  body_ += "<p>" + escape_html(text) + "</p>\n";
}

void Report::add_notice(const std::string& text) {
  body_ += "<p class=\"notice\" role=\"alert\">" + escape_html(text) + "</p>\n";
}

void Report::add_video(const std::string& title, const std::string& file, int width_px,
                       const std::string& caption) {
  open_figure(title, width_px);
  body_ += "<video class=\"ontogeny-video\" controls preload=\"metadata\" width=\"" +
           std::to_string(width_px) + "\" src=\"" + escape_html(file) + "\"></video>\n";
  close_figure(caption);
}

void Report::add_table(const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows,
                       const std::string& caption) {
  body_ += "<table>\n";
  if (!caption.empty()) body_ += "<caption>" + escape_html(caption) + "</caption>\n";
  if (!header.empty()) {
    body_ += "<thead><tr>";
    for (const std::string& cell : header) body_ += "<th>" + escape_html(cell) + "</th>";
    body_ += "</tr></thead>\n";
  }
  body_ += "<tbody>\n";
  for (const std::vector<std::string>& row : rows) {
    body_ += "<tr>";
    for (const std::string& cell : row) body_ += "<td>" + escape_html(cell) + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</tbody>\n</table>\n";
}

void Report::add_line_chart(const std::string& title, const Axis& x, const Axis& y,
                            const std::vector<Series>& series, const std::string& caption) {
  json spec = {{"type", "line"}, {"x", axis_json(x)}, {"y", axis_json(y)}};
  json& out = spec["series"] = json::array();
  for (const Series& s : series) {
    if (s.x.size() != s.y.size()) {
      throw_bug("report: line chart '" + title + "', series '" + s.label +
                                  "': expected " + std::to_string(s.x.size()) +
                                  " y values (one per x), got " + std::to_string(s.y.size()));
    }
    out.push_back({{"label", s.label},
                   {"x", numbers(s.x)},
                   {"y", numbers(s.y)},
                   {"dashed", s.dashed},
                   {"color", s.color}});
  }
  open_figure(title, kChartWidth);
  add_chart(title, script_safe_json(spec), kChartWidth, kChartHeight);
  close_figure(caption);
}

void Report::add_bar_chart(const std::string& title, const Axis& x, const Axis& y,
                           const std::vector<std::string>& categories,
                           const std::vector<Series>& series, const std::string& caption,
                           bool stacked) {
  json spec = {{"type", "bar"},
               {"x", axis_json(x)},
               {"y", axis_json(y)},
               {"categories", categories},
               {"stacked", stacked}};
  json& out = spec["series"] = json::array();
  for (const Series& s : series) {
    if (s.y.size() != categories.size()) {
      throw_bug("report: bar chart '" + title + "', series '" + s.label +
                                  "': expected " + std::to_string(categories.size()) +
                                  " y values (one per category), got " +
                                  std::to_string(s.y.size()));
    }
    out.push_back(
        {{"label", s.label}, {"y", numbers(s.y)}, {"dashed", s.dashed}, {"color", s.color}});
  }
  open_figure(title, kChartWidth);
  add_chart(title, script_safe_json(spec), kChartWidth, kChartHeight);
  close_figure(caption);
}

void Report::add_field_map(const std::string& title, const Axis& x, const Axis& y,
                           const std::vector<Circle>& circles, const std::vector<Segment>& segments,
                           const std::string& caption, bool equal_aspect) {
  json spec = {
      {"type", "field"}, {"x", axis_json(x)}, {"y", axis_json(y)}, {"equal_aspect", equal_aspect}};
  json& out_circles = spec["circles"] = json::array();
  for (std::size_t i = 0; i < circles.size(); ++i) {
    const Circle& c = circles[i];
    if (c.radius < 0.0) {
      throw_bug("report: field map '" + title + "', circle " + std::to_string(i) +
                                  ": expected a radius >= 0, got " + std::to_string(c.radius));
    }
    json item = {{"x", number(c.x)}, {"y", number(c.y)}, {"r", number(c.radius)}};
    if (!c.label.empty()) item["label"] = c.label;
    if (!c.fill.empty()) item["fill"] = c.fill;
    if (!c.stroke.empty()) item["stroke"] = c.stroke;
    out_circles.push_back(std::move(item));
  }
  json& out_segments = spec["segments"] = json::array();
  for (const Segment& s : segments) {
    json item = {
        {"x0", number(s.x0)}, {"y0", number(s.y0)}, {"x1", number(s.x1)}, {"y1", number(s.y1)}};
    if (!s.color.empty()) item["color"] = s.color;
    out_segments.push_back(std::move(item));
  }
  open_figure(title, kChartWidth);
  add_chart(title, script_safe_json(spec), kChartWidth, kFieldMapHeight);
  close_figure(caption);
}

void Report::add_image(const std::string& title, const std::vector<std::uint8_t>& bytes,
                       const std::string& mime, const std::string& caption) {
  static const std::regex kMime("image/[A-Za-z0-9][A-Za-z0-9.+-]*");
  if (!std::regex_match(mime, kMime)) {
    throw_bug("report: image '" + title +
                                "': expected a media type like image/png, got '" + mime + "'");
  }
  open_figure(title, 0);
  body_ += "<img alt=\"" + escape_html(title) + "\" src=\"data:" + mime + ";base64," +
           base64(bytes) + "\">\n";
  close_figure(caption);
}

void Report::begin_row() {
  if (in_row_) throw_bug("report: begin_row() inside a row; rows do not nest");
  in_row_ = true;
  body_ += "<div class=\"row\">\n";
}

void Report::end_row() {
  if (!in_row_) throw_bug("report: end_row() without begin_row()");
  in_row_ = false;
  body_ += "</div>\n";
}

std::string Report::html() const {
  const std::string chartjs = script_safe_js(read_chartjs());
  const std::string title = escape_html(title_);
  std::string page;
  page.reserve(chartjs.size() + body_.size() + 16384);
  page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  page += "<meta name=\"generator\" content=\"Ontogeny\">\n";
  page += "<title>" + title + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<main>\n";
  page += "<h1>" + title + "</h1>\n";
  page += body_;
  if (in_row_) page += "</div>\n";
  page += "<noscript><p class=\"chart-error\">The charts need JavaScript.</p></noscript>\n";
  page += "<footer>Generated by Ontogeny";
  if (*ONTOGENY_VERSION != '\0') page += std::string(" ") + ONTOGENY_VERSION;
  page += "; plots drawn by Chart.js, inlined so the page works offline.</footer>\n</main>\n";
  page += "<script>\n" + chartjs + "\n</script>\n";
  page += "<script>" + script_safe_js(kBootstrap) + "</script>\n</body>\n</html>\n";
  return page;
}

void Report::write(const std::filesystem::path& file) const {
  core::write_file_atomically(file, html());
}

void Report::open_figure(const std::string& title, int width_px) {
  body_ += width_px > 0 ? "<figure style=\"width:" + std::to_string(width_px) + "px\">\n"
                        : std::string("<figure>\n");
  if (!title.empty()) body_ += "<h3>" + escape_html(title) + "</h3>\n";
}

void Report::close_figure(const std::string& caption) {
  if (!caption.empty()) body_ += "<figcaption>" + escape_html(caption) + "</figcaption>\n";
  body_ += "</figure>\n";
}

void Report::add_chart(const std::string& title, const std::string& spec_json, int width_px,
                       int height_px) {
  const std::string id = "ontogeny-chart-" + std::to_string(next_chart_++);
  body_ += "<div class=\"chart\" style=\"width:" + std::to_string(width_px) +
           "px;height:" + std::to_string(height_px) + "px\"><canvas id=\"" + id +
           "\" role=\"img\" aria-label=\"" + escape_html(title) + "\"></canvas></div>\n";
  body_ += "<script type=\"application/json\" class=\"ontogeny-chart-spec\" id=\"" + id +
           "-spec\" data-canvas=\"" + id + "\">" + spec_json + "</script>\n";
}

}  // namespace ontogeny::report
