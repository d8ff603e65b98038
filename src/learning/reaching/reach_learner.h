#pragma once
// Reaching by hand regard, the motor half of paper 000's Alg. 1 (../shared/specs/paper000-rest.md
// §4.6), for one arm on body::Body alone.
//
// The arm moves its hand towards a target k in the egocentric space K (the torso frame, metres)
// by velocities derived from what it has felt so far: every control step of every movement leaves
// a sample, the step's joint displacement dq and the hand's displacement dh (forward kinematics,
// arm_kinematics.h), filed by where the hand was. To move from h towards k, the samples filed
// within activation_radius of h are weighted by their field's nearness, a = 1 - d / radius, and by
// how well their dh points along T = k - h, max(0, cos theta)^4; the weighted mean dq is scaled to
// a hand speed of min(speed, |T| / 0.5 s), with no joint faster than max_joint_speed_deg ("a
// weighted vector averaging ... to estimate a new set of local velocity commands"). With no sample
// near, or with probability babble_share, the step is a babble: a random direction in joint space
// at babble_speed_deg ("initially when the maps are empty, the velocities are randomly generated
// as a result of motor babbling"). The movement ends when the hand is within tolerance of k, when
// it moved less than stuck_distance over the last stuck_steps steps, or after max_steps.
//
// After each movement the learner learns where it ended: a K field at the hand point and an M
// field at the 4 reach joints (degrees), linked. K_pop, the number of K fields, stops learning at
// k_stop (the paper's K_stop = 200 per hand). The gaze half of Alg. 1 (the saccade to the hand, V
// fields and their links) and the reflex movements are not here.

#include <Eigen/Core>
#include <deque>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "body/body.h"
#include "core/field_map.h"
#include "core/sparse_field_map.h"
#include "learning/reaching/arm_kinematics.h"

namespace ontogeny::learning::reaching {

// Table II's movement types (R is the reflexes', not this learner's).
enum class MovementType {
  kElbowLocked,  // E: the elbow keeps its angle; the 3 shoulder joints move
  kVisual,       // V: all 4 reach joints
};

struct ReachOptions {
  double k_radius = 0.025;           // m, K fields (and the sample fields)
  double m_radius_deg = 8.0;         // M fields, over the 4 reach joints
  double activation_radius = 0.06;   // m: sample fields within this of the hand take part
  int samples_per_field = 20;        // the newest kept per sample field
  double min_sample_motion = 0.001;  // m: samples whose hand moved less carry no direction
  double speed = 0.05;               // m/s, the hand's speed far from the target
  double slow_down_seconds = 0.5;    // near it: |T| / this
  double max_joint_speed_deg = 30.0;
  double babble_share = 0.1;
  double babble_speed_deg = 15.0;
  // How the samples near h give a velocity: "average" (the paper's weighted vector averaging,
  // above) or "local_jacobian" (ours: the samples' joint-to-hand Jacobian, fitted by weighted
  // least squares with weight a, inverted by damped least squares towards T; with fewer than
  // jacobian_min_samples samples, or ones that do not span the joints, the average).
  std::string velocity_rule = "local_jacobian";
  int jacobian_min_samples = 8;
  // A local_jacobian step whose velocity pushes a joint that is at its limit outwards: "zero" that
  // joint's velocity (the other joints' stay as solved for all four; before), or "resolve" (ours):
  // solve again without the joints within limit_margin_deg of a limit they are pushed against, so
  // the others make up the hand's motion.
  std::string limit_rule = "resolve";
  double limit_margin_deg = 0.5;
  double jacobian_damping = 0.02;  // m/rad, the damped inverse's lambda

  double step = 0.1;              // s, a velocity command held for a step
  double tolerance = 0.01;        // m: reached
  double stuck_distance = 0.003;  // m over the last stuck_steps steps: stuck
  int stuck_steps = 5;
  int max_steps = 60;
  int k_stop = 200;
  // getRandomCoordsInK: targets uniform in this box of the torso frame, y on the arm's side
  // (|y| in [target_lo.y, target_hi.y]); the table top is at z = -0.05 (ours).
  Eigen::Vector3d target_lo{0.12, 0.02, -0.02};
  Eigen::Vector3d target_hi{0.38, 0.30, 0.20};
  std::string validate() const;  // "" or a message naming the field
};

// One movement's outcome.
struct ReachMove {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d hand = Eigen::Vector3d::Zero();  // at the end, K (torso frame)
  double error = 0.0;                              // m, |target - hand| at the end
  int steps = 0;
  int babbles = 0;  // steps whose velocity was a babble
  bool reached = false;
  bool stuck = false;
  bool new_k_field = false;
  bool new_m_field = false;
};

// One movement sample with its weight, for the local Jacobian rule.
struct WeightedSample {
  double weight = 0.0;
  Eigen::Vector4d dq;  // rad, the reach joints' step
  Eigen::Vector3d dh;  // m, the hand's step
};

// The Jacobian of dh = J dq fitted to the samples by weighted least squares; with `elbow_locked`
// the elbow's column is zero and only the three shoulder joints are fitted. nullopt where the
// samples' dq do not span the joints fitted (the smallest eigenvalue of their weighted scatter
// below 1e-6 of the largest).
std::optional<Eigen::Matrix<double, 3, 4>> fit_local_jacobian(
    const std::vector<WeightedSample>& samples, bool elbow_locked);

// The joint velocity that moves the hand at `d` (m/s) by damped least squares, J^T (J J^T +
// lambda^2 I)^-1 d: with lambda = 0 the least-norm exact inverse where J has rank 3.
Eigen::Vector4d damped_inverse(const Eigen::Matrix<double, 3, 4>& J, const Eigen::Vector3d& d,
                               double lambda);

// The damped inverse with joints at their limits left out: a joint within `margin` (rad) of a
// limit of `info` at `q` that the solution would push outwards gets a zero column, and the rest
// are solved again, until no joint is pushed outwards at a limit. Where every joint is left out (a
// corner of the ranges), the damped inverse with the outward velocities zeroed instead.
Eigen::Vector4d limited_inverse(const Eigen::Matrix<double, 3, 4>& J, const Eigen::Vector3d& d,
                                double lambda, const Eigen::Vector4d& q,
                                const body::JointGroupInfo& info, double margin);

class ReachLearner {
 public:
  // `arm_group`: a 7-joint arm (shoulder pitch, roll, yaw, elbow, three wrist joints) whose first
  // four are the reach joints; the wrist is held where it is. Options that fail validate() are a
  // failed check (core::InternalError).
  ReachLearner(ArmKinematics kinematics, std::string arm_group, ReachOptions options = {});

