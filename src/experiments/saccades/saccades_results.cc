#include "experiments/saccades/saccades_results.h"

#include <algorithm>

namespace ontogeny::experiments::saccades {

std::optional<double> median(std::vector<double> v) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::optional<double> SaccadeTest::success_rate_within_two() const {
  if (seen == 0) return std::nullopt;
  return static_cast<double>(fixated_within_two) / seen;
}

std::optional<double> SaccadeTest::success_rate_of_presented() const {
  if (presented == 0) return std::nullopt;
  return static_cast<double>(fixated_within_two) / presented;
}

std::optional<double> SaccadeTest::detection_rate() const {
  if (presented == 0) return std::nullopt;
  return static_cast<double>(seen) / presented;
}

std::optional<double> SaccadeTest::median_error_px() const { return median(one_saccade_error_px); }

std::optional<double> SaccadeTest::mean_saccades_to_fixate() const {
  if (saccades_to_fixate.empty()) return std::nullopt;
  double s = 0.0;
  for (int n : saccades_to_fixate) s += n;
  return s / static_cast<double>(saccades_to_fixate.size());
}

}  // namespace ontogeny::experiments::saccades
