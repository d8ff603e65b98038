#include "perception/range_image.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "core/check.h"
#include "core/profile.h"

namespace ontogeny::perception {
namespace {

std::string size_message(const char* channel, std::size_t expected, std::size_t found) {
  return "segment_range_image: " + std::string(channel) + " has " + std::to_string(found) +
         " values, expected " + std::to_string(expected);
}

// Union-find with path halving; the root is always the smallest index of its set.
struct DisjointSets {
  explicit DisjointSets(int n) : parent(static_cast<std::size_t>(n)) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<int> parent;
};

// Groups points closer than `link` (chains of them) with a spatial hash of cell `link`.
std::vector<int> euclidean_components(const std::vector<Eigen::Vector3d>& p, double link) {
  const int n = static_cast<int>(p.size());
  auto cell = [&](const Eigen::Vector3d& x) {
    return std::array<long long, 3>{static_cast<long long>(std::floor(x.x() / link)),
                                    static_cast<long long>(std::floor(x.y() / link)),
                                    static_cast<long long>(std::floor(x.z() / link))};
  };
  auto key = [](const std::array<long long, 3>& c) {
    constexpr long long kMask = (1LL << 21) - 1;
    return ((c[0] & kMask) << 42) | ((c[1] & kMask) << 21) | (c[2] & kMask);
  };
  std::unordered_map<long long, std::vector<int>> cells;
  for (int i = 0; i < n; ++i) cells[key(cell(p[i]))].push_back(i);
  DisjointSets sets(n);
  const double link2 = link * link;
  for (int i = 0; i < n; ++i) {
    const auto c = cell(p[i]);
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == cells.end()) continue;
          for (int j : it->second) {
            if (j > i && (p[i] - p[j]).squaredNorm() < link2) sets.join(i, j);
          }
        }
      }
    }
  }
  std::vector<int> root(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) root[i] = sets.find(i);
  return root;
}

// A filter over each object's pixels: out(u, v) from the depths of the same object's pixels in
// the window around (u, v) whose depth is within `edge_depth` of the centre's (the same surface:
// a handle in front of a mug's wall is not averaged into the wall, nor the wall into it).
template <typename Reduce>
std::vector<float> masked_filter(const std::vector<float>& depth, const std::vector<int>& label,
                                 int width, int height, int window, double edge_depth,
                                 Reduce&& reduce) {
  std::vector<float> out = depth;
  if (window <= 1) return out;
  const int r = window / 2;
  std::vector<std::pair<float, int>> values;  // depth, offset index into the kernel
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const int i = v * width + u;
      if (label[i] < 0) continue;
      values.clear();
      for (int dv = -r; dv <= r; ++dv) {
        for (int du = -r; du <= r; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu < 0 || vv < 0 || uu >= width || vv >= height) continue;
          const int j = vv * width + uu;
          if (label[j] == label[i] && std::abs(depth[j] - depth[i]) < edge_depth) {
            values.emplace_back(depth[j], (dv + r) * window + (du + r));
          }
        }
      }
      out[i] = reduce(values);
    }
  }
  return out;
}

}  // namespace

