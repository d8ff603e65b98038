#include "learning/scaffolding/handle_classifier.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>

#include "core/check.h"
#include "core/profile.h"

namespace ontogeny::learning::scaffolding {
namespace {

using Cell = std::array<std::int64_t, 3>;

Cell cell_of(const Eigen::Vector3d& p, double size) {
  return {static_cast<std::int64_t>(std::floor(p.x() / size)),
          static_cast<std::int64_t>(std::floor(p.y() / size)),
          static_cast<std::int64_t>(std::floor(p.z() / size))};
}

// Points hashed into cubes of side `size`; neighbours within `size` of a point lie in its cube
// or the 26 around it.
class SpatialHash {
 public:
  SpatialHash(const Points& points, double size) : size_(size) {
    for (int i = 0; i < static_cast<int>(points.size()); ++i) {
      cells_[key(cell_of(points[i], size))].push_back(i);
    }
  }
  // Calls f(j) for every point j in the 27 cubes around p.
  template <typename F>
  void for_each_near(const Eigen::Vector3d& p, F&& f) const {
    const Cell c = cell_of(p, size_);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == cells_.end()) continue;
          for (int j : it->second) f(j);
        }
      }
    }
  }

 private:
  // 21 bits per axis: unique for clouds within +-10^6 cells (kilometres at centimetre cells).
  static std::int64_t key(const Cell& c) {
    constexpr std::int64_t kMask = (std::int64_t{1} << 21) - 1;
    return ((c[0] & kMask) << 42) | ((c[1] & kMask) << 21) | (c[2] & kMask);
  }
  double size_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

std::vector<double> normalised(const std::vector<double>& counts) {
  const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
  std::vector<double> p(counts.size(), 0.0);
  if (total <= 0.0) return p;
  for (std::size_t i = 0; i < counts.size(); ++i) p[i] = counts[i] / total;
  return p;
}

std::vector<double> cumulative(const std::vector<double>& p) {
  std::vector<double> F(p.size());
  std::partial_sum(p.begin(), p.end(), F.begin());
  return F;
}

// The cumulative-distribution test's distance from the reference F_ref to F_v, evaluated at the
// bin edges s = 0, 1/bins, ..., (bins-1)/bins (the max runs over s < 1).
double cdf_distance(const std::vector<double>& F_ref, const std::vector<double>& F_v,
                    CdfTest test) {
  double best = 0.0;  // s = 0: both CDFs are 0
  for (std::size_t k = 0; k + 1 < F_ref.size(); ++k) {
    const double d = F_ref[k] - F_v[k];
    best = std::max(best, test == CdfTest::kKolmogorovSmirnov ? std::abs(d) : d);
  }
  return best;
}

void check_points(const Points& points, const char* who) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    ONTOGENY_CHECK(points[i].allFinite(), "{}: point {} is not finite", who, i);
  }
}

}  // namespace

// --- voxels -----------------------------------------------------------------------------------

VoxelCloud voxelize(const Points& points, double size) {
  ONTOGENY_CHECK(size > 0.0 && std::isfinite(size), "voxelize: size must be > 0, got {}", size);
  check_points(points, "voxelize");
  // Ordered map: voxels come out sorted by cell, independent of the point order.
  std::map<Cell, int> index;
  std::vector<Cell> cells(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    cells[i] = cell_of(points[i], size);
    index.emplace(cells[i], 0);
  }
  VoxelCloud out;
  out.size = size;
  int k = 0;
  for (auto& [cell, i] : index) {
    i = k++;
    out.centres.emplace_back((cell[0] + 0.5) * size, (cell[1] + 0.5) * size,
                             (cell[2] + 0.5) * size);
  }
  out.voxel_of.reserve(points.size());
  for (const Cell& c : cells) out.voxel_of.push_back(index.at(c));
  return out;
}

