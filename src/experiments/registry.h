#pragma once
// Every experiment `ontogeny` knows, by name. registry.cc lists them: one line each.

#include <memory>
#include <string>
#include <vector>

#include "experiments/experiment.h"

namespace ontogeny::experiments {

std::vector<std::unique_ptr<Experiment>> all_experiments();
// nullptr if there is no experiment of that name.
std::unique_ptr<Experiment> find_experiment(const std::string& name);
// "handeye, pas-head, ...", for messages.
std::string experiment_names();

}  // namespace ontogeny::experiments
