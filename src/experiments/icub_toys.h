#pragma once
// The toys of paper 000's experiments: every object file (sim/object_file.h) in a folder, by
// default models/icub/toys (the paper's ball, cube and hammer); the key objects.dir names another.

#include <string>
#include <vector>

#include "sim/mujoco_body.h"
#include "sim/object_file.h"

namespace ontogeny::experiments {

// The object files of `objects_dir` ("" for models/icub/toys), in file-name order. Throws
// core::ConfigError naming the folder or the file when one cannot be read or none is there.
std::vector<sim::ObjectModel> load_icub_toys(const std::string& objects_dir);

// The experimenter puts toy `t` of `toys` (spliced into the platform in that order) back where it
// is parked, out of sight (sim::parked_object_position).
void park_toy(sim::MujocoBody& body, const std::vector<sim::ObjectModel>& toys, int t);

// The platform's own four toys (sim::icub_names::kToyBodies, the saccades' targets) stand on the
// table in view. This takes them off it, behind the robot, for a world whose only toys are the
// ones an experimenter shows.
void clear_platform_toys(sim::MujocoBody& body);

}  // namespace ontogeny::experiments