std::string RangeSegmentationOptions::validate() const {
  auto bad = [](const std::string& what) { return "RangeSegmentationOptions: " + what; };
  if (!(min_confidence >= 0.0f && min_confidence <= 1.0f)) {
    return bad("min_confidence must be in [0, 1], got " + std::to_string(min_confidence));
  }
  if (!(min_amplitude >= 0.0f && min_amplitude <= 1.0f)) {
    return bad("min_amplitude must be in [0, 1], got " + std::to_string(min_amplitude));
  }
  if (!region_of_interest.min().allFinite() || !region_of_interest.max().allFinite() ||
      !(region_of_interest.min().array() < region_of_interest.max().array()).all()) {
    return bad("region_of_interest must be a finite box with min < max on every axis");
  }
  if (!(link_distance > 0.0)) {
    return bad("link_distance must be > 0 metres, got " + std::to_string(link_distance));
  }
  if (boundary_width < 0) {
    return bad("boundary_width must be >= 0, got " + std::to_string(boundary_width));
  }
  if (median_window < 1 || median_window % 2 == 0) {
    return bad("median_window must be odd and >= 1, got " + std::to_string(median_window));
  }
  if (gaussian_window < 1 || gaussian_window % 2 == 0) {
    return bad("gaussian_window must be odd and >= 1, got " + std::to_string(gaussian_window));
  }
  if (!(edge_depth > 0.0)) {
    return bad("edge_depth must be > 0 metres, got " + std::to_string(edge_depth));
  }
  if (!(gaussian_sigma > 0.0)) {
    return bad("gaussian_sigma must be > 0, got " + std::to_string(gaussian_sigma));
  }
  if (min_pixels < 1) return bad("min_pixels must be >= 1, got " + std::to_string(min_pixels));
  return "";
}

Eigen::Vector3d back_project(const body::CameraIntrinsics& camera, double u, double v,
                             double depth) {
  return {(u + 0.5 - camera.cx) / camera.fx * depth, (v + 0.5 - camera.cy) / camera.fy * depth,
          depth};
}

