#include "core/exact_json.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/check.h"

namespace ontogeny::core {

nlohmann::json exact_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}

double exact_double(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  ONTOGENY_CHECK(j.is_string(), "exact_double: expected a number, got {}", j.dump());
  const auto& s = j.get_ref<const std::string&>();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  ONTOGENY_CHECK(s == "-inf",
                 "exact_double: expected a number, \"nan\", \"inf\" or \"-inf\", got {}", j.dump());
  return -std::numeric_limits<double>::infinity();
}

nlohmann::json exact_vector(const Eigen::VectorXd& v) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(exact_number(v[i]));
  return out;
}

Eigen::VectorXd exact_vector_from_json(const nlohmann::json& j, int size) {
  ONTOGENY_CHECK(j.is_array() && (size < 0 || static_cast<int>(j.size()) == size),
                 "exact_vector_from_json: expected an array of {} numbers, got {}",
                 size < 0 ? std::string("any") : std::to_string(size), j.dump().substr(0, 200));
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) v[static_cast<Eigen::Index>(i)] = exact_double(j[i]);
  return v;
}

const nlohmann::json& json_member(const nlohmann::json& j, const char* key, const char* what) {
  ONTOGENY_CHECK(j.is_object() && j.contains(key), "{}: no '{}' in {}", what, key,
                 j.dump().substr(0, 200));
  return j[key];
}

int json_int(const nlohmann::json& j, const char* what) {
  ONTOGENY_CHECK(j.is_number_integer(), "{}: expected an integer, got {}", what, j.dump());
  return j.get<int>();
}

}  // namespace ontogeny::core