  // Moves the hand towards `target` (K, torso frame) and learns from it (unless saturated).
  // `each_step`, if given, is called before each step with the seconds since the move began (what
  // else the body does meanwhile: Table II's fisting hand). Throws body::PhysicsError as
  // Body::advance does.
  ReachMove move(body::Body& body, const Eigen::Vector3d& target, MovementType type,
                 std::mt19937_64& rng, const std::function<void(double)>& each_step = {});

  // Learns where the hand is now, as at the end of a movement (a K and an M field, linked; nothing
  // once saturated): a reflex's end point feeds Alg. 1's learning too. The move's target is the
  // hand itself.
  ReachMove learn_here(const body::Body& body);

  // The remembered posture (the reach joints of a K->M link, rad) whose hand point, with the wrist
  // at `wrist` (3 angles, rad), lies nearest `target`, and how far; nullopt with no link yet.
  struct Posture {
    Eigen::Vector4d q;
    double distance = 0.0;  // m, |hand_point(q) - target|
  };
  std::optional<Posture> nearest_posture(const Eigen::Vector3d& target,
                                         const Eigen::Vector3d& wrist) const;

  // A random target in the arm's target box (getRandomCoordsInK).
  Eigen::Vector3d random_target(std::mt19937_64& rng) const;

  // The hand point now, by forward kinematics of the encoders.
  Eigen::Vector3d hand(const body::Body& body) const;

  const ArmKinematics& kinematics() const { return fk_; }
  int k_pop() const { return k_.size(); }
  bool saturated() const { return k_pop() >= options_.k_stop; }
  const core::SparseFieldMap& k_map() const { return k_; }
  const core::SparseFieldMap& m_map() const { return m_; }
  const core::LinkSet& k_to_m() const { return k_to_m_; }
  int samples() const;  // kept, over every sample field
  const ReachOptions& options() const { return options_; }

  // The learned state (K, M and sample maps, the kept samples, the K->M links) for a checkpoint,
  // exact (core/exact_json.h), and back into a learner made with the same kinematics, group and
  // options: a restored learner moves as the saved one would have. A document of another shape,
  // or maps whose dimension or radius differ from this learner's, are a failed check
  // (core::InternalError) that leaves the learner unchanged.
  nlohmann::json state_json() const;
  void restore_state(const nlohmann::json& j);

 private:
  struct Sample {
    Eigen::Vector4d dq;  // rad
    Eigen::Vector3d dh;  // m
  };
  // The next step's reach-joint velocity, rad/s, and whether it is a babble.
  Eigen::Vector4d derive_velocity(const Eigen::Vector4d& q, const Eigen::Vector3d& h,
                                  const Eigen::Vector3d& target, MovementType type,
                                  const body::JointGroupInfo& info, std::mt19937_64& rng,
                                  bool* babble) const;
  Eigen::Vector4d babble_velocity(MovementType type, std::mt19937_64& rng) const;
  // The samples filed within activation_radius of h that moved the hand, each weighted by its
  // field's nearness a = 1 - d / radius.
  std::vector<WeightedSample> samples_near(const Eigen::Vector3d& h) const;
  // The paper's averaged velocity and the local Jacobian's, towards T at speed `wanted`; nullopt
  // where the samples give none (none points along T; too few, or not spanning the joints). The
  // Jacobian's honours limit_rule at the joints `q` of limits `info`.
  std::optional<Eigen::Vector4d> averaged_velocity(const std::vector<WeightedSample>& near,
                                                   const Eigen::Vector3d& T, double wanted) const;
  std::optional<Eigen::Vector4d> jacobian_velocity(const std::vector<WeightedSample>& near,
                                                   const Eigen::Vector3d& T, double wanted,
                                                   MovementType type, const Eigen::Vector4d& q,
                                                   const body::JointGroupInfo& info) const;
  void record(const Eigen::Vector3d& h, const Sample& s);
  void learn_end(const Eigen::Vector3d& h, const Eigen::Vector4d& q, ReachMove& out);

  ArmKinematics fk_;
  std::string group_;
  ReachOptions options_;
  core::SparseFieldMap k_, m_, sample_fields_;
  std::vector<std::deque<Sample>> samples_;  // per sample field
  core::LinkSet k_to_m_{0};
};

}  // namespace ontogeny::learning::reaching
