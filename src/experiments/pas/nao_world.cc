#include "experiments/pas/nao_world.h"

#include <algorithm>
#include <cmath>

namespace ontogeny::experiments::nao_world {

void add_platform_keys(core::ConfigSchema& schema) {
  schema.add_double("robot.arm_link_scale", 1.0, 0.5, 1.5, "scales upper arm and forearm")
      .add_string_list("robot.locked_joints", {}, "joints held fixed, unavailable to the learner");
}

sim::NaoPlatformParams platform_params(const core::Config& c) {
  sim::NaoPlatformParams p;
  p.arm_link_scale = c.get_double("robot.arm_link_scale");
  p.locked_joints = c.get_string_list("robot.locked_joints");
  return p;
}

perception::HsvRange cup_colour() { return {350.0, 40.0, 0.5, 1.0, 0.3, 1.0}; }
perception::HsvRange arm_tip_colour() { return {90.0, 150.0, 0.5, 1.0, 0.3, 1.0}; }
perception::HsvRange person_marker_colour() { return {200.0, 250.0, 0.5, 1.0, 0.3, 1.0}; }

Eigen::VectorXd blob_feature(const perception::Blob& b, int width, int height, bool with_size) {
  Eigen::VectorXd v(with_size ? 3 : 2);
  v[0] = (b.centroid.x() + 0.5) / width;
  v[1] = (b.centroid.y() + 0.5) / height;
  if (with_size) v[2] = std::max(b.width, b.height) / static_cast<double>(height);
  return v;
}

bool looks_whole(const perception::Blob& b, double fill) {
  const double d = std::max(b.width, b.height);
  return b.area >= fill * M_PI / 4.0 * d * d;
}

learning::mtrnn::MtrnnConfig table_one_network(int io, int fast_context, int slow_context) {
  learning::mtrnn::MtrnnConfig cfg;
  cfg.io = io;
  cfg.fast_context = fast_context;
  cfg.slow_context = slow_context;
  cfg.tau_io = 7;
  cfg.tau_fast = 20;
  cfg.tau_slow = 20;
  return cfg;
}

learning::mtrnn::TrainingOptions training_options(const core::Config& c,
                                                  const std::string& prefix) {
  learning::mtrnn::TrainingOptions t;
  t.epochs = static_cast<int>(c.get_int(prefix + ".epochs"));
  t.learning_rate = c.get_double(prefix + ".learning_rate");
  return t;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

nlohmann::json mean_or_null(const std::vector<double>& values) {
  if (values.empty()) return nullptr;
  double s = 0.0;
  for (double x : values) s += x;
  return s / static_cast<double>(values.size());
}

nlohmann::json median_or_null(std::vector<double> values) {
  if (values.empty()) return nullptr;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  if (values.size() % 2 == 1) return *mid;
  const double upper = *mid;
  const double lower = *std::max_element(values.begin(), mid);
  return 0.5 * (lower + upper);
}

}  // namespace ontogeny::experiments::nao_world
