#pragma once
// The gaze half of reaching by hand regard (paper 000 Alg. 1, ../shared/specs/paper000-rest.md
// §4.6), for one arm: the gaze space V and its links to the egocentric space K.
//
// After each arm movement the robot looks at its hand with both eyes; where it then looks is a
// point of V: the gaze yaw and pitch (neck plus eyes, degrees) with the vergence (the only depth
// cue: "depth perception is immature"). A V field (2-D, yaw and pitch, radius v_radius_deg) is
// learned there and linked to where the hand was in K (forward kinematics, the torso frame),
// together with the vergence and the head joints ("knowing the head configuration").
//
// "The saccading module is responsible for translating the position of an object in the gaze
// space to the reaching space" [P]: to reach for a thing fixated at gaze g, the links of V fields
// within neighbourhood_radii V radii of g whose vergence is within vergence_tolerance_deg take
// part, each weighted (1 - d / (neighbourhood_radii r_V)) (1 - |dvergence| / tolerance), and
// their hand positions are merged to first order in (yaw, pitch, vergence) at g
// (core::merge_motor_local_linear). With fewer than min_samples links there is no estimate: the
// thing is not known to be within reach.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/field_map.h"
#include "core/sparse_field_map.h"

namespace ontogeny::learning::reaching {

// Where the eyes look: gaze yaw = neck yaw + eye version, pitch = neck pitch + eye tilt, and the
// vergence; degrees.
struct Gaze {
  double yaw_deg = 0.0;
  double pitch_deg = 0.0;
  double vergence_deg = 0.0;
};

struct GazeReachOptions {
  double v_radius_deg = 2.5;
  double neighbourhood_radii = 3.0;  // links of V fields this many radii from the gaze take part
  double vergence_tolerance_deg = 3.0;
  int min_samples = 3;
  std::string validate() const;  // "" or a message naming the field
};

// A thing's place in K as the V links estimate it.
struct GazeEstimate {
  Eigen::Vector3d k = Eigen::Vector3d::Zero();  // m, torso frame
  int samples = 0;                              // links that took part
};

class GazeReach {
 public:
  // Options that fail validate() are a failed check (core::InternalError).
  explicit GazeReach(GazeReachOptions options = {});

  // The hand, at `hand` in K, was fixated at `gaze` with the head at `head` (its joints, rad).
  // Returns whether a new V field was learned.
  bool learn(const Gaze& gaze, const Eigen::Vector3d& hand, const Eigen::VectorXd& head);

  // Where a thing fixated at `gaze` is in K; nullopt with fewer than min_samples links near.
  std::optional<GazeEstimate> estimate(const Gaze& gaze) const;

  // How many links would take part in estimate(gaze), and the gaze distance (yaw, pitch; deg) to
  // the nearest link at any vergence (infinite with none): why a thing is or is not within reach.
  int links_near(const Gaze& gaze) const;
  double nearest_link_deg(const Gaze& gaze) const;

  // The head joints of the link whose hand lies nearest `hand` (K), if within `radius` m: where
  // to look for the hand when it is there again (v' = the V field linked to h, saccadeVfield).
  std::optional<Eigen::VectorXd> head_near(const Eigen::Vector3d& hand, double radius) const;
  // The gaze of that same link: where the hand at `hand` is expected to be seen (the hand
  // association of paper 000 Sec. III, learning/recognition/hand_association.h).
  std::optional<Gaze> gaze_near(const Eigen::Vector3d& hand, double radius) const;

  int v_pop() const { return v_.size(); }
  int links() const { return static_cast<int>(links_.size()); }
  const core::SparseFieldMap& v_map() const { return v_; }

  // The learned state (the V map and every link) for a checkpoint, exact (core/exact_json.h), and
  // back into a GazeReach made with the same options. A document of another shape, a V map of
  // another radius or a link to a V field that is not there is a failed check
  // (core::InternalError) that leaves this unchanged.
  nlohmann::json state_json() const;
  void restore_state(const nlohmann::json& j);

 private:
  struct Link {
    Gaze gaze;
    Eigen::Vector3d hand;
    Eigen::VectorXd head;
    int v_field = -1;
  };
  // The link whose hand lies nearest `hand`, if within `radius` m.
  const Link* nearest_link(const Eigen::Vector3d& hand, double radius) const;
  // The links that take part at `gaze`, as weighted samples of the hand's place.
  std::vector<core::PlacedMotor> taking_part(const Gaze& gaze) const;

  GazeReachOptions options_;
  core::SparseFieldMap v_;
  std::vector<Link> links_;
};

}  // namespace ontogeny::learning::reaching
