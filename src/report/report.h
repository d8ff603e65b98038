// A self-contained, offline HTML report: headings, text, tables, images and Chart.js figures.
//
// Experiments use it to put their figures beside the paper's. The page needs no network: the
// minified Chart.js (Debian's libjs-chart.js) is inlined into it, images are data: URIs and the
// stylesheet is inline. Build the report top to bottom with the add_* calls, then write() it.
//
// Contracts:
//  * Every string given here is text, never markup: it is HTML-escaped (or, for labels drawn on a
//    canvas, JSON-escaped so it cannot close the <script> that carries it).
//  * Numbers that are NaN or infinite are written as JSON null: Chart.js leaves a gap there.
//  * Each chart's data is embedded as JSON in a <script type="application/json"
//    class="ontogeny-chart-spec" id="ontogeny-chart-N-spec"> element, N counting from 0 in the
//    order the charts were added, so tools and tests can read the numbers back.
//  * Axis values are in the caller's data units; nothing is rescaled.
//  * Argument errors are the caller's bugs and throw core::InternalError (a std::logic_error, as
//    ONTOGENY_CHECK does; "expected N, got M"), begin_row()/end_row() misuse too; a missing
//    Chart.js or an unwritable file throws std::runtime_error.
//  * Every member of the option structs has a default, so partial aggregate initialisation
//    ({.label = "ours", .x = t, .y = v}) compiles cleanly under -Wextra.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ontogeny::report {

/// One curve of a line chart, or one group of bars of a bar chart.
struct Series {
  std::string label{};
  /// Line charts: x[i], y[i] is one point; x and y have equal size. Bar charts: x is ignored and
  /// y[i] is the bar for categories[i].
  std::vector<double> x{}, y{};
  /// Drawn dashed (line charts) or as light outlined bars (bar charts); meant for the paper's
  /// reference data beside ours.
  bool dashed = false;
  /// Any CSS colour ("#d55e00", "crimson", "rgb(0,0,0)"); empty picks from a colour-blind-safe
  /// palette by series index.
  std::string color{};
};

/// A disc in data units, e.g. a receptive field: centre (x, y) and radius, all in axis units.
struct Circle {
  double x = 0.0, y = 0.0, radius = 0.0;
  /// Drawn at the centre; empty draws none.
  std::string label{};
  /// CSS colours; empty gives a translucent blue fill and a blue outline.
  std::string fill{};
  std::string stroke{};
};

/// A straight line from (x0, y0) to (x1, y1) in data units, e.g. a link between two fields.
struct Segment {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  /// CSS colour; empty gives dark grey.
  std::string color{};
};

/// An axis title and an optional fixed range; an unset bound follows the data.
struct Axis {
  std::string label{};
  std::optional<double> min{}, max{};
};

/// The report under construction: a value type (copyable), not thread-safe.
class Report {
 public:
  /// `title` becomes the page's <title> and its <h1>.
  explicit Report(std::string title);

  /// A section heading (<h2>).
  void add_heading(const std::string& text);

  /// A paragraph of plain text.
  void add_paragraph(const std::string& text);

  /// A paragraph that stands out (a red box), for what a reader must see first, e.g. that a run
  /// did not complete. Element: <p class="notice" role="alert">.
  void add_notice(const std::string& text);

  /// A video file beside report.html (its name relative to the report, e.g. "video.mp4"), played
  /// in the page: <figure><video class="ontogeny-video" controls src=FILE>.
  void add_video(const std::string& title, const std::string& file, int width_px,
                 const std::string& caption = "");

  /// A table; `header` may be empty (no header row), rows may differ in length.
  void add_table(const std::vector<std::string>& header,
                 const std::vector<std::vector<std::string>>& rows,
                 const std::string& caption = "");

  /// Curves on linear x and y axes. Throws core::InternalError when a series' x and y differ in
  /// size.
  void add_line_chart(const std::string& title, const Axis& x, const Axis& y,
                      const std::vector<Series>& series, const std::string& caption = "");

  /// Grouped bars, one group per category, one bar per series (its y[i] for categories[i]).
  /// `x.min`/`x.max` are ignored. Throws core::InternalError when a series' y does not have one
  /// value per category. With `stacked`, a category's bars stand on one another (Fig. 11's
  /// successes by how they were resolved).
  void add_bar_chart(const std::string& title, const Axis& x, const Axis& y,
                     const std::vector<std::string>& categories, const std::vector<Series>& series,
                     const std::string& caption = "", bool stacked = false);

  /// Circles whose radius is in data units (e.g. learned VMM and HSM receptive fields), segments
  /// linking them, and labels at the circles' centres; fast for a few thousand items. An unset
  /// axis bound is taken from the circles and segments plus a 5% margin. With `equal_aspect`, one
  /// data unit spans the same pixels on both axes, so circles stay circles: the axis that would
  /// be stretched gets a wider range about its centre. Without it, a circle is drawn as the
  /// ellipse it is in the axes' units. Throws core::InternalError on a negative radius.
  void add_field_map(const std::string& title, const Axis& x, const Axis& y,
                     const std::vector<Circle>& circles, const std::vector<Segment>& segments = {},
                     const std::string& caption = "", bool equal_aspect = true);

  /// An image given as encoded bytes (PNG, JPEG, SVG...), embedded as a base64 data: URI.
  /// `mime` is its media type, e.g. "image/png"; throws core::InternalError unless it looks
  /// like "image/<subtype>".
  void add_image(const std::string& title, const std::vector<std::uint8_t>& bytes,
                 const std::string& mime, const std::string& caption = "");

  /// Figures added between begin_row() and end_row() sit side by side (wrapping when the window
  /// is narrow), e.g. the paper's figure beside ours. Rows do not nest: begin_row() inside a row,
  /// or end_row() outside one, throws core::InternalError. A row still open when html() runs is
  /// closed there.
  void begin_row();
  void end_row();

  /// The whole page. Reads Chart.js from chartjs_path() each call; throws std::runtime_error,
  /// naming the path and the fix, when it cannot be read.
  std::string html() const;

  /// Writes html() to `file` atomically: a temporary file beside it, then a rename, so a reader
  /// never sees half a page. The parent directory must exist. Throws std::runtime_error naming
  /// the path when the file cannot be written.
  void write(const std::filesystem::path& file) const;

 private:
  void open_figure(const std::string& title, int width_px);  // width 0: as wide as its content
  void close_figure(const std::string& caption);
  void add_chart(const std::string& title, const std::string& spec_json, int width_px,
                 int height_px);

  std::string title_;
  std::string body_;  // HTML of everything added so far
  int next_chart_ = 0;
  bool in_row_ = false;
};

/// Where Chart.js is read from: $ONTOGENY_CHARTJS when set and non-empty, else the path CMake's
/// ONTOGENY_CHARTJS_PATH had at build time.
std::filesystem::path chartjs_path();

/// `text` with & < > " ' replaced by their HTML entities; safe in element text and attributes.
std::string escape_html(const std::string& text);

}  // namespace ontogeny::report
