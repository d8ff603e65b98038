#include "learning/proto_objects/feature_maps.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "core/exact_json.h"

namespace ontogeny::learning::proto_objects {
namespace {

constexpr double kMaxArea = 100.0;
constexpr double kFullCircleDeg = 360.0;
constexpr double kOpenCvHuePeriod = 180.0;
constexpr double kByte = 255.0;

// The dimensions and circular periods of each map, in FeatureKind order.
struct MapShape {
  const char* name;
  int dimensions;
  std::vector<double> periods;
};
const std::array<MapShape, kFeatureKinds>& shapes() {
  static const std::array<MapShape, kFeatureKinds> s = {{
      {"motion", 2, {0.0, kFullCircleDeg}},
      {"brightness", 2, {}},
      {"colour", 3, {kOpenCvHuePeriod, 0.0, 0.0}},
      {"edges", 3, {}},
  }};
  return s;
}

std::size_t index(FeatureKind kind) { return static_cast<std::size_t>(kind); }

}  // namespace

const char* feature_kind_name(FeatureKind kind) { return shapes().at(index(kind)).name; }

std::string FeatureMapOptions::validate() const {
  for (int k = 0; k < kFeatureKinds; ++k) {
    const double r = radius[static_cast<std::size_t>(k)];
    if (!(r > 0.0 && std::isfinite(r))) {
      return fmt::format("FeatureMapOptions: radius of the {} map must be > 0, got {}",
                         shapes()[static_cast<std::size_t>(k)].name, r);
    }
  }
  if (!(area_reference_px >= 0.0 && std::isfinite(area_reference_px))) {
    return fmt::format("FeatureMapOptions: area_reference_px must be >= 0, got {}",
                       area_reference_px);
  }
  if (!(edge_max > 0.0 && std::isfinite(edge_max))) {
    return fmt::format("FeatureMapOptions: edge_max must be > 0, got {}", edge_max);
  }
  return "";
}

std::vector<FeatureObservation> to_observations(const perception::Features& features,
                                                int image_width, int image_height,
                                                const FeatureMapOptions& options) {
  ONTOGENY_CHECK(image_width > 0 && image_height > 0, "to_observations: image {}x{}", image_width,
                 image_height);
  const double reference = options.area_reference_px > 0.0
                               ? options.area_reference_px
                               : static_cast<double>(image_width) * image_height;
  auto area = [&](double area_px) { return std::min(kMaxArea, kMaxArea * area_px / reference); };
  auto edge = [&](double px) { return std::min(options.edge_max, px); };

  std::vector<FeatureObservation> out;
  for (const auto& m : features.motion) {
    if (m.direction.isZero()) continue;  // no shift measured: no direction to map
    double direction = std::atan2(m.direction.y(), m.direction.x()) * 180.0 / M_PI;
    if (direction < 0.0) direction += kFullCircleDeg;
    out.push_back({FeatureKind::kMotion, Eigen::Vector2d(area(m.area_px), direction), m.retina_px});
  }
  for (const auto& b : features.bright) {
    out.push_back({FeatureKind::kBrightness, Eigen::Vector2d(b.mean_value * kByte, area(b.area_px)),
                   b.retina_px});
  }
  for (const auto& c : features.colour) {
    out.push_back(
        {FeatureKind::kColour,
         Eigen::Vector3d(c.mean_hue_deg / 2.0, c.mean_saturation * kByte, area(c.area_px)),
         c.retina_px});
  }
  for (const auto& e : features.edges) {
    out.push_back(
        {FeatureKind::kEdges,
         Eigen::Vector3d(edge(e.perimeter_px), edge(e.horizontal_px), edge(e.vertical_px)),
         e.retina_px});
  }
  return out;
}

FeatureMaps::FeatureMaps(FeatureMapOptions options) : options_(options) {
  const std::string problem = options_.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
  for (int k = 0; k < kFeatureKinds; ++k) {
    const MapShape& s = shapes()[static_cast<std::size_t>(k)];
    maps_.emplace_back(s.name, s.dimensions, options_.radius[static_cast<std::size_t>(k)],
                       s.periods);
  }
}

void FeatureMaps::check_observation(const FeatureObservation& o) const {
  ONTOGENY_CHECK(o.coordinates.size() == maps_.at(index(o.kind)).dimensions(),
                 "FeatureMaps: a {} observation needs {} coordinates, got {}",
                 feature_kind_name(o.kind), maps_.at(index(o.kind)).dimensions(),
                 o.coordinates.size());
  ONTOGENY_CHECK(o.retina_px.allFinite(), "FeatureMaps: a retina position is not finite");
}

DetectedFeature FeatureMaps::learn(const FeatureObservation& o) {
  check_observation(o);
  const auto a = maps_[index(o.kind)].activate(o.coordinates);
  return {{o.kind, a.field}, o.retina_px};
}

std::optional<DetectedFeature> FeatureMaps::recognise(const FeatureObservation& o) const {
  check_observation(o);
  const auto field = maps_[index(o.kind)].find(o.coordinates);
  if (!field) return std::nullopt;
  return DetectedFeature{{o.kind, *field}, o.retina_px};
}

std::vector<DetectedFeature> FeatureMaps::learn_all(const std::vector<FeatureObservation>& obs) {
  std::vector<DetectedFeature> out;
  out.reserve(obs.size());
  for (const auto& o : obs) out.push_back(learn(o));
  return out;
}

std::vector<DetectedFeature> FeatureMaps::recognise_all(
    const std::vector<FeatureObservation>& obs) const {
  std::vector<DetectedFeature> out;
  for (const auto& o : obs) {
    if (auto d = recognise(o)) out.push_back(*d);
  }
  return out;
}

const core::SparseFieldMap& FeatureMaps::map(FeatureKind kind) const {
  return maps_.at(index(kind));
}

int FeatureMaps::size() const {
  int n = 0;
  for (const auto& m : maps_) n += m.size();
  return n;
}

nlohmann::json FeatureMaps::state_json() const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& m : maps_) out[m.name()] = m.to_json();
  return out;
}

void FeatureMaps::restore_state(const nlohmann::json& j) {
  std::vector<core::SparseFieldMap> maps;
  for (const auto& mine : maps_) {
    const nlohmann::json& saved =
        core::json_member(j, mine.name().c_str(), "FeatureMaps::restore_state");
    core::SparseFieldMap map = core::SparseFieldMap::from_json(saved);
    // The shape comes from the options and the table above, never from the checkpoint.
    ONTOGENY_CHECK(map.name() == mine.name() && map.dimensions() == mine.dimensions() &&
                       map.radius() == mine.radius() &&
                       saved["periods"] == mine.to_json()["periods"],
                   "FeatureMaps::restore_state: the {} map has another shape or radius ({})",
                   mine.name(), map.radius());
    maps.push_back(std::move(map));
  }
  maps_ = std::move(maps);
}

}  // namespace ontogeny::learning::proto_objects
