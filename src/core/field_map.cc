#include "core/field_map.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/check.h"
#include "core/exact_json.h"

namespace ontogeny::core {

FieldMap::FieldMap(std::string name, Eigen::VectorXd lower, Eigen::VectorXd unit)
    : name_(std::move(name)), lower_(std::move(lower)), unit_(std::move(unit)) {}

FieldMap FieldMap::grid(std::string name, const Eigen::VectorXd& lower,
                        const Eigen::VectorXd& upper, const std::vector<int>& counts,
                        double radius_cells) {
  const auto dims = static_cast<std::size_t>(lower.size());
  ONTOGENY_CHECK(
      dims != 0 && static_cast<std::size_t>(upper.size()) == dims && counts.size() == dims,
      "FieldMap::grid({}): lower, upper and counts need the same non-zero dimension", name);
  ONTOGENY_CHECK(radius_cells > 0.0, "FieldMap::grid({}): radius must be > 0", name);
  Eigen::VectorXd unit(lower.size());
  for (std::size_t i = 0; i < dims; ++i) {
    const auto d = static_cast<Eigen::Index>(i);
    ONTOGENY_CHECK(counts[i] >= 1 && upper[d] > lower[d],
                   "FieldMap::grid({}): dimension {} needs count >= 1 and upper > lower", name, i);
    // Eq. 1-2: value in [lower, upper] maps to [0, count-1].
    unit[d] = counts[i] > 1 ? (upper[d] - lower[d]) / (counts[i] - 1) : (upper[d] - lower[d]);
  }
  FieldMap map(std::move(name), lower, unit);
  // Enumerate the grid with an odometer over the dimensions (dimension 0 fastest).
  std::vector<int> index(dims, 0);
  while (true) {
    Field f;
    f.centre.resize(lower.size());
    for (std::size_t i = 0; i < dims; ++i) f.centre[static_cast<Eigen::Index>(i)] = index[i];
    f.radius = radius_cells;
    map.fields_.push_back(std::move(f));
    std::size_t i = 0;
    while (i < dims && ++index[i] == counts[i]) index[i++] = 0;
    if (i == dims) break;
  }
  return map;
}

FieldMap FieldMap::polar(std::string name, double max_radius, int rings, int sectors,
                         double overlap) {
  ONTOGENY_CHECK(max_radius > 0.0 && rings >= 1 && sectors >= 1 && overlap > 0.0,
                 "FieldMap::polar({}): needs max_radius > 0, rings >= 1, sectors >= 1, overlap > 0",
                 name);
  FieldMap map(std::move(name), Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones());
  // Ring k sits at rho_k = R * ((k + 0.5) / rings)^2: quadratic growth toward the periphery.
  auto rho = [&](double k) { return max_radius * std::pow((k + 0.5) / rings, 2.0); };
  for (int k = 0; k < rings; ++k) {
    const double r = rho(k);
    const double radial_gap = rho(k + 0.5) - rho(k - 0.5);
    const double arc_gap = 2.0 * std::numbers::pi * r / sectors;
    // Half the larger gap reaches the midpoint to the neighbours; `overlap` > 1 closes the holes.
    const double radius = overlap * 0.5 * std::max(radial_gap, arc_gap) * std::sqrt(2.0);
    for (int s = 0; s < sectors; ++s) {
      // Stagger alternate rings by half a sector so the coverage has no radial seams.
      const double theta = 2.0 * std::numbers::pi * (s + 0.5 * (k % 2)) / sectors;
      Field f;
      f.centre = Eigen::Vector2d(r * std::cos(theta), r * std::sin(theta));
      f.radius = radius;
      map.fields_.push_back(std::move(f));
    }
  }
  return map;
}

int FieldMap::learned_count() const {
  return static_cast<int>(
      std::count_if(fields_.begin(), fields_.end(), [](const Field& f) { return f.learned; }));
}

void FieldMap::set_motor(int index, const Eigen::VectorXd& motor) {
  Field& f = fields_.at(static_cast<std::size_t>(index));
  f.motor = motor;
  f.learned = true;
  ++f.uses;
}

void FieldMap::clear_learning() {
  for (Field& f : fields_) {
    f.motor.resize(0);
    f.learned = false;
    f.uses = 0;
  }
}

void FieldMap::check_dims(const Eigen::VectorXd& v, const char* what) const {
  ONTOGENY_CHECK(v.size() == lower_.size(), "FieldMap({}): {} has dimension {}, expected {}", name_,
                 what, v.size(), lower_.size());
}

Eigen::VectorXd FieldMap::to_map_units(const Eigen::VectorXd& raw) const {
  check_dims(raw, "input");
  return (raw - lower_).cwiseQuotient(unit_);
}

Eigen::VectorXd FieldMap::to_raw_units(const Eigen::VectorXd& map_units) const {
  check_dims(map_units, "input");
  return lower_ + map_units.cwiseProduct(unit_);
}

std::vector<Activation> FieldMap::covering(const Eigen::VectorXd& raw) const {
  const Eigen::VectorXd p = to_map_units(raw);
  std::vector<Activation> out;
  for (int i = 0; i < capacity(); ++i) {
    const Field& f = fields_[static_cast<std::size_t>(i)];
    const double d = (p - f.centre).norm();
    if (d < f.radius) out.push_back({i, 1.0 - d / f.radius, d});
  }
  std::sort(out.begin(), out.end(), [](const Activation& a, const Activation& b) {
    return a.strength != b.strength ? a.strength > b.strength : a.field < b.field;
  });
  return out;
}

int FieldMap::nearest(const Eigen::VectorXd& raw) const {
  const Eigen::VectorXd p = to_map_units(raw);
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < capacity(); ++i) {
    const double d = (p - fields_[static_cast<std::size_t>(i)].centre).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

std::vector<int> FieldMap::centres_in_box(const Eigen::VectorXd& lower,
                                          const Eigen::VectorXd& upper) const {
  const Eigen::VectorXd lo = to_map_units(lower);
  const Eigen::VectorXd hi = to_map_units(upper);
  std::vector<int> out;
  for (int i = 0; i < capacity(); ++i) {
    const Eigen::VectorXd& c = fields_[static_cast<std::size_t>(i)].centre;
    if ((c.array() >= lo.array()).all() && (c.array() <= hi.array()).all()) out.push_back(i);
  }
  return out;
}

LinkSet::LinkSet(int source_capacity) : by_source_(static_cast<std::size_t>(source_capacity)) {}

void LinkSet::ensure_sources(int count) {
  if (count > static_cast<int>(by_source_.size()))
    by_source_.resize(static_cast<std::size_t>(count));
}

nlohmann::json LinkSet::to_json() const {
  nlohmann::json links = nlohmann::json::array();
  for (const Link& l : links_) {
    links.push_back({{"from", l.from}, {"to", l.to}, {"motor", exact_vector(l.motor)}});
  }
  return {{"sources", by_source_.size()},
          {"links", links},
          {"new", new_count_},
          {"multiple", multiple_count_}};
}

LinkSet LinkSet::from_json(const nlohmann::json& j) {
  constexpr const char* kWhat = "LinkSet::from_json";
  const int sources = json_int(json_member(j, "sources", kWhat), kWhat);
  ONTOGENY_CHECK(sources >= 0, "{}: {} sources", kWhat, sources);
  LinkSet set(sources);
  const nlohmann::json& links = json_member(j, "links", kWhat);
  ONTOGENY_CHECK(links.is_array(), "{}: 'links' is not an array", kWhat);
  for (const nlohmann::json& l : links) {
    const int from = json_int(json_member(l, "from", kWhat), kWhat);
    const int to = json_int(json_member(l, "to", kWhat), kWhat);
    ONTOGENY_CHECK(from >= 0 && from < sources && to >= 0, "{}: a link {} -> {} with {} sources",
                   kWhat, from, to, sources);
    // Re-adding in order rebuilds by_source_ and the counts exactly as add() made them.
    const LinkKind kind = set.add(from, to, exact_vector_from_json(json_member(l, "motor", kWhat)));
    ONTOGENY_CHECK(kind != LinkKind::kExisting, "{}: link {} -> {} twice", kWhat, from, to);
  }
  ONTOGENY_CHECK(json_int(json_member(j, "new", kWhat), kWhat) == set.new_count_ &&
                     json_int(json_member(j, "multiple", kWhat), kWhat) == set.multiple_count_,
                 "{}: 'new' and 'multiple' disagree with the links ({} and {})", kWhat,
                 set.new_count_, set.multiple_count_);
  return set;
}

LinkKind LinkSet::add(int from, int to, const Eigen::VectorXd& motor) {
  auto& mine = by_source_.at(static_cast<std::size_t>(from));
  if (linked(from, to)) return LinkKind::kExisting;
  const bool first = mine.empty();
  mine.push_back(static_cast<int>(links_.size()));
  links_.push_back({from, to, motor});
  if (first) {
    ++new_count_;
    return LinkKind::kNew;
  }
  ++multiple_count_;
  return LinkKind::kMultiple;
}

bool LinkSet::linked(int from, int to) const {
  for (int i : by_source_.at(static_cast<std::size_t>(from))) {
    if (links_[static_cast<std::size_t>(i)].to == to) return true;
  }
  return false;
}

const std::vector<int>& LinkSet::links_from(int from) const {
  return by_source_.at(static_cast<std::size_t>(from));
}

int LinkSet::linked_source_count() const {
  return static_cast<int>(std::count_if(by_source_.begin(), by_source_.end(),
                                        [](const std::vector<int>& v) { return !v.empty(); }));
}

Eigen::VectorXd merge_motor(const std::vector<WeightedMotor>& values) {
  ONTOGENY_CHECK(!values.empty(), "merge_motor: nothing to merge");
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(values.front().motor.size());
  double total = 0.0;
  for (const WeightedMotor& v : values) {
    ONTOGENY_CHECK(v.motor.size() == sum.size(),
                   "merge_motor: motor values of different dimensions");
    sum += v.weight * v.motor;
    total += v.weight;
  }
  ONTOGENY_CHECK(total > 0.0, "merge_motor: weights sum to zero");
  return sum / total;
}

std::optional<Eigen::VectorXd> merge_linked_motor(const std::vector<Activation>& sources,
                                                  const LinkSet& links, const FieldMap& targets) {
  std::vector<WeightedMotor> invoked;
  for (const Activation& source : sources) {
    for (int li : links.links_from(source.field)) {
      const Field& target = targets.field(links.links()[static_cast<std::size_t>(li)].to);
      if (target.learned && source.strength > 0.0) {
        invoked.push_back({source.strength, target.motor});
      }
    }
  }
  if (invoked.empty()) return std::nullopt;
  return merge_motor(invoked);
}

Eigen::VectorXd merge_motor_local_linear(const std::vector<PlacedMotor>& values,
                                         const Eigen::VectorXd& at) {
  std::vector<WeightedMotor> plain;
  plain.reserve(values.size());
  for (const PlacedMotor& v : values) plain.push_back({v.weight, v.motor});
  const Eigen::VectorXd mean = merge_motor(plain);  // also validates the inputs
  const auto n = static_cast<Eigen::Index>(values.size());
  const Eigen::Index dim = at.size();
  if (n < dim + 1) return mean;
  // Rows [1, p_i - at] scaled by sqrt(w_i); solve for [a; B^T] by weighted least squares.
  Eigen::MatrixXd X(n, dim + 1);
  Eigen::MatrixXd Y(n, mean.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    const PlacedMotor& v = values[static_cast<std::size_t>(i)];
    ONTOGENY_CHECK(v.position.size() == dim,
                   "merge_motor_local_linear: position of the wrong dimension");
    const double s = std::sqrt(std::max(v.weight, 0.0));
    X(i, 0) = s;
    X.row(i).tail(dim) = s * (v.position - at).transpose();
    Y.row(i) = s * v.motor.transpose();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(X, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  // Degenerate spread (all samples on a line, or one dominating): the fit would extrapolate wildly.
  if (sv.size() < dim + 1 || sv(sv.size() - 1) < 1e-2 * sv(0)) return mean;
  const Eigen::VectorXd fit = svd.solve(Y).row(0).transpose();
  // An affine fit may only interpolate: a value beyond the samples' own spread around their mean
  // means the target lies outside them and the fit extrapolates; keep the mean then.
  double spread = 0.0;
  for (const PlacedMotor& v : values) spread = std::max(spread, (v.motor - mean).norm());
  if ((fit - mean).norm() > spread) return mean;
  return fit;
}

SampledFieldMap::SampledFieldMap(FieldMap map)
    : map_(std::move(map)),
      error_(static_cast<std::size_t>(map_.capacity()), std::numeric_limits<double>::infinity()),
      sample_at_(static_cast<std::size_t>(map_.capacity()),
                 Eigen::VectorXd::Zero(map_.dimensions())) {}

bool SampledFieldMap::offer(int index, const Eigen::VectorXd& position,
                            const Eigen::VectorXd& motor, double error) {
  auto& best = error_.at(static_cast<std::size_t>(index));
  if (!(error < best)) return false;
  best = error;
  map_.set_motor(index, motor);
  sample_at_[static_cast<std::size_t>(index)] = position;
  return true;
}

void SampledFieldMap::raise_error(int index, double error) {
  auto& e = error_.at(static_cast<std::size_t>(index));
  e = std::max(e, error);
}

std::optional<Eigen::VectorXd> SampledFieldMap::motor_near(
    const Eigen::VectorXd& at, double reach, const std::function<bool(int)>& use) const {
  const Eigen::VectorXd at_units = map_.to_map_units(at);
  std::vector<PlacedMotor> values;
  for (int i = 0; i < map_.capacity(); ++i) {
    const Field& f = map_.field(i);
    if (!f.learned || (use && !use(i))) continue;
    const Eigen::VectorXd& p = sample_at_[static_cast<std::size_t>(i)];
    // Distances in map units, where the radii are.
    const double weight = 1.0 - (map_.to_map_units(p) - at_units).norm() / (reach * f.radius);
    if (weight > 0.0) values.push_back({weight, p, f.motor});
  }
  if (values.empty()) return std::nullopt;
  return merge_motor_local_linear(values, at);
}

nlohmann::json FieldMap::learned_to_json() const {
  nlohmann::json fields = nlohmann::json::array();
  for (const Field& f : fields_) {
    fields.push_back({{"motor", exact_vector(f.motor)}, {"learned", f.learned}, {"uses", f.uses}});
  }
  return {{"name", name_}, {"fields", fields}};
}

void FieldMap::restore_learned(const nlohmann::json& j) {
  constexpr const char* kWhat = "FieldMap::restore_learned";
  const nlohmann::json& name = json_member(j, "name", kWhat);
  ONTOGENY_CHECK(name == name_, "{}: a document of map {} for map '{}'", kWhat, name.dump(), name_);
  const nlohmann::json& fields = json_member(j, "fields", kWhat);
  ONTOGENY_CHECK(fields.is_array() && fields.size() == fields_.size(),
                 "{}: map '{}' holds {} fields, the document {}", kWhat, name_, fields_.size(),
                 fields.is_array() ? fields.size() : 0);
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    const nlohmann::json& f = fields[i];
    const nlohmann::json& learned = json_member(f, "learned", kWhat);
    ONTOGENY_CHECK(learned.is_boolean(), "{}: 'learned' is not a boolean", kWhat);
    fields_[i].motor = exact_vector_from_json(json_member(f, "motor", kWhat));
    fields_[i].learned = learned.get<bool>();
    fields_[i].uses = json_int(json_member(f, "uses", kWhat), kWhat);
  }
}

nlohmann::json SampledFieldMap::to_json() const {
  nlohmann::json errors = nlohmann::json::array(), samples = nlohmann::json::array();
  for (const double e : error_) errors.push_back(exact_number(e));
  for (const Eigen::VectorXd& a : sample_at_) samples.push_back(exact_vector(a));
  return {{"map", map_.learned_to_json()}, {"errors", errors}, {"samples", samples}};
}

void SampledFieldMap::restore(const nlohmann::json& j) {
  constexpr const char* kWhat = "SampledFieldMap::restore";
  map_.restore_learned(json_member(j, "map", kWhat));
  const nlohmann::json& errors = json_member(j, "errors", kWhat);
  const nlohmann::json& samples = json_member(j, "samples", kWhat);
  ONTOGENY_CHECK(errors.is_array() && samples.is_array() && errors.size() == error_.size() &&
                     samples.size() == sample_at_.size(),
                 "{}: {} fields, the document another number", kWhat, error_.size());
  for (std::size_t i = 0; i < error_.size(); ++i) {
    error_[i] = exact_double(errors[i]);
    sample_at_[i] = exact_vector_from_json(samples[i]);
  }
}

}  // namespace ontogeny::core
