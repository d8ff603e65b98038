#include "learning/recognition/posture_memory.h"

#include <fmt/format.h>

#include <cmath>

#include "core/check.h"

namespace ontogeny::learning::recognition {

std::string PostureMemoryOptions::validate() const {
  if (!(posture_radius_deg > 0.0 && std::isfinite(posture_radius_deg))) {
    return fmt::format("PostureMemoryOptions: posture_radius_deg must be > 0, got {}",
                       posture_radius_deg);
  }
  if (habituation_grasps < 1) {
    return fmt::format("PostureMemoryOptions: habituation_grasps must be >= 1, got {}",
                       habituation_grasps);
  }
  return "";
}

namespace {
const PostureMemoryOptions& checked(const PostureMemoryOptions& o) {
  const std::string problem = o.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
  return o;
}
}  // namespace

PostureMemory::PostureMemory(int joints, PostureMemoryOptions options)
    : options_(checked(options)), postures_("hand postures", joints, options.posture_radius_deg) {}

int PostureMemory::add(int po, const Eigen::VectorXd& posture_deg, double closure_percent) {
  ONTOGENY_CHECK(po >= 0, "PostureMemory::add: proto-object {}", po);
  ONTOGENY_CHECK(posture_deg.size() == postures_.dimensions(),
                 "PostureMemory::add: expected {} grasp joints, got {}", postures_.dimensions(),
                 posture_deg.size());
  ONTOGENY_CHECK(posture_deg.allFinite() && std::isfinite(closure_percent),
                 "PostureMemory::add: a posture or closure value is not finite");
  const int field = postures_.activate(posture_deg).field;  // learnMfield(enc)
  by_po_[po].push_back({field, closure_percent});           // associate(m, v, c)
  return field;
}

int PostureMemory::add(int po, const grasping::PowerGraspResult& grasp) {
  return add(po, grasp.encoders * (180.0 / M_PI), grasp.closure_percent);
}

int PostureMemory::grasps(int po) const { return static_cast<int>(of(po).size()); }

const std::vector<RememberedGrasp>& PostureMemory::of(int po) const {
  static const std::vector<RememberedGrasp> kNone;
  const auto it = by_po_.find(po);
  return it == by_po_.end() ? kNone : it->second;
}

std::optional<double> PostureMemory::mean_closure(int po) const {
  const auto& g = of(po);
  if (g.empty()) return std::nullopt;
  double sum = 0.0;
  for (const auto& r : g) sum += r.closure_percent;
  return sum / static_cast<double>(g.size());
}

nlohmann::json PostureMemory::to_json() const {
  nlohmann::json grasps = nlohmann::json::object();
  for (const auto& [po, list] : by_po_) {
    nlohmann::json l = nlohmann::json::array();
    for (const auto& r : list) {
      l.push_back({{"field", r.posture_field}, {"closure_percent", r.closure_percent}});
    }
    grasps[std::to_string(po)] = l;
  }
  return {{"options",
           {{"posture_radius_deg", options_.posture_radius_deg},
            {"habituation_grasps", options_.habituation_grasps}}},
          {"postures", postures_.to_json()},
          {"grasps", grasps}};
}

PostureMemory PostureMemory::from_json(const nlohmann::json& j) {
  ONTOGENY_CHECK(j.is_object() && j.contains("options") && j.contains("postures") &&
                     j.contains("grasps") && j["grasps"].is_object(),
                 "PostureMemory: expected {{options, postures, grasps}}");
  PostureMemoryOptions options;
  options.posture_radius_deg = j["options"].at("posture_radius_deg").get<double>();
  options.habituation_grasps = j["options"].at("habituation_grasps").get<int>();
  core::SparseFieldMap postures = core::SparseFieldMap::from_json(j["postures"]);
  ONTOGENY_CHECK(postures.radius() == options.posture_radius_deg,
                 "PostureMemory: the postures' radius {} is not the options' {}", postures.radius(),
                 options.posture_radius_deg);
  PostureMemory m(postures.dimensions(), options);
  m.postures_ = std::move(postures);
  for (const auto& [po, list] : j["grasps"].items()) {
    for (const auto& r : list) {
      const int field = r.at("field").get<int>();
      ONTOGENY_CHECK(field >= 0 && field < m.postures_.size(), "PostureMemory: field {}", field);
      m.by_po_[std::stoi(po)].push_back({field, r.at("closure_percent").get<double>()});
    }
  }
  return m;
}

}  // namespace ontogeny::learning::recognition
