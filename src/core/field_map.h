#pragma once
// Receptive-field maps: the memory structure shared by all of Ontogeny's learners.
//
// A map holds fields, each a patch of an N-dimensional input space with a centre and a radius
// (paper 001, Sec. 3.1.1, Fig. 3; paper 000 uses the same structure in 3-D and 4-D). A field has
// two channels: its sensory centre, and the motor value it outputs once learned. A stimulus
// activates every field whose radius covers it, more strongly the nearer the centre.
//
// Coordinates. Each map has its own "map units": for a grid, each input dimension is rescaled so
// that neighbouring field centres are one unit apart (paper 001 eq. 1-2 reduce every input to the
// range [0..19] for a 20x20 map); for a polar retina map, map units are the input units
// themselves. Callers pass raw input values; the map does the scaling.

#include <Eigen/Core>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ontogeny::core {

struct Field {
  Eigen::VectorXd centre;  // map units
  double radius = 0.0;     // map units
  Eigen::VectorXd motor;   // motor channel; meaningful only once `learned`
  bool learned = false;
  int uses = 0;  // times the motor value was written; lets learners refine estimates
};

// One field's response to a stimulus: 1 at the centre, falling linearly to 0 at the radius.
struct Activation {
  int field = -1;
  double strength = 0.0;
  double distance = 0.0;  // map units
};

class FieldMap {
 public:
  // A regular grid over the box [lower, upper] with counts[i] fields along dimension i; every
  // field has radius `radius_cells` (in cells: 1.0 reaches the neighbouring centres).
  static FieldMap grid(std::string name, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                       const std::vector<int>& counts, double radius_cells);

  // A retina-like polar layout in 2-D: `rings` x `sectors` fields centred on the origin out to
  // `max_radius` (input units). Ring radii grow quadratically, so fields crowd the centre and
  // thin out and grow toward the periphery (paper 001 Sec. 3.1.3: boundary fields are larger and
  // make coarser saccades; central fields are small and accurate).
  static FieldMap polar(std::string name, double max_radius, int rings, int sectors,
                        double overlap = 1.2);

  const std::string& name() const { return name_; }
  int dimensions() const { return static_cast<int>(lower_.size()); }
  // The number of fields the map can hold (paper 001: "capacity", 400 for a 20x20 map).
  int capacity() const { return static_cast<int>(fields_.size()); }
  int learned_count() const;

  const Field& field(int index) const { return fields_.at(static_cast<std::size_t>(index)); }
  const std::vector<Field>& fields() const { return fields_; }

  // Writes a field's motor channel and marks it learned.
  void set_motor(int index, const Eigen::VectorXd& motor);
  void clear_learning();

  Eigen::VectorXd to_map_units(const Eigen::VectorXd& raw) const;
  Eigen::VectorXd to_raw_units(const Eigen::VectorXd& map_units) const;
  // Scale of one map unit in raw units, per dimension.
  const Eigen::VectorXd& unit() const { return unit_; }

  // Fields whose radius covers `raw`, strongest first.
  std::vector<Activation> covering(const Eigen::VectorXd& raw) const;
  // The field whose centre is nearest `raw` (always exists).
  int nearest(const Eigen::VectorXd& raw) const;
  // Fields whose centres lie inside the axis-aligned box [lower, upper] (raw units).
  std::vector<int> centres_in_box(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) const;

  // What learning wrote into the fields (motor, learned, uses; exact, core/exact_json.h), and
  // back onto a map of the same layout: the layout is the map's options, not its state. A
  // document of another shape, or of another capacity, is a failed check (core::InternalError).
  nlohmann::json learned_to_json() const;
  void restore_learned(const nlohmann::json& j);

 private:
  FieldMap(std::string name, Eigen::VectorXd lower, Eigen::VectorXd unit);
  void check_dims(const Eigen::VectorXd& v, const char* what) const;

  std::string name_;
  Eigen::VectorXd lower_;  // raw value of map-unit 0
  Eigen::VectorXd unit_;   // raw size of one map unit
  std::vector<Field> fields_;
};

// Links between fields of two maps (paper 001 Sec. 3.1.6): a source field may link to several
// target fields. Each link carries the motor value it delivers to its target.
struct Link {
  int from = -1;
  int to = -1;
  Eigen::VectorXd motor;
};

enum class LinkKind {
  kNew,       // the source field had no links before
  kMultiple,  // the source field had links, none to this target
  kExisting,  // this link was already there; nothing added
};

