#pragma once
// Summary statistics of samples, one definition for every experiment. An empty sample has no
// median, mean or quantile: the functions return nullopt, and summaries write that as JSON null.

#include <optional>
#include <vector>

namespace ontogeny::core {

// The middle value; for an even count the mean of the two middle values.
std::optional<double> median(std::vector<double> values);
std::optional<double> mean(const std::vector<double>& values);
// The sample standard deviation (the n - 1 denominator); none for fewer than two values.
std::optional<double> sample_standard_deviation(const std::vector<double>& values);
// Linear interpolation between order statistics (the "type 7" quantile of R and NumPy's
// default): q = 0 the minimum, 0.5 the median, 1 the maximum. q must lie in [0, 1].
std::optional<double> quantile(std::vector<double> values, double q);

}  // namespace ontogeny::core