std::vector<bool> voxel_labels(const VoxelCloud& voxels, const std::vector<bool>& point_marked) {
  ONTOGENY_CHECK(point_marked.size() == voxels.voxel_of.size(),
                 "voxel_labels: {} labels for {} points", point_marked.size(),
                 voxels.voxel_of.size());
  std::vector<bool> marked(voxels.centres.size(), false);
  for (std::size_t i = 0; i < point_marked.size(); ++i) {
    if (point_marked[i]) marked[static_cast<std::size_t>(voxels.voxel_of[i])] = true;
  }
  return marked;
}

// --- distance histograms ----------------------------------------------------------------------

std::vector<std::vector<int>> neighbour_distance_counts(const Points& voxels, double delta,
                                                        int bins) {
  const SpatialHash hash(voxels, delta);
  std::vector<std::vector<int>> counts(voxels.size(), std::vector<int>(bins, 0));
  for (int i = 0; i < static_cast<int>(voxels.size()); ++i) {
    hash.for_each_near(voxels[i], [&](int j) {
      if (j == i) return;
      const double d = (voxels[i] - voxels[j]).norm();
      if (d >= delta) return;
      ++counts[i][std::min(bins - 1, static_cast<int>(d / delta * bins))];
    });
  }
  return counts;
}

std::string HandleClassifierOptions::validate() const {
  if (!(delta > 0.0) || !std::isfinite(delta)) {
    return fmt::format("HandleClassifierOptions: delta must be > 0 metres, got {}", delta);
  }
  if (bins < 2) return fmt::format("HandleClassifierOptions: bins must be >= 2, got {}", bins);
  if (!(pool_radius >= 0.0) || !std::isfinite(pool_radius)) {
    return fmt::format("HandleClassifierOptions: pool_radius must be >= 0 metres, got {}",
                       pool_radius);
  }
  if (min_neighbours < 1) {
    return fmt::format("HandleClassifierOptions: min_neighbours must be >= 1, got {}",
                       min_neighbours);
  }
  return "";
}

HandleClassifier::HandleClassifier(HandleClassifierOptions options) : options_(options) {
  const std::string problem = options_.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
  handle_counts_.assign(static_cast<std::size_t>(options_.bins), 0.0);
  body_counts_ = handle_counts_;
}

void HandleClassifier::add_interaction(const LabelledObject& object) {
  const core::ProfileScope scope(core::ProfileSection::kLearner);
  ONTOGENY_CHECK(object.handle.size() == object.voxels.size(),
                 "HandleClassifier::add_interaction: {} labels for {} voxels", object.handle.size(),
                 object.voxels.size());
  ONTOGENY_CHECK(object.truncated.empty() || object.truncated.size() == object.voxels.size(),
                 "HandleClassifier::add_interaction: {} truncation flags for {} voxels",
                 object.truncated.size(), object.voxels.size());
  check_points(object.voxels, "HandleClassifier::add_interaction");
  // Omega_H and Omega_B of this interaction: every voxel's distances to the object (eq. 2).
  const auto counts = neighbour_distance_counts(object.voxels, options_.delta, options_.bins);
  std::vector<double> h(static_cast<std::size_t>(options_.bins), 0.0), b = h;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (!object.truncated.empty() && object.truncated[i]) continue;
    std::vector<double>& into = object.handle[i] ? h : b;
    for (int k = 0; k < options_.bins; ++k) into[k] += counts[i][k];
  }
  for (int k = 0; k < options_.bins; ++k) {
    handle_counts_[k] += h[k];
    body_counts_[k] += b[k];
  }
  interaction_handle_.push_back(normalised(h));
  interaction_body_.push_back(normalised(b));
}

bool HandleClassifier::trained() const {
  const auto any = [](const std::vector<double>& c) {
    return std::any_of(c.begin(), c.end(), [](double v) { return v > 0.0; });
  };
  return any(handle_counts_) && any(body_counts_);
}

std::vector<double> HandleClassifier::p_handle() const { return normalised(handle_counts_); }
std::vector<double> HandleClassifier::p_body() const { return normalised(body_counts_); }

