#include "perception/feature_detectors.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>

#include "core/check.h"
#include "core/profile.h"
#include "perception/hsv_classes.h"
#include "perception/masked_block_match.h"
#include "perception/opencv_threads.h"

namespace ontogeny::perception {

namespace {

// How far the frame-to-frame shift of a changed region is searched, pixels each way.
constexpr int kMotionSearchPx = 16;
// The field mask is eroded by this radius before edges are kept: the rim of the field (blank
// outside, image inside) is a strong edge that belongs to no object.
constexpr int kFieldRimPx = 3;

cv::Mat wrap(const body::ImageRGB& image) {
  // The const_cast is safe: OpenCV only reads through this header.
  return cv::Mat(image.height, image.width, CV_8UC3,
                 const_cast<std::uint8_t*>(image.pixels.data()));
}

void check_image(const body::ImageRGB& image, const std::vector<std::uint8_t>* mask,
                 const char* what) {
  ONTOGENY_CHECK(image.pixels.size() == static_cast<std::size_t>(image.width) * image.height * 3,
                 "{}: image buffer does not match its size {}x{}", what, image.width, image.height);
  ONTOGENY_CHECK(!mask || mask->size() == static_cast<std::size_t>(image.width) * image.height,
                 "{}: field mask has {} bytes, expected {}", what, mask ? mask->size() : 0,
                 image.width * image.height);
}

cv::Mat wrap_mask(const std::vector<std::uint8_t>* mask, int width, int height) {
  if (!mask) return {};
  return cv::Mat(height, width, CV_8UC1, const_cast<std::uint8_t*>(mask->data()));
}

Eigen::Vector2d normalised(const Eigen::Vector2d& px, int width, int height) {
  return {(px.x() - width / 2.0) / (width / 2.0), (px.y() - height / 2.0) / (height / 2.0)};
}

// Where the detectors look: `area`, a rectangle of an image of `size`. The Mats they are handed
// cover `area` only; the targets they return are in the whole image's pixels.
struct Area {
  cv::Rect area;
  cv::Size size;
  Eigen::Vector2d normalised(const Eigen::Vector2d& px) const {
    return ontogeny::perception::normalised(px, size.width, size.height);
  }
};

Area whole(const cv::Mat& image) { return {cv::Rect(0, 0, image.cols, image.rows), image.size()}; }

// Hue [0, 360), saturation and value [0, 1] of an RGB colour (0-255 channels).
void rgb_to_hsv(const Eigen::Vector3d& rgb, double* h, double* s, double* v) {
  const double r = rgb[0] / 255.0, g = rgb[1] / 255.0, b = rgb[2] / 255.0;
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), c = mx - mn;
  *v = mx;
  *s = mx > 0 ? c / mx : 0;
  if (c <= 0) {
    *h = 0;
  } else if (mx == r) {
    *h = 60 * std::fmod((g - b) / c + 6, 6);
  } else if (mx == g) {
    *h = 60 * ((b - r) / c + 2);
  } else {
    *h = 60 * ((r - g) / c + 4);
  }
}

bool in_range(const HsvRange& r, double h, double s, double v) {
  const bool hue_ok =
      r.h_min <= r.h_max ? (h >= r.h_min && h <= r.h_max) : (h >= r.h_min || h <= r.h_max);
  return hue_ok && s >= r.s_min && s <= r.s_max && v >= r.v_min && v <= r.v_max;
}

struct RegionSums {
  double count = 0, x = 0, y = 0, c[3] = {0, 0, 0};
};

// label_regions (below) where the caller knows `box`, the set pixels' bounding box.
int label_boxed_regions(const cv::Mat& mask, const cv::Rect& box, cv::Mat& labels, cv::Mat& stats,
                        cv::Mat& centroids) {
  if (box.empty()) return 1;
  const int n = cv::connectedComponentsWithStats(mask(box), labels, stats, centroids, 8, CV_32S);
  for (int i = 0; i < n; ++i) {
    stats.at<int>(i, cv::CC_STAT_LEFT) += box.x;
    stats.at<int>(i, cv::CC_STAT_TOP) += box.y;
  }
  return n;
}

// The connected regions (8-connected) of `mask`, labelled within the bounding box of its set
// pixels: the cost follows the regions, not the image, and an empty mask costs one scan. `labels`
// covers `box` only (a pixel p of the image is labels(p - box.tl())); `stats` is in image
// coordinates. Returns the label count, background included, as cv::connectedComponents; the
// regions are the same and numbered in the same raster order as on the whole image.
int label_regions(const cv::Mat& mask, cv::Mat& labels, cv::Mat& stats, cv::Mat& centroids,
                  cv::Rect& box) {
  box = cv::boundingRect(mask);
  return label_boxed_regions(mask, box, labels, stats, centroids);
}

// A bounding box grown pixel by pixel (x0, y0, x1, y1 inclusive; empty while x1 < x0).
struct Extent {
  int x0 = INT32_MAX, y0 = INT32_MAX, x1 = -1, y1 = -1;
  void add(int x, int y) {
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  cv::Rect rect() const {
    return x1 < x0 ? cv::Rect() : cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
  }
};

// Per-label pixel sums over a labelled image: count, x, y and up to three channel values. Only
// labels whose stats area is at least min_area are summed (the rest stay zero: a region that
// small is rejected anyway, and `only` can only shrink it), each over its own bounding box from
// `stats`, so the cost follows the regions kept, not the image; the pixels are visited in the
// same row-major order as a pass over the whole image, so the sums are the same to the bit.
// `labels` covers `box` of the image, as label_regions leaves it.
// `origin` is added to x and y: the image position of the Mats' pixel (0, 0).
std::vector<RegionSums> region_sums(const cv::Mat& labels, const cv::Rect& box,
                                    const cv::Mat& stats, int n, int min_area,
                                    const cv::Mat* values, const cv::Mat* only,
                                    const cv::Point& origin) {
  std::vector<RegionSums> sums(n);
  const int channels = values ? values->channels() : 0;
  for (int label = 1; label < n; ++label) {
    if (stats.at<int>(label, cv::CC_STAT_AREA) < min_area) continue;
    const int x0 = stats.at<int>(label, cv::CC_STAT_LEFT);
    const int y0 = stats.at<int>(label, cv::CC_STAT_TOP);
    const int x1 = x0 + stats.at<int>(label, cv::CC_STAT_WIDTH);
    const int y1 = y0 + stats.at<int>(label, cv::CC_STAT_HEIGHT);
    RegionSums& s = sums[label];
    for (int y = y0; y < y1; ++y) {
      const int* l = labels.ptr<int>(y - box.y) - box.x;  // indexed by image x
      const std::uint8_t* v = values ? values->ptr<std::uint8_t>(y) : nullptr;
      const std::uint8_t* o = only ? only->ptr<std::uint8_t>(y) : nullptr;
      for (int x = x0; x < x1; ++x) {
        if (l[x] != label || (o && !o[x])) continue;
        s.count += 1;
        s.x += x + origin.x;
        s.y += y + origin.y;
        for (int ch = 0; ch < channels; ++ch) s.c[ch] += v[x * channels + ch];
      }
    }
  }
  return sums;
}

// Largest first; equal sizes top to bottom, then left to right. The order never depends on how
// OpenCV numbered the regions, which varies with its thread count and the labelled box.
template <class T>
void largest_first(std::vector<T>& targets) {
  std::stable_sort(targets.begin(), targets.end(), [](const T& a, const T& b) {
    if (a.area_px != b.area_px) return a.area_px > b.area_px;
    if (a.retina_px.y() != b.retina_px.y()) return a.retina_px.y() < b.retina_px.y();
    return a.retina_px.x() < b.retina_px.x();
  });
}

}  // namespace

std::string FeatureOptions::validate() const {
  auto bad = [](const std::string& field, const std::string& expected) {
    return "feature detectors: " + field + " is out of range; expected " + expected;
  };
  if (colours.size() > 32) return bad("colours", "at most 32 classes");
  for (std::size_t i = 0; i < colours.size(); ++i) {
    const HsvRange& r = colours[i];
    const std::string name = "colours[" + std::to_string(i) + "]";
    if (!(r.h_min >= 0 && r.h_min <= 360 && r.h_max >= 0 && r.h_max <= 360)) {
      return bad(name + " hue", "degrees in 0 .. 360");
    }
    if (!(r.s_min >= 0 && r.s_min <= r.s_max && r.s_max <= 1 && r.v_min >= 0 &&
          r.v_min <= r.v_max && r.v_max <= 1)) {
      return bad(name + " saturation/value", "0 <= min <= max <= 1");
    }
  }
  if (min_colour_area_px < 1) return bad("min_colour_area_px", ">= 1");
  if (!(bright_value > 0 && bright_value <= 1)) return bad("bright_value", "0 < value <= 1");
  if (min_bright_area_px < 1) return bad("min_bright_area_px", ">= 1");
  if (!(canny_low > 0 && canny_low <= canny_high)) return bad("canny_low/high", "0 < low <= high");
  if (min_edge_area_px < 1) return bad("min_edge_area_px", ">= 1");
  if (!(min_solidity >= 0 && min_solidity <= 1)) return bad("min_solidity", "0 .. 1");
  if (edge_prune_px < 0) return bad("edge_prune_px", ">= 0");
  if (edge_gap_px < 0) return bad("edge_gap_px", ">= 0");
  if (!(motion_threshold >= 1 && motion_threshold <= 255)) {
    return bad("motion_threshold", "1 .. 255");
  }
  if (min_motion_area_px < 1) return bad("min_motion_area_px", ">= 1");
  return "";
}

// Working buffers, reused from call to call.
struct FeatureDetectors::Impl {
  cv::Mat hsv, grey, previous_rgb;
  cv::Mat mask, scratch, labels, stats, centroids, edges, rim_of, rim_free, diff, merged;
  HsvClassTables colour_tables;
  std::vector<std::uint32_t> colour_bits;  // per pixel, one bit per colour class
  bool has_previous = false;
};

FeatureDetectors::FeatureDetectors(FeatureOptions options)
    : options_(std::move(options)), impl_(std::make_unique<Impl>()) {
  // Options handed over by code; an experiment turns its config's problems into ConfigErrors.
  const std::string problem = options_.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
  impl_->colour_tables = hsv_class_tables(options_.colours);
  opencv_in_calling_thread();
}

FeatureDetectors::~FeatureDetectors() = default;

void FeatureDetectors::reset() { impl_->has_previous = false; }

namespace {

// The detectors on prepared images (rgb, its HSV and grey), so detect() converts once.
// Clears from `bits` the classes of pixels outside `field` (if given), and returns each class's
// bounding box over what remains (one pass).
std::vector<cv::Rect> class_boxes(std::vector<std::uint32_t>& bits, int width, int height,
                                  const cv::Mat& field, int classes) {
  std::vector<Extent> extents(classes);
  for (int y = 0; y < height; ++y) {
    std::uint32_t* b = bits.data() + static_cast<std::size_t>(y) * width;
    const std::uint8_t* f = field.empty() ? nullptr : field.ptr<std::uint8_t>(y);
    for (int x = 0; x < width; ++x) {
      if (f && !f[x]) b[x] = 0;
      for (std::uint32_t left = b[x]; left; left &= left - 1) {
        extents[__builtin_ctz(left)].add(x, y);
      }
    }
  }
  std::vector<cv::Rect> boxes;
  for (const Extent& e : extents) boxes.push_back(e.rect());
  return boxes;
}

// The pixels of class `bit` in `bits` (255 in, 0 out), into `mask` within `box` only.
void class_mask(const std::vector<std::uint32_t>& bits, std::uint32_t bit, const cv::Rect& box,
                cv::Mat& mask) {
  for (int y = box.y; y < box.y + box.height; ++y) {
    const std::uint32_t* b = bits.data() + static_cast<std::size_t>(y) * mask.cols;
    std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    for (int x = box.x; x < box.x + box.width; ++x) m[x] = (b[x] & bit) ? 255 : 0;
  }
}

std::vector<ColourTarget> colour_from(const FeatureOptions& o, const HsvClassTables& tables,
                                      const Area& a, const cv::Mat& rgb, const cv::Mat& hsv,
                                      const cv::Mat& field, std::vector<std::uint32_t>& bits,
                                      cv::Mat& mask, cv::Mat& labels, cv::Mat& stats,
                                      cv::Mat& centroids) {
  std::vector<ColourTarget> out;
  bits.resize(hsv.total());
  hsv_classes(hsv.ptr<std::uint8_t>(0), static_cast<int>(hsv.total()), tables, bits.data());
  const std::vector<cv::Rect> boxes =
      class_boxes(bits, hsv.cols, hsv.rows, field, static_cast<int>(o.colours.size()));
  mask.create(hsv.rows, hsv.cols, CV_8UC1);
  for (std::size_t c = 0; c < o.colours.size(); ++c) {
    const std::uint32_t bit = 1u << c;
    const cv::Rect& box = boxes[c];
    if (box.empty()) continue;
    class_mask(bits, bit, box, mask);
    const int n = label_boxed_regions(mask, box, labels, stats, centroids);
    if (n <= 1) continue;
    const auto sums =
        region_sums(labels, box, stats, n, o.min_colour_area_px, &rgb, nullptr, a.area.tl());
    for (int i = 1; i < n; ++i) {
      const RegionSums& s = sums[i];
      if (s.count < o.min_colour_area_px) continue;  // specks and anti-aliasing noise
      ColourTarget t;
      t.colour = static_cast<int>(c);
      t.retina_px = {s.x / s.count + 0.5, s.y / s.count + 0.5};
      t.retina = a.normalised(t.retina_px);
      t.area_px = s.count;
      t.mean_rgb = Eigen::Vector3d(s.c[0], s.c[1], s.c[2]) / s.count;
      rgb_to_hsv(t.mean_rgb, &t.mean_hue_deg, &t.mean_saturation, &t.mean_value);
      // The paper's test: the region's average colour lies in the range.
      if (!in_range(o.colours[c], t.mean_hue_deg, t.mean_saturation, t.mean_value)) continue;
      out.push_back(t);
    }
  }
  largest_first(out);
  return out;
}

std::vector<BrightTarget> bright_from(const FeatureOptions& o, const Area& a, const cv::Mat& hsv,
                                      const cv::Mat& field, cv::Mat& value, cv::Mat& mask,
                                      cv::Mat& labels, cv::Mat& stats, cv::Mat& centroids) {
  std::vector<BrightTarget> out;
  // Value >= bright_value (8-bit: v >= ceil(255 bright_value)), within the field; and the box.
  const int least = static_cast<int>(std::ceil(o.bright_value * 255.0 - 1e-9));
  value.create(hsv.rows, hsv.cols, CV_8UC1);
  mask.create(hsv.rows, hsv.cols, CV_8UC1);
  Extent extent;
  for (int y = 0; y < hsv.rows; ++y) {
    const std::uint8_t* px = hsv.ptr<std::uint8_t>(y);
    const std::uint8_t* f = field.empty() ? nullptr : field.ptr<std::uint8_t>(y);
    std::uint8_t* v = value.ptr<std::uint8_t>(y);
    std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < hsv.cols; ++x) {
      v[x] = px[3 * x + 2];
      const bool in = v[x] >= least && (!f || f[x]);
      m[x] = in ? 255 : 0;
      if (in) extent.add(x, y);
    }
  }
  const cv::Rect box = extent.rect();
  const int n = label_boxed_regions(mask, box, labels, stats, centroids);
  if (n <= 1) return out;
  const auto sums =
      region_sums(labels, box, stats, n, o.min_bright_area_px, &value, nullptr, a.area.tl());
  for (int i = 1; i < n; ++i) {
    const RegionSums& s = sums[i];
    if (s.count < o.min_bright_area_px) continue;
    BrightTarget t;
    t.retina_px = {s.x / s.count + 0.5, s.y / s.count + 0.5};
    t.retina = a.normalised(t.retina_px);
    t.area_px = s.count;
    t.mean_value = s.c[0] / s.count / 255.0;
    out.push_back(t);
  }
  largest_first(out);
  return out;
}

// Whether two 8-bit one-channel images have the same size and pixels.
bool same_pixels(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size()) return false;
  for (int y = 0; y < a.rows; ++y) {
    if (std::memcmp(a.ptr(y), b.ptr(y), static_cast<std::size_t>(a.cols)) != 0) return false;
  }
  return true;
}

