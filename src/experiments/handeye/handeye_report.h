#pragma once
// report.html of the `handeye` experiment: our counterparts of paper 001's figures.

#include <filesystem>

#include "core/config.h"
#include "experiments/handeye/handeye_results.h"

namespace ontogeny::experiments {

void write_handeye_report(const std::filesystem::path& file, const handeye::HandEyeResults& results,
                          const core::Config& config);

}  // namespace ontogeny::experiments
