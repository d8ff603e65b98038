#include "experiments/icub_toys.h"

#include "core/config.h"
#include "sim/errors.h"
#include "sim/icub_platform.h"
#include "sim/model_template.h"

namespace ontogeny::experiments {

std::vector<sim::ObjectModel> load_icub_toys(const std::string& objects_dir) {
  const std::filesystem::path dir = objects_dir.empty() ? sim::models_dir() / "icub" / "toys"
                                                        : std::filesystem::path(objects_dir);
  std::vector<sim::ObjectModel> out;
  try {
    for (const auto& file : sim::list_object_files(dir)) {
      out.push_back(sim::load_object_file(file));
    }
  } catch (const sim::ModelError& e) {
    throw core::ConfigError(e.what());
  }
  if (out.empty())
    throw core::ConfigError("objects.dir: no object files (*.xml) in " + dir.string());
  return out;
}

void park_toy(sim::MujocoBody& body, const std::vector<sim::ObjectModel>& toys, int t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = sim::parked_object_position(t);
  body.world().set_mocap_pose(toys.at(static_cast<std::size_t>(t)).name, X);
}

void clear_platform_toys(sim::MujocoBody& body) {
  namespace names = sim::icub_names;
  for (int i = 0; i < names::kToyCount; ++i) {
    // Behind the robot and below the parked object files (x = kParkedObjectX, z = 0.5).
    body.world().set_mocap_position(names::kToyBodies[i],
                                    {names::kParkedObjectX, static_cast<double>(i), -0.5});
  }
}

}  // namespace ontogeny::experiments