// The field without its rim. `rim_of` is the field whose rim `rim_free` holds: a field seen
// before (the same stage) is not eroded again.
void remove_rim(const cv::Mat& field, cv::Mat& rim_of, cv::Mat& rim_free) {
  if (same_pixels(field, rim_of)) return;
  cv::erode(field, rim_free,
            cv::getStructuringElement(cv::MORPH_ELLIPSE,
                                      cv::Size(2 * kFieldRimPx + 1, 2 * kFieldRimPx + 1)),
            cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  field.copyTo(rim_of);
}

std::vector<EdgeShape> edges_from(const FeatureOptions& o, const Area& a, const cv::Mat& grey,
                                  const cv::Mat& field, cv::Mat& edges, cv::Mat& rim_of,
                                  cv::Mat& rim_free, cv::Mat& padded) {
  std::vector<EdgeShape> out;
  cv::Canny(grey, edges, o.canny_low, o.canny_high, 3, true);
  if (!field.empty()) {
    remove_rim(field, rim_of, rim_free);
    cv::bitwise_and(edges, rim_free, edges);
  }
  // Close small gaps in the outlines (rendered corners, weak stretches, junctions).
  const int gap = 2 * o.edge_gap_px + 1;
  cv::morphologyEx(edges, edges, cv::MORPH_CLOSE,
                   cv::getStructuringElement(cv::MORPH_RECT, cv::Size(gap, gap)));
  if (o.edge_prune_px > 0) {
    // The regions the edges enclose: an outline touched by a line of the room (the wall meets the
    // floor behind a toy) is one contour with that line, whose hull is the line's; filled, and
    // opened by a disc wider than any line, the toy's region stands alone. An outline broken by
    // a gap encloses nothing and is pruned with the lines.
    cv::copyMakeBorder(edges == 0, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(255));
    cv::floodFill(padded, cv::Point(0, 0), cv::Scalar(0));  // what the image's border reaches
    cv::bitwise_or(edges, padded(cv::Rect(1, 1, edges.cols, edges.rows)), edges);
    const int k = 2 * o.edge_prune_px + 1;
    cv::morphologyEx(edges, edges, cv::MORPH_OPEN,
                     cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
  }
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(edges, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, a.area.tl());
  std::vector<cv::Point> hull;
  for (const auto& contour : contours) {
    cv::convexHull(contour, hull);
    const double hull_area = cv::contourArea(hull);
    if (hull_area < o.min_edge_area_px) continue;
    // Only outlines that close around a convex region: an open curve encloses ~nothing.
    if (cv::contourArea(contour) < o.min_solidity * hull_area) continue;
    EdgeShape e;
    e.area_px = hull_area;
    e.perimeter_px = cv::arcLength(hull, true);
    // Extreme points; ties broken by the smaller other coordinate.
    auto left = hull[0], right = hull[0], top = hull[0], bottom = hull[0];
    for (const auto& p : hull) {
      if (p.x < left.x || (p.x == left.x && p.y < left.y)) left = p;
      if (p.x > right.x || (p.x == right.x && p.y < right.y)) right = p;
      if (p.y < top.y || (p.y == top.y && p.x < top.x)) top = p;
      if (p.y > bottom.y || (p.y == bottom.y && p.x < bottom.x)) bottom = p;
    }
    e.horizontal_px = std::hypot(right.x - left.x, right.y - left.y);
    e.vertical_px = std::hypot(bottom.x - top.x, bottom.y - top.y);
    const cv::Moments m = cv::moments(hull);
    e.retina_px = {m.m10 / m.m00 + 0.5, m.m01 / m.m00 + 0.5};
    e.retina = a.normalised(e.retina_px);
    out.push_back(e);
  }
  largest_first(out);
  return out;
}

// The shift s (whole pixels) minimising sum over mask of |current(p) - previous(p - s)|^2 for p in
// `box`, |s| <= kMotionSearchPx per axis; zero if the search area is cut by the image's border so
// much that no shift can be compared.
Eigen::Vector2d masked_shift(const cv::Mat& previous, const cv::Mat& current, const cv::Rect& box,
                             const cv::Mat& mask) {
  const cv::Rect image(0, 0, previous.cols, previous.rows);
  const cv::Rect search =
      cv::Rect(box.x - kMotionSearchPx, box.y - kMotionSearchPx, box.width + 2 * kMotionSearchPx,
               box.height + 2 * kMotionSearchPx) &
      image;
  if (search.width <= box.width || search.height <= box.height) return Eigen::Vector2d::Zero();
  ONTOGENY_CHECK(previous.isContinuous() && current.isContinuous() && mask.isContinuous(),
                 "motion: block matching needs continuous images");
  const Eigen::Vector2i best = masked_ssd_argmin(previous.data, current.data, previous.cols,
                                                 {search.x, search.y, search.width, search.height},
                                                 {box.x, box.y, box.width, box.height}, mask.data);
  // The template at `best` in the search area: previous(search.tl + best + p) ~ current(box.tl +
  // p), so s = box.tl - search.tl - best. Whole pixels: a parabola through the neighbouring costs
  // is biased by their asymmetry (up to half a pixel on a thing moved by whole pixels), and the
  // thing's place needs only half the shift.
  return {box.x - search.x - best.x(), box.y - search.y - best.y()};
}

// 255 where a pixel's largest change of the three channels reaches `threshold` and `field` (if
// given) holds it, else 0 (what absdiff, split, max, threshold and bitwise_and gave, in one pass).
void changed_pixels(const cv::Mat& previous, const cv::Mat& current, const cv::Mat& field,
                    double threshold, cv::Mat& changed) {
  // cv::threshold's test on 8-bit values, d > floor(threshold - 1).
  const int least = cvFloor(threshold - 1) + 1;
  changed.create(current.rows, current.cols, CV_8UC1);
  for (int y = 0; y < current.rows; ++y) {
    const std::uint8_t* p = previous.ptr<std::uint8_t>(y);
    const std::uint8_t* c = current.ptr<std::uint8_t>(y);
    const std::uint8_t* f = field.empty() ? nullptr : field.ptr<std::uint8_t>(y);
    std::uint8_t* out = changed.ptr<std::uint8_t>(y);
    for (int x = 0; x < current.cols; ++x) {
      const int d = std::max({std::abs(p[3 * x] - c[3 * x]), std::abs(p[3 * x + 1] - c[3 * x + 1]),
                              std::abs(p[3 * x + 2] - c[3 * x + 2])});
      out[x] = d >= least && (!f || f[x]) ? 255 : 0;
    }
  }
}

// `previous` and `current` are whole images (the search for a shift may leave the area); `field`
// covers the area.
std::vector<MotionTarget> motion_from(const FeatureOptions& o, const Area& a,
                                      const cv::Mat& previous, const cv::Mat& current,
                                      const cv::Mat& field, cv::Mat& diff, cv::Mat& merged,
                                      cv::Mat& labels, cv::Mat& stats, cv::Mat& centroids) {
  std::vector<MotionTarget> out;
  // Change per pixel: the largest change of the three channels, so that a thing as bright as
  // its background but of another colour still counts.
  changed_pixels(previous(a.area), current(a.area), field, o.motion_threshold, diff);
  // A thing that moves less than its width leaves two crescents (where it was, where it is):
  // join them before labelling, then count only the pixels that changed.
  cv::dilate(diff, merged, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
  cv::Rect labelled;
  const int n = label_regions(merged, labels, stats, centroids, labelled);
  if (n <= 1) return out;
  const auto sums =
      region_sums(labels, labelled, stats, n, o.min_motion_area_px, nullptr, &diff, a.area.tl());
  for (int i = 1; i < n; ++i) {
    const RegionSums& s = sums[i];
    if (s.count < o.min_motion_area_px) continue;
    MotionTarget t;
    t.area_px = s.count;
    // The shift: the displacement s that best maps the previous frame onto this one over the
    // region's changed pixels, current(p) ~ previous(p - s) (masked block matching, squared
    // differences over the three channels). Only the changed pixels vote: a phase correlation of
    // the whole box also hears the static background in it, whose peak is at no shift, and
    // often won.
    const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                       stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    const cv::Rect in_labels(box.x - labelled.x, box.y - labelled.y, box.width, box.height);
    t.shift_px =
        masked_shift(previous, current, box + a.area.tl(), (labels(in_labels) == i) & diff(box));
    const double norm = t.shift_px.norm();
    t.direction = norm > 1e-6 ? Eigen::Vector2d(t.shift_px / norm) : Eigen::Vector2d::Zero();
    // The changed pixels straddle the old and the new place; the thing is half a shift ahead.
    t.retina_px = Eigen::Vector2d(s.x / s.count + 0.5, s.y / s.count + 0.5) + t.shift_px / 2;
    t.retina = a.normalised(t.retina_px);
    out.push_back(t);
  }
  largest_first(out);
  return out;
}

}  // namespace

Features FeatureDetectors::detect(const body::ImageRGB& image,
                                  const std::vector<std::uint8_t>* field_mask) {
  return detect_in(image, field_mask, nullptr);
}

Features FeatureDetectors::detect(const DevelopedImage& developed) {
  return detect_in(developed.image, &developed.field_mask,
                   developed.field_box ? &*developed.field_box : nullptr);
}

int FeatureDetectors::field_margin_px() const {
  // What reaches beyond the field: Canny's 5x5 neighbourhood (2 px) and the rim (kFieldRimPx);
  // the gap closing's dilation and erosion (2 gap); the pruning's erosion (prune). One more so
  // that the margin's outer ring holds no edge, as the whole image's outside does.
  return std::max(kFieldRimPx + 2, 2 * options_.edge_gap_px + options_.edge_prune_px) + 2;
}

Features FeatureDetectors::detect_in(const body::ImageRGB& image,
                                     const std::vector<std::uint8_t>* field_mask,
                                     const PixelBox* field_box) {
  Impl& w = *impl_;
  Features f;
  if (image.empty()) {
    w.has_previous = false;
    return f;
  }
  const core::ProfileScope scope(core::ProfileSection::kDetectors);
  check_image(image, field_mask, "feature detectors");
  const cv::Mat whole_rgb = wrap(image);
  Area a = whole(whole_rgb);
  if (field_mask && field_box) {
    // Outside the field the image is one value: nothing to find there, so look only at the
    // field's box and a margin wide enough that every detector finds the same as on the whole.
    const int m = field_box->width > 0 ? field_margin_px() : 0;
    a.area = cv::Rect(field_box->x - m, field_box->y - m, field_box->width + 2 * m,
                      field_box->height + 2 * m) &
             a.area;
  }
  if (!a.area.empty()) {
    const cv::Mat rgb = whole_rgb(a.area);
    const cv::Mat field =
        field_mask ? wrap_mask(field_mask, image.width, image.height)(a.area) : cv::Mat();
    cv::cvtColor(rgb, w.hsv, cv::COLOR_RGB2HSV);  // 8-bit: H in [0,180), S and V in [0,255]
    cv::cvtColor(rgb, w.grey, cv::COLOR_RGB2GRAY);
    f.colour = colour_from(options_, w.colour_tables, a, rgb, w.hsv, field, w.colour_bits, w.mask,
                           w.labels, w.stats, w.centroids);
    f.bright =
        bright_from(options_, a, w.hsv, field, w.scratch, w.mask, w.labels, w.stats, w.centroids);
    f.edges = edges_from(options_, a, w.grey, field, w.edges, w.rim_of, w.rim_free, w.scratch);
    if (w.has_previous && w.previous_rgb.size() == whole_rgb.size()) {
      f.motion = motion_from(options_, a, w.previous_rgb, whole_rgb, field, w.diff, w.merged,
                             w.labels, w.stats, w.centroids);
    }
  }
  whole_rgb.copyTo(w.previous_rgb);
  w.has_previous = true;
  return f;
}

std::vector<ColourTarget> FeatureDetectors::colour_targets(
    const body::ImageRGB& image, const std::vector<std::uint8_t>* field_mask) {
  if (image.empty()) return {};
  check_image(image, field_mask, "colour targets");
  Impl& w = *impl_;
  const cv::Mat rgb = wrap(image);
  cv::cvtColor(rgb, w.hsv, cv::COLOR_RGB2HSV);
  return colour_from(options_, w.colour_tables, whole(rgb), rgb, w.hsv,
                     wrap_mask(field_mask, image.width, image.height), w.colour_bits, w.mask,
                     w.labels, w.stats, w.centroids);
}

std::vector<BrightTarget> FeatureDetectors::bright_targets(
    const body::ImageRGB& image, const std::vector<std::uint8_t>* field_mask) {
  if (image.empty()) return {};
  check_image(image, field_mask, "bright targets");
  Impl& w = *impl_;
  cv::cvtColor(wrap(image), w.hsv, cv::COLOR_RGB2HSV);
  return bright_from(options_, whole(w.hsv), w.hsv,
                     wrap_mask(field_mask, image.width, image.height), w.scratch, w.mask, w.labels,
                     w.stats, w.centroids);
}

std::vector<EdgeShape> FeatureDetectors::edge_shapes(const body::ImageRGB& image,
                                                     const std::vector<std::uint8_t>* field_mask) {
  if (image.empty()) return {};
  check_image(image, field_mask, "edge shapes");
  Impl& w = *impl_;
  cv::cvtColor(wrap(image), w.grey, cv::COLOR_RGB2GRAY);
  return edges_from(options_, whole(w.grey), w.grey,
                    wrap_mask(field_mask, image.width, image.height), w.edges, w.rim_of, w.rim_free,
                    w.scratch);
}

std::vector<MotionTarget> FeatureDetectors::motion_targets(
    const body::ImageRGB& previous, const body::ImageRGB& current,
    const std::vector<std::uint8_t>* field_mask) {
  if (previous.empty() || current.empty()) return {};
  check_image(previous, nullptr, "motion targets");
  check_image(current, field_mask, "motion targets");
  ONTOGENY_CHECK(previous.width == current.width && previous.height == current.height,
                 "motion targets: consecutive frames differ in size ({}x{}, then {}x{})",
                 previous.width, previous.height, current.width, current.height);
  Impl& w = *impl_;
  return motion_from(options_, whole(wrap(current)), wrap(previous), wrap(current),
                     wrap_mask(field_mask, current.width, current.height), w.diff, w.merged,
                     w.labels, w.stats, w.centroids);
}

}  // namespace ontogeny::perception