RangeSegmentation segment_range_image(const RangeFrame& frame, const body::CameraIntrinsics& camera,
                                      const Eigen::Isometry3d& X_RC,
                                      const RangeSegmentationOptions& options) {
  const core::ProfileScope scope(core::ProfileSection::kDetectors);
  const std::string problem = options.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
  ONTOGENY_CHECK(camera.width > 0 && camera.height > 0 && camera.fx > 0 && camera.fy > 0,
                 "segment_range_image: camera intrinsics must be positive");
  RangeSegmentation out;
  const body::DepthImage& depth = frame.depth;
  if (depth.metres.empty()) return out;  // a dropped frame
  const int W = camera.width, H = camera.height;
  const auto n = static_cast<std::size_t>(W) * H;
  // A frame comes from the body's camera, never from a file: a wrong size is a bug.
  ONTOGENY_CHECK(depth.width == W && depth.height == H && depth.metres.size() == n, "{} ({}x{})",
                 size_message("depth", n, depth.metres.size()), W, H);
  ONTOGENY_CHECK(frame.confidence.empty() || frame.confidence.size() == n, "{}",
                 size_message("confidence", n, frame.confidence.size()));
  ONTOGENY_CHECK(frame.amplitude.empty() || frame.amplitude.size() == n, "{}",
                 size_message("amplitude", n, frame.amplitude.size()));

  // Steps 1-3: confidence, region of interest, dark pixels.
  std::vector<int> kept;  // pixel indices
  std::vector<Eigen::Vector3d> raw_R;
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const int i = v * W + u;
      const float z = depth.metres[i];
      if (!(z > 0.0f) || !std::isfinite(z)) {
        ++out.no_reading;
        continue;
      }
      if (!frame.confidence.empty() && frame.confidence[i] < options.min_confidence) {
        ++out.low_confidence;
        continue;
      }
      const Eigen::Vector3d p_R = X_RC * back_project(camera, u, v, z);
      if (!options.region_of_interest.contains(p_R)) {
        ++out.outside_roi;
        continue;
      }
      if (!frame.amplitude.empty() && frame.amplitude[i] < options.min_amplitude) {
        ++out.dark;
        continue;
      }
      kept.push_back(i);
      raw_R.push_back(p_R);
    }
  }

  // Step 4: connected components over 3D links; specks dropped. `label` holds a provisional
  // component id per pixel (-1: none).
  const std::vector<int> root = euclidean_components(raw_R, options.link_distance);
  std::unordered_map<int, int> root_size;
  for (int r : root) ++root_size[r];
  std::vector<int> label(n, -1);
  for (std::size_t k = 0; k < kept.size(); ++k) {
    if (root_size[root[k]] < options.min_pixels) {
      ++out.small_component;
      continue;
    }
    label[kept[k]] = root[k];
  }

  const std::vector<int> component = label;  // before boundary removal, for `extent`
  // Step 5: boundary removal, one 4-connected ring at a time.
  for (int ring = 0; ring < options.boundary_width; ++ring) {
    std::vector<int> next = label;
    for (int v = 0; v < H; ++v) {
      for (int u = 0; u < W; ++u) {
        const int i = v * W + u;
        if (label[i] < 0) continue;
        const bool rim = u == 0 || v == 0 || u == W - 1 || v == H - 1 || label[i - 1] != label[i] ||
                         label[i + 1] != label[i] || label[i - W] != label[i] ||
                         label[i + W] != label[i];
        if (rim) {
          next[i] = -1;
          ++out.boundary;
        }
      }
    }
    label = std::move(next);
  }

  // Step 6: median, then Gaussian, each over the object's own pixels in the window.
  std::vector<float> z(depth.metres.begin(), depth.metres.end());
  z = masked_filter(z, label, W, H, options.median_window, options.edge_depth, [](auto& values) {
    const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    if (values.size() % 2 == 1) return mid->first;
    const float upper = mid->first;
    const float lower = std::max_element(values.begin(), mid, [](const auto& a, const auto& b) {
                          return a.first < b.first;
                        })->first;
    return 0.5f * (lower + upper);
  });
  std::vector<double> kernel(static_cast<std::size_t>(options.gaussian_window) *
                             options.gaussian_window);
  const int r = options.gaussian_window / 2;
  for (int dv = -r; dv <= r; ++dv) {
    for (int du = -r; du <= r; ++du) {
      kernel[(dv + r) * options.gaussian_window + (du + r)] =
          std::exp(-(du * du + dv * dv) / (2.0 * options.gaussian_sigma * options.gaussian_sigma));
    }
  }
  z = masked_filter(z, label, W, H, options.gaussian_window, options.edge_depth,
                    [&](const auto& values) {
                      double sum = 0.0, weight = 0.0;
                      for (const auto& [d, k] : values) {
                        sum += kernel[k] * d;
                        weight += kernel[k];
                      }
                      return static_cast<float>(sum / weight);
                    });

  // Step 7: one cloud per component, in the robot frame; ordered largest first.
  std::unordered_map<int, std::size_t> index_of;
  std::vector<ObjectCloud> objects;
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const int i = v * W + u;
      if (label[i] < 0) continue;
      auto [it, added] = index_of.emplace(label[i], objects.size());
      if (added) objects.emplace_back();
      ObjectCloud& o = objects[it->second];
      o.points_R.push_back(X_RC * back_project(camera, u, v, z[i]));
      o.pixels.emplace_back(u, v);
    }
  }
  for (ObjectCloud& o : objects) {
    for (const auto& p : o.points_R) o.centroid_R += p;
    o.centroid_R /= static_cast<double>(o.points_R.size());
  }
  // Objects were created in order of their first pixel, so a stable sort keeps that as the tie.
  std::stable_sort(objects.begin(), objects.end(),
                   [](const ObjectCloud& a, const ObjectCloud& b) { return a.size() > b.size(); });
  out.labels.assign(n, -1);
  for (std::size_t k = 0; k < objects.size(); ++k) {
    for (const auto& px : objects[k].pixels) {
      out.labels[static_cast<std::size_t>(px.y()) * W + px.x()] = static_cast<int>(k);
    }
  }
  std::unordered_map<int, int> object_of_component;
  for (std::size_t i = 0; i < n; ++i) {
    if (out.labels[i] >= 0) object_of_component[component[i]] = out.labels[i];
  }
  out.extent.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const auto it = object_of_component.find(component[i]);
    if (component[i] >= 0 && it != object_of_component.end()) out.extent[i] = it->second;
  }
  out.objects = std::move(objects);
  return out;
}

}  // namespace ontogeny::perception