const std::vector<double>& HandleClassifier::interaction_handle_histogram(int i) const {
  return interaction_handle_.at(static_cast<std::size_t>(i));
}
const std::vector<double>& HandleClassifier::interaction_body_histogram(int i) const {
  return interaction_body_.at(static_cast<std::size_t>(i));
}

std::vector<double> HandleClassifier::voxel_histogram(const Points& voxels, int index) const {
  ONTOGENY_CHECK(index >= 0 && index < static_cast<int>(voxels.size()),
                 "HandleClassifier::voxel_histogram: index {} outside the {} voxels", index,
                 voxels.size());
  std::vector<double> c(static_cast<std::size_t>(options_.bins), 0.0);
  for (int j = 0; j < static_cast<int>(voxels.size()); ++j) {
    if (j == index) continue;
    const double d = (voxels[index] - voxels[j]).norm();
    if (d < options_.delta) {
      ++c[std::min(options_.bins - 1, static_cast<int>(d / options_.delta * options_.bins))];
    }
  }
  return normalised(c);
}

std::vector<VoxelDecision> HandleClassifier::classify(const Points& voxels,
                                                     const std::vector<bool>& truncated) const {
  const core::ProfileScope scope(core::ProfileSection::kLearner);
  ONTOGENY_CHECK(trained(), "HandleClassifier::classify: no handle and body distances learned yet");
  ONTOGENY_CHECK(truncated.empty() || truncated.size() == voxels.size(),
                 "HandleClassifier::classify: {} truncation flags for {} voxels", truncated.size(),
                 voxels.size());
  check_points(voxels, "HandleClassifier::classify");
  const auto barred = [&](std::size_t i) { return !truncated.empty() && truncated[i]; };
  const std::vector<double> F_H = cumulative(p_handle());
  const std::vector<double> F_B = cumulative(p_body());
  auto counts = neighbour_distance_counts(voxels, options_.delta, options_.bins);
  if (options_.pool_radius > 0.0) {
    // Each voxel's histogram pooled with those of the voxels around it (sums of counts).
    const SpatialHash hash(voxels, options_.pool_radius);
    std::vector<std::vector<int>> pooled(voxels.size(), std::vector<int>(options_.bins, 0));
    for (int i = 0; i < static_cast<int>(voxels.size()); ++i) {
      hash.for_each_near(voxels[i], [&](int j) {
        if (barred(j) || (voxels[i] - voxels[j]).norm() > options_.pool_radius) return;
        for (int k = 0; k < options_.bins; ++k) pooled[i][k] += counts[j][k];
      });
    }
    counts = std::move(pooled);
  }
  std::vector<VoxelDecision> out(voxels.size());
  std::vector<double> c(static_cast<std::size_t>(options_.bins));
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    VoxelDecision& d = out[i];
    d.barred = barred(i);
    if (d.barred) continue;
    d.neighbours = std::accumulate(counts[i].begin(), counts[i].end(), 0);
    if (d.neighbours < options_.min_neighbours) continue;  // too sparse to judge: body
    std::copy(counts[i].begin(), counts[i].end(), c.begin());
    const std::vector<double> F_v = cumulative(normalised(c));
    d.to_handle = cdf_distance(F_H, F_v, options_.test);
    d.to_body = cdf_distance(F_B, F_v, options_.test);
    d.handle = d.to_handle < d.to_body;
  }
  return out;
}

std::vector<bool> HandleClassifier::handle_labels(const Points& voxels,
                                                  const std::vector<bool>& truncated) const {
  const std::vector<VoxelDecision> d = classify(voxels, truncated);
  std::vector<bool> labels(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) labels[i] = d[i].handle;
  return labels;
}

// --- scoring ----------------------------------------------------------------------------------

double LabelScore::precision() const {
  const int called = true_positive + false_positive;
  return called == 0 ? 1.0 : static_cast<double>(true_positive) / called;
}

double LabelScore::recall() const {
  const int present = true_positive + false_negative;
  return present == 0 ? 1.0 : static_cast<double>(true_positive) / present;
}

