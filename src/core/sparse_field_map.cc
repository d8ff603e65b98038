#include "core/sparse_field_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"

namespace ontogeny::core {

SparseFieldMap::SparseFieldMap(std::string name, int dimensions, double radius,
                               std::vector<double> periods)
    : name_(std::move(name)),
      dimensions_(dimensions),
      radius_(radius),
      periods_(std::move(periods)) {
  ONTOGENY_CHECK(dimensions_ >= 1, "SparseFieldMap '{}': {} dimensions", name_, dimensions_);
  ONTOGENY_CHECK(radius_ > 0.0 && std::isfinite(radius_), "SparseFieldMap '{}': radius {}", name_,
                 radius_);
  if (periods_.empty()) periods_.assign(static_cast<std::size_t>(dimensions_), 0.0);
  ONTOGENY_CHECK(static_cast<int>(periods_.size()) == dimensions_,
                 "SparseFieldMap '{}': {} periods for {} dimensions", name_, periods_.size(),
                 dimensions_);
  for (double p : periods_) {
    ONTOGENY_CHECK(p >= 0.0 && std::isfinite(p), "SparseFieldMap '{}': period {}", name_, p);
  }
}

void SparseFieldMap::check_point(const Eigen::VectorXd& x, const char* what) const {
  ONTOGENY_CHECK(x.size() == dimensions_ && x.allFinite(),
                 "SparseFieldMap '{}'::{}: a point of {} values (finite: {}), expected {}", name_,
                 what, x.size(), x.allFinite(), dimensions_);
}

double SparseFieldMap::distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  double sum = 0.0;
  for (int k = 0; k < dimensions_; ++k) {
    double d = a[k] - b[k];
    const double p = periods_[static_cast<std::size_t>(k)];
    if (p > 0.0) d = std::remainder(d, p);  // into [-p/2, p/2]
    sum += d * d;
  }
  return std::sqrt(sum);
}

std::optional<int> SparseFieldMap::find(const Eigen::VectorXd& x) const {
  check_point(x, "find");
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < size(); ++i) {
    const double d = distance(x, fields_[static_cast<std::size_t>(i)].centre);
    if (d < best_d) best_d = d, best = i;
  }
  if (best < 0 || best_d > radius_) return std::nullopt;
  return best;
}

SparseFieldMap::Activated SparseFieldMap::activate(const Eigen::VectorXd& x) {
  if (const auto i = find(x)) {
    ++fields_[static_cast<std::size_t>(*i)].uses;
    return {*i, false};
  }
  fields_.push_back({x, 1});
  return {size() - 1, true};
}

std::vector<Activation> SparseFieldMap::covering(const Eigen::VectorXd& x) const {
  check_point(x, "covering");
  std::vector<Activation> out;
  for (int i = 0; i < size(); ++i) {
    const double d = distance(x, fields_[static_cast<std::size_t>(i)].centre);
    if (d <= radius_) out.push_back({i, 1.0 - d / radius_, d});
  }
  std::stable_sort(out.begin(), out.end(), [](const Activation& a, const Activation& b) {
    return a.strength > b.strength;
  });
  return out;
}

nlohmann::json SparseFieldMap::to_json() const {
  nlohmann::json fields = nlohmann::json::array();
  for (const SparseField& f : fields_) {
    fields.push_back(
        {{"centre", std::vector<double>(f.centre.data(), f.centre.data() + f.centre.size())},
         {"uses", f.uses}});
  }
  return {{"name", name_},
          {"dimensions", dimensions_},
          {"radius", radius_},
          {"periods", periods_},
          {"fields", fields}};
}

SparseFieldMap SparseFieldMap::from_json(const nlohmann::json& j) {
  ONTOGENY_CHECK(j.is_object() && j.contains("name") && j.contains("dimensions") &&
                     j.contains("radius") && j.contains("periods") && j.contains("fields"),
                 "SparseFieldMap::from_json: not a map document");
  try {
    SparseFieldMap map(j["name"].get<std::string>(), j["dimensions"].get<int>(),
                       j["radius"].get<double>(), j["periods"].get<std::vector<double>>());
    for (const auto& f : j["fields"]) {
      const auto c = f["centre"].get<std::vector<double>>();
      const Eigen::VectorXd centre = Eigen::Map<const Eigen::VectorXd>(c.data(), c.size());
      map.check_point(centre, "from_json");
      map.fields_.push_back({centre, f["uses"].get<int>()});
    }
    return map;
  } catch (const nlohmann::json::exception& e) {
    ONTOGENY_CHECK(false, "SparseFieldMap::from_json: {}", e.what());
  }
  return SparseFieldMap("", 1, 1.0);  // not reached
}

}  // namespace ontogeny::core