class LinkSet {
 public:
  explicit LinkSet(int source_capacity);
  // Room for links from sources 0..count-1 (a growing source map, core/sparse_field_map.h).
  void ensure_sources(int count);
  // {"sources": n, "links": [{"from", "to", "motor": [...]}], "new", "multiple"} (motor values
  // exact, core/exact_json.h), and back: from_json re-adds the links in order, so links(),
  // links_from() and the counts come back as they were. A document of another shape, a link from
  // a source beyond "sources", a repeated link or counts that disagree with the links are a
  // failed check (core::InternalError).
  nlohmann::json to_json() const;
  static LinkSet from_json(const nlohmann::json& j);

  LinkKind add(int from, int to, const Eigen::VectorXd& motor);
  bool linked(int from, int to) const;
  // Indices into links() of the links leaving `from`.
  const std::vector<int>& links_from(int from) const;
  const std::vector<Link>& links() const { return links_; }
  int size() const { return static_cast<int>(links_.size()); }
  int linked_source_count() const;
  int new_count() const { return new_count_; }
  int multiple_count() const { return multiple_count_; }

 private:
  std::vector<Link> links_;
  std::vector<std::vector<int>> by_source_;
  int new_count_ = 0;
  int multiple_count_ = 0;
};

// Paper 001 eq. (13): the motor value of several activated fields is their strength-weighted
// mean. Nothing to merge, motor values of different sizes or weights that sum to zero are a failed
// check (core::InternalError).
struct WeightedMotor {
  double weight = 0.0;
  Eigen::VectorXd motor;
};
Eigen::VectorXd merge_motor(const std::vector<WeightedMotor>& values);

// Eq. (13) across links (paper 001 Sec. 3.1.6): each activated source field invokes the target
// fields it links to, and the motor value is the mean of those targets' motor values, each weighted
// by the strength of the source field that invoked it (a target invoked twice counts twice).
// Unlearned targets take no part; nullopt if no learned target is invoked.
std::optional<Eigen::VectorXd> merge_linked_motor(const std::vector<Activation>& sources,
                                                  const LinkSet& links, const FieldMap& targets);

// The same merge, corrected to first order: each motor value also carries the sensory position it
// was learned at, and a weighted least-squares affine fit motor ~ a + B (position - at) returns a.
// Exact for motor values that depend affinely on position; the plain weighted mean is biased
// toward where the samples happen to lie. Falls back to merge_motor() when the positions do not
// span the space (fewer than dim + 1 samples, or nearly collinear ones), or when the fit would
// leave the samples' spread (the target lies outside them: extrapolation).
struct PlacedMotor {
  double weight = 0.0;
  Eigen::VectorXd position;
  Eigen::VectorXd motor;
};
Eigen::VectorXd merge_motor_local_linear(const std::vector<PlacedMotor>& values,
                                         const Eigen::VectorXd& at);

// A map whose fields each keep their best sample of a motor value: the value, the input position
// it was observed at (raw units) and an estimate of its error (lower is better; +inf when
// unlearned). A learner offers every sample it makes; a field keeps one only if it beats the one
// it has. Reading merges the learned fields near a position to first order with the positions
// their samples came from (merge_motor_local_linear), so a field's value is not applied unchanged
// across its whole patch. Paper 001's VM and paper 000's retina maps are of this kind.
class SampledFieldMap {
 public:
  explicit SampledFieldMap(FieldMap map);

  const FieldMap& map() const { return map_; }
  // Offers a sample to field `index`; kept, and the field learned, if `error` is below the
  // field's current estimate. Returns whether it was kept.
  bool offer(int index, const Eigen::VectorXd& position, const Eigen::VectorXd& motor,
             double error);
  // Evidence that a field's value is poorer than estimated: its error becomes at least `error`.
  void raise_error(int index, double error);
  double error(int index) const { return error_.at(static_cast<std::size_t>(index)); }
  const Eigen::VectorXd& sample_at(int index) const {
    return sample_at_.at(static_cast<std::size_t>(index));
  }

  // The merged motor value at `at` (raw units) of the learned fields whose sample lies within
  // `reach` times their radius of it (in map units), weighted 1 - distance / (reach radius) (eq.
  // 13); `use`, if given, picks which fields may take part. nullopt if none does.
  std::optional<Eigen::VectorXd> motor_near(const Eigen::VectorXd& at, double reach,
                                            const std::function<bool(int)>& use = {}) const;

  // The fields' learning, errors and samples (exact), and back onto a map of the same layout.
  nlohmann::json to_json() const;
  void restore(const nlohmann::json& j);

 private:
  FieldMap map_;
  std::vector<double> error_;
  std::vector<Eigen::VectorXd> sample_at_;
};

}  // namespace ontogeny::core