double LabelScore::false_fraction() const {
  const int all = true_positive + false_positive + false_negative + true_negative;
  return all == 0 ? 0.0 : static_cast<double>(false_positive) / all;
}

LabelScore score_labels(const std::vector<bool>& predicted, const std::vector<bool>& truth) {
  ONTOGENY_CHECK(predicted.size() == truth.size(),
                 "score_labels: {} predictions for {} true labels", predicted.size(), truth.size());
  LabelScore s;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (predicted[i] && truth[i]) ++s.true_positive;
    if (predicted[i] && !truth[i]) ++s.false_positive;
    if (!predicted[i] && truth[i]) ++s.false_negative;
    if (!predicted[i] && !truth[i]) ++s.true_negative;
  }
  return s;
}

// --- regions and the lookup table -------------------------------------------------------------

std::vector<std::vector<int>> marked_regions(const Points& voxels, const std::vector<bool>& marked,
                                             double link) {
  ONTOGENY_CHECK(marked.size() == voxels.size(), "marked_regions: {} labels for {} voxels",
                 marked.size(), voxels.size());
  ONTOGENY_CHECK(link > 0.0, "marked_regions: link must be > 0, got {}", link);
  // Union-find over the marked voxels, linked through the spatial hash.
  std::vector<int> idx;
  Points pts;
  for (int i = 0; i < static_cast<int>(voxels.size()); ++i) {
    if (marked[i]) {
      idx.push_back(i);
      pts.push_back(voxels[i]);
    }
  }
  std::vector<int> parent(pts.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  const SpatialHash hash(pts, link);
  for (int a = 0; a < static_cast<int>(pts.size()); ++a) {
    hash.for_each_near(pts[a], [&](int b) {
      if (b <= a || (pts[a] - pts[b]).norm() > link) return;
      const int ra = find(a), rb = find(b);
      if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
    });
  }
  std::map<int, std::vector<int>> groups;  // by root: the smallest member, so ordered by first
  for (int a = 0; a < static_cast<int>(pts.size()); ++a) groups[find(a)].push_back(idx[a]);
  std::vector<std::vector<int>> regions;
  for (auto& [root, members] : groups) regions.push_back(std::move(members));
  std::stable_sort(regions.begin(), regions.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return regions;
}

std::optional<Eigen::Vector3d> largest_region_offset(const Points& voxels,
                                                     const std::vector<bool>& marked, double link) {
  const auto regions = marked_regions(voxels, marked, link);
  if (regions.empty()) return std::nullopt;
  Eigen::Vector3d object = Eigen::Vector3d::Zero(), region = Eigen::Vector3d::Zero();
  for (const auto& v : voxels) object += v;
  object /= static_cast<double>(voxels.size());
  for (int i : regions.front()) region += voxels[i];
  region /= static_cast<double>(regions.front().size());
  return region - object;
}

double angle_between_azimuths(double a, double b) {
  const double d = std::remainder(a - b, 2.0 * M_PI);  // in [-pi, pi]
  return std::abs(d);
}

void GraspLookupTable::add(const Eigen::Vector3d& offset, ArmTrajectory trajectory) {
  ONTOGENY_CHECK(offset.allFinite(), "GraspLookupTable::add: offset not finite");
  offsets_.push_back(offset);
  trajectories_.push_back(std::move(trajectory));
}

std::optional<LookupMatch> GraspLookupTable::nearest(const Eigen::Vector3d& offset) const {
  if (offsets_.empty()) return std::nullopt;
  const auto distance = [&](const Eigen::Vector3d& stored) {
    if (key_ == LookupKey::kRelativePosition) return (stored - offset).norm();
    return angle_between_azimuths(std::atan2(stored.y(), stored.x()),
                                  std::atan2(offset.y(), offset.x()));
  };
  LookupMatch best{0, distance(offsets_[0])};
  for (int i = 1; i < size(); ++i) {
    const double d = distance(offsets_[i]);
    if (d < best.distance) best = {i, d};
  }
  return best;
}

}  // namespace ontogeny::learning::scaffolding
