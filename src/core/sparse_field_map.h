#pragma once
// Maps that grow where experience falls (paper 000: "learn (or activate an already learned)"
// field; K_pop counts the K fields learned so far). Unlike core::FieldMap's fixed grids, a
// SparseFieldMap starts empty and creates a field wherever a stimulus finds none within reach.
//
// Every field has the map's one radius, in raw units; fields never move (the paper's fields have
// a fixed centre and radius). Distance is Euclidean over the dimensions, with the wrapped
// difference on circular ones (a period of 360 for a direction in degrees, 180 for OpenCV's hue).
// A new field is created only where no field lies within the radius, so centres are always more
// than one radius apart, and every stimulus ever activated lies within a radius of some centre.
// Search is linear in the fields: paper 000's maps hold hundreds (K_stop = 200).

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/field_map.h"

namespace ontogeny::core {

struct SparseField {
  Eigen::VectorXd centre;  // raw units
  int uses = 0;            // times activate() chose it, its creation included
};

class SparseFieldMap {
 public:
  // `periods`: empty (no circular dimension) or one per dimension, 0 for a linear one. A
  // dimension count below 1, a radius that is not positive and finite, or periods of another
  // count or negative are a failed check (core::InternalError).
  SparseFieldMap(std::string name, int dimensions, double radius, std::vector<double> periods = {});

  struct Activated {
    int field = -1;
    bool created = false;
  };
  // The nearest field if it lies within the radius (its uses counted), else a new field centred
  // on x.
  Activated activate(const Eigen::VectorXd& x);
  // The nearest field within the radius, without creating or counting; nullopt if none.
  std::optional<int> find(const Eigen::VectorXd& x) const;
  // Every field within the radius, strength 1 - d / r, strongest first (ties: lower index).
  std::vector<Activation> covering(const Eigen::VectorXd& x) const;
  // The map's distance (wrapped on circular dimensions).
  double distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;

  const std::string& name() const { return name_; }
  int dimensions() const { return dimensions_; }
  double radius() const { return radius_; }
  int size() const { return static_cast<int>(fields_.size()); }
  const SparseField& field(int i) const { return fields_.at(static_cast<std::size_t>(i)); }

  // {"name", "dimensions", "radius", "periods", "fields": [{"centre": [...], "uses": n}]}, and
  // back. A document that is not such a map is a failed check (core::InternalError).
  nlohmann::json to_json() const;
  static SparseFieldMap from_json(const nlohmann::json& j);

 private:
  void check_point(const Eigen::VectorXd& x, const char* what) const;

  std::string name_;
  int dimensions_;
  double radius_;
  std::vector<double> periods_;  // one per dimension, 0: linear
  std::vector<SparseField> fields_;
};

}  // namespace ontogeny::core
