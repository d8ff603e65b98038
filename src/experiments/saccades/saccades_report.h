#pragma once
// summary.json and report.html of the `saccades` experiment.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/config.h"
#include "experiments/legacy_experiment.h"
#include "experiments/saccades/saccades_results.h"

namespace ontogeny::experiments::saccades {

// The flat summary: RunClock's header, then per-stage arrays (one entry per stage run, in
// schedule order; `stages` names their vision stages), the final test and the camera counters.
nlohmann::json summarise(const SaccadesResults& results, const core::Config& config,
                         const RunClock& clock);

// Developed images per stage side by side, the Fig. 2 counterpart (field and acuity per stage),
// error, fixation and fields per stage, the retina and motor maps, the stage transitions.
void write_report(const std::filesystem::path& file, const SaccadesResults& results,
                  const core::Config& config);

}  // namespace ontogeny::experiments::saccades
