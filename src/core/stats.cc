#include "core/stats.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace ontogeny::core {

std::optional<double> median(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::optional<double> mean(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  double sum = 0.0;
  for (double x : values) sum += x;
  return sum / static_cast<double>(values.size());
}

std::optional<double> sample_standard_deviation(const std::vector<double>& values) {
  if (values.size() < 2) return std::nullopt;
  const double m = *mean(values);
  double ss = 0.0;
  for (double x : values) ss += (x - m) * (x - m);
  return std::sqrt(ss / static_cast<double>(values.size() - 1));
}

std::optional<double> quantile(std::vector<double> values, double q) {
  ONTOGENY_CHECK(q >= 0.0 && q <= 1.0, "quantile {} is outside [0, 1]", q);
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double t = position - static_cast<double>(below);
  // Equal neighbours (two infinities too, whose difference is NaN) need no interpolation.
  if (t == 0.0 || values[above] == values[below]) return values[below];
  return values[below] + t * (values[above] - values[below]);
}

}  // namespace ontogeny::core
