#pragma once
// The toys of paper 000's experiments: every object file (sim/object_file.h) in a folder, by
// default models/icub/toys (the paper's ball, cube and hammer); the key objects.dir names another.

#include <string>
#include <vector>

#include "sim/object_file.h"

namespace ontogeny::experiments {

// The object files of `objects_dir` ("" for models/icub/toys), in file-name order. Throws
// core::ConfigError naming the folder or the file when one cannot be read or none is there.
std::vector<sim::ObjectModel> load_icub_toys(const std::string& objects_dir);

}  // namespace ontogeny::experiments
