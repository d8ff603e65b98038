#pragma once
// The hand postures remembered per proto-object (paper 000 Alg. 2 lines 27-30 and Table III;
// ../shared/specs/paper000-rest.md §4.7): after a power grasp (learning/grasping/power_grasp.h)
// the hand's encoders are learned as a posture field m of a growing map over the grasp joints
// (degrees, radius posture_radius_deg), and (m, c) is associated with the proto-object the grasp
// was for; c is the grasp's closure in %. meanGrippersInPerc(p) of Alg. 3 is the mean c of p's
// grasps. After habituation_grasps grasps of a PO, reaching for it "becomes habitual and not
// necessary" [P: 5 per PO].

#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/sparse_field_map.h"
#include "learning/grasping/power_grasp.h"

namespace ontogeny::learning::recognition {

struct PostureMemoryOptions {
  double posture_radius_deg = 10.0;  // [O] grasp.posture_radius_deg
  int habituation_grasps = 5;        // [P] Table III
  std::string validate() const;      // "" or a message naming the field
};

struct RememberedGrasp {
  int posture_field = -1;  // in postures()
  double closure_percent = 0.0;
};

class PostureMemory {
 public:
  // `joints`: the grasp joints (8 on the iCub). Options that fail validate(), or fewer than one
  // joint, are a failed check (core::InternalError).
  explicit PostureMemory(int joints, PostureMemoryOptions options = {});

  // Associate a grasp, its posture (grasp joints, degrees) and closure (%), with PO `po`. Returns
  // the posture field. A posture of another size, a non-finite value or po < 0 is a failed check.
  int add(int po, const Eigen::VectorXd& posture_deg, double closure_percent);
  // The same from Alg. 2's result (encoders in rad). Only a held grasp should be added.
  int add(int po, const grasping::PowerGraspResult& grasp);

  int grasps(int po) const;
  // meanGrippersInPerc(po); nullopt when po has no grasps.
  std::optional<double> mean_closure(int po) const;
  bool habituated(int po) const { return grasps(po) >= options_.habituation_grasps; }
  const std::vector<RememberedGrasp>& of(int po) const;  // empty if none

  const core::SparseFieldMap& postures() const { return postures_; }
  const PostureMemoryOptions& options() const { return options_; }

  // {"options": {...}, "postures": <SparseFieldMap>, "grasps": {"<po>": [{"field",
  // "closure_percent"}]}}, and back; a document of another shape is a failed check.
  nlohmann::json to_json() const;
  static PostureMemory from_json(const nlohmann::json& j);

 private:
  PostureMemoryOptions options_;
  core::SparseFieldMap postures_;
  std::map<int, std::vector<RememberedGrasp>> by_po_;
};

}  // namespace ontogeny::learning::recognition
