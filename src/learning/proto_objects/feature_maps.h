#pragma once
// Paper 000's four feature maps (Sec. II-G; ../shared/specs/paper000-rest.md §4.8): the feature
// space in which proto-objects are built. Each detection of perception::FeatureDetectors becomes
// a point in one map; a feature (the abstraction that pairs and graphs are made of) is a field of
// that map, (kind, field index), learned where detections fall (core::SparseFieldMap).
//
//   map         coordinates (the paper's ranges)                          radius  circular
//   motion      normalised area 0-100, direction 0-360 deg                 20      direction 360
//   brightness  Value 0-255, normalised area 0-100                         25      none
//   colour      Hue 0-180 (OpenCV units), Saturation 0-255, area 0-100     25      hue 180
//   edges       hull perimeter, horizontal and vertical extent, 0-500 px   20      none
//
// Normalised area [R]: 100 * area_px / reference, clamped to 100, the reference being the image's
// area (the literal "normalised area 0-100": percent of the retina) unless area_reference_px > 0.
// A motion target with no measured shift (zero direction) gives no observation. Edge lengths are
// clamped to 500.

#include <Eigen/Core>
#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/sparse_field_map.h"
#include "perception/feature_detectors.h"

namespace ontogeny::learning::proto_objects {

enum class FeatureKind { kMotion = 0, kBrightness = 1, kColour = 2, kEdges = 3 };
inline constexpr int kFeatureKinds = 4;
const char* feature_kind_name(FeatureKind kind);  // "motion", "brightness", "colour", "edges"

// A feature: one field of one map. Ordered (kind, then field) so that feature sets sort.
struct FeatureId {
  FeatureKind kind = FeatureKind::kMotion;
  int field = -1;
  auto operator<=>(const FeatureId&) const = default;
};

// One detection in feature space, before it is mapped to a field.
struct FeatureObservation {
  FeatureKind kind = FeatureKind::kMotion;
  Eigen::VectorXd coordinates;  // the map's units, as in the table above
  Eigen::Vector2d retina_px;    // where it was seen (top-left origin)
};

// A detection mapped to its feature: the input of the pair tracker, one list per frame.
struct DetectedFeature {
  FeatureId feature;
  Eigen::Vector2d retina_px;
};

struct FeatureMapOptions {
  // The paper's radii, per map (motion, brightness, colour, edges).
  std::array<double, kFeatureKinds> radius = {20.0, 25.0, 25.0, 20.0};
  double area_reference_px = 0.0;  // 0: the image's area (percent of the retina)
  double edge_max = 500.0;         // the edges map's range
  std::string validate() const;    // "" or a message naming the field
};

// The detections of one frame as observations in feature space, in the order motion, brightness,
// colour, edges (each kind in the detectors' order). `image_width` x `image_height` is the
// image the features came from (for the normalised area); not positive is a failed check.
std::vector<FeatureObservation> to_observations(const perception::Features& features,
                                                int image_width, int image_height,
                                                const FeatureMapOptions& options = {});

// The four growing maps. learn() activates (or creates) a field per observation; recognise()
// only finds fields (a detection unlike any learned feature maps to nothing).
class FeatureMaps {
 public:
  // Options that fail validate() are a failed check (core::InternalError).
  explicit FeatureMaps(FeatureMapOptions options = {});

  DetectedFeature learn(const FeatureObservation& observation);
  std::optional<DetectedFeature> recognise(const FeatureObservation& observation) const;
  // Every observation of a frame; recognise_all drops those that match no field.
  std::vector<DetectedFeature> learn_all(const std::vector<FeatureObservation>& observations);
  std::vector<DetectedFeature> recognise_all(
      const std::vector<FeatureObservation>& observations) const;

  const core::SparseFieldMap& map(FeatureKind kind) const;
  int size() const;  // fields over all four maps
  const FeatureMapOptions& options() const { return options_; }

  // The four maps' fields for a checkpoint ({"motion": map, ...}, core::SparseFieldMap's JSON), and
  // back into FeatureMaps made with the same options. A document of another shape, or a map whose
  // dimension, radius or periods differ from this one's, is a failed check (core::InternalError)
  // that leaves the maps unchanged.
  nlohmann::json state_json() const;
  void restore_state(const nlohmann::json& j);

 private:
  void check_observation(const FeatureObservation& observation) const;

  FeatureMapOptions options_;
  std::vector<core::SparseFieldMap> maps_;  // indexed by FeatureKind
};

}  // namespace ontogeny::learning::proto_objects
