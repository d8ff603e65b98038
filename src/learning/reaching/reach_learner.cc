#include "learning/reaching/reach_learner.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/check.h"
#include "core/exact_json.h"

namespace ontogeny::learning::reaching {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kElbow = 3;  // the elbow among the 4 reach joints

Eigen::Vector4d reach_joints(const Eigen::VectorXd& q) { return q.head<4>(); }

}  // namespace

std::string ReachOptions::validate() const {
  auto positive = [](const char* field, double v) {
    return v > 0.0 && std::isfinite(v)
               ? std::string()
               : fmt::format("ReachOptions: {} must be > 0, got {}", field, v);
  };
  for (const std::string& p :
       {positive("k_radius", k_radius), positive("m_radius_deg", m_radius_deg),
        positive("activation_radius", activation_radius), positive("speed", speed),
        positive("slow_down_seconds", slow_down_seconds),
        positive("max_joint_speed_deg", max_joint_speed_deg),
        positive("babble_speed_deg", babble_speed_deg), positive("step", step),
        positive("tolerance", tolerance)}) {
    if (!p.empty()) return p;
  }
  if (!(babble_share >= 0.0 && babble_share <= 1.0)) {
    return fmt::format("ReachOptions: babble_share must be in [0, 1], got {}", babble_share);
  }
  if (samples_per_field < 1 || stuck_steps < 1 || max_steps < 1 || k_stop < 1) {
    return "ReachOptions: samples_per_field, stuck_steps, max_steps and k_stop must be >= 1";
  }
  if (!target_lo.allFinite() || !target_hi.allFinite() ||
      !(target_lo.array() <= target_hi.array()).all()) {
    return "ReachOptions: the target box needs finite corners with target_lo <= target_hi";
  }
  if (limit_rule != "zero" && limit_rule != "resolve") {
    return fmt::format("ReachOptions: limit_rule must be zero or resolve, got '{}'", limit_rule);
  }
  if (!(limit_margin_deg >= 0.0 && std::isfinite(limit_margin_deg))) {
    return "ReachOptions: limit_margin_deg must be >= 0";
  }
  if (velocity_rule != "average" && velocity_rule != "local_jacobian") {
    return fmt::format("ReachOptions: velocity_rule must be average or local_jacobian, got '{}'",
                       velocity_rule);
  }
  if (jacobian_min_samples < 1 || !(jacobian_damping >= 0.0 && std::isfinite(jacobian_damping))) {
    return "ReachOptions: jacobian_min_samples must be >= 1 and jacobian_damping >= 0";
  }
  if (!(stuck_distance >= 0.0) || !(min_sample_motion >= 0.0)) {
    return "ReachOptions: stuck_distance and min_sample_motion must be >= 0";
  }
  return "";
}

ReachLearner::ReachLearner(ArmKinematics kinematics, std::string arm_group, ReachOptions options)
    : fk_(kinematics),
      group_(std::move(arm_group)),
      options_(options),
      k_("K", 3, options.k_radius),
      m_("M", 4, options.m_radius_deg),
      sample_fields_("samples", 3, options.k_radius) {
  const std::string problem = options_.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
}

namespace {

// A restored map must be one this learner would have made: same dimension and radius.
core::SparseFieldMap map_like(const core::SparseFieldMap& mine, const nlohmann::json& j) {
  core::SparseFieldMap map = core::SparseFieldMap::from_json(j);
  ONTOGENY_CHECK(map.name() == mine.name() && map.dimensions() == mine.dimensions() &&
                     map.radius() == mine.radius(),
                 "ReachLearner::restore_state: map '{}' ({} dims, radius {}) where '{}' ({}, {}) "
                 "was expected",
                 map.name(), map.dimensions(), map.radius(), mine.name(), mine.dimensions(),
                 mine.radius());
  return map;
}

}  // namespace

nlohmann::json ReachLearner::state_json() const {
  nlohmann::json samples = nlohmann::json::array();
  for (const auto& kept : samples_) {
    nlohmann::json field = nlohmann::json::array();
    for (const Sample& s : kept) {
      field.push_back({{"dq", core::exact_vector(s.dq)}, {"dh", core::exact_vector(s.dh)}});
    }
    samples.push_back(std::move(field));
  }
  return {{"k", k_.to_json()},
          {"m", m_.to_json()},
          {"sample_fields", sample_fields_.to_json()},
          {"samples", samples},
          {"k_to_m", k_to_m_.to_json()}};
}

void ReachLearner::restore_state(const nlohmann::json& j) {
  constexpr const char* kWhat = "ReachLearner::restore_state";
  // Everything is read and checked before anything is replaced.
  core::SparseFieldMap k = map_like(k_, core::json_member(j, "k", kWhat));
  core::SparseFieldMap m = map_like(m_, core::json_member(j, "m", kWhat));
  core::SparseFieldMap fields =
      map_like(sample_fields_, core::json_member(j, "sample_fields", kWhat));
  const nlohmann::json& samples_j = core::json_member(j, "samples", kWhat);
  ONTOGENY_CHECK(samples_j.is_array() && static_cast<int>(samples_j.size()) == fields.size(),
                 "{}: expected one sample list per sample field ({})", kWhat, fields.size());
  std::vector<std::deque<Sample>> samples;
  for (const nlohmann::json& field : samples_j) {
    ONTOGENY_CHECK(field.is_array() && static_cast<int>(field.size()) <= options_.samples_per_field,
                   "{}: a sample list of {} entries, at most {} kept", kWhat, field.size(),
                   options_.samples_per_field);
    auto& kept = samples.emplace_back();
    for (const nlohmann::json& s : field) {
      kept.push_back({core::exact_vector_from_json(core::json_member(s, "dq", kWhat), 4),
                      core::exact_vector_from_json(core::json_member(s, "dh", kWhat), 3)});
    }
  }
  core::LinkSet links = core::LinkSet::from_json(core::json_member(j, "k_to_m", kWhat));
  for (const core::Link& l : links.links()) {
    ONTOGENY_CHECK(l.from < k.size() && l.to < m.size() && l.motor.size() == 4,
                   "{}: a K->M link {} -> {} beyond the maps ({} K, {} M fields)", kWhat, l.from,
                   l.to, k.size(), m.size());
  }
  k_ = std::move(k), m_ = std::move(m), sample_fields_ = std::move(fields);
  samples_ = std::move(samples);
  k_to_m_ = std::move(links);
}

Eigen::Vector3d ReachLearner::random_target(std::mt19937_64& rng) const {
  Eigen::Vector3d k;
  for (int i = 0; i < 3; ++i) {
    k[i] =
        std::uniform_real_distribution<double>(options_.target_lo[i], options_.target_hi[i])(rng);
  }
  if (!fk_.geometry().left) k.y() = -k.y();
  return k;
}

Eigen::Vector3d ReachLearner::hand(const body::Body& body) const {
  return fk_.hand_point(body.joint_positions(group_));
}

int ReachLearner::samples() const {
  int n = 0;
  for (const auto& s : samples_) n += static_cast<int>(s.size());
  return n;
}

Eigen::Vector4d ReachLearner::babble_velocity(MovementType type, std::mt19937_64& rng) const {
  std::normal_distribution<double> normal;
  Eigen::Vector4d d;
  for (int j = 0; j < 4; ++j) d[j] = normal(rng);
  if (type == MovementType::kElbowLocked) d[kElbow] = 0.0;
  return d.normalized() * options_.babble_speed_deg * kDeg;
}

std::optional<ReachLearner::Posture> ReachLearner::nearest_posture(
    const Eigen::Vector3d& target, const Eigen::Vector3d& wrist) const {
  std::optional<Posture> best;
  for (const core::Link& l : k_to_m_.links()) {
    const Eigen::Vector4d q = Eigen::Vector4d(l.motor) * kDeg;
    const double d = (fk_.hand_point(q, wrist) - target).norm();
    if (!best || d < best->distance) best = Posture{q, d};
  }
  return best;
}

std::optional<Eigen::Matrix<double, 3, 4>> fit_local_jacobian(
    const std::vector<WeightedSample>& samples, bool elbow_locked) {
  // J = B A^-1 with A = sum w dq dq^T, B = sum w dh dq^T.
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  Eigen::Matrix<double, 3, 4> B = Eigen::Matrix<double, 3, 4>::Zero();
  for (const WeightedSample& s : samples) {
    A += s.weight * s.dq * s.dq.transpose();
    B += s.weight * s.dh * s.dq.transpose();
  }
  if (elbow_locked) {  // the elbow's column is zero: it cannot help
    A.row(kElbow).setZero(), A.col(kElbow).setZero(), B.col(kElbow).setZero();
    A(kElbow, kElbow) = A.trace() > 0.0 ? A.trace() : 1.0;
  }
  const Eigen::Vector4d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(A).eigenvalues();
  if (!(eig[0] > 1e-6 * eig[3])) return std::nullopt;
  return Eigen::Matrix<double, 3, 4>(B * A.inverse());
}

Eigen::Vector4d damped_inverse(const Eigen::Matrix<double, 3, 4>& J, const Eigen::Vector3d& d,
                               double lambda) {
  const Eigen::Matrix3d JJt = J * J.transpose() + lambda * lambda * Eigen::Matrix3d::Identity();
  return J.transpose() * JJt.ldlt().solve(d);
}

Eigen::Vector4d limited_inverse(const Eigen::Matrix<double, 3, 4>& J, const Eigen::Vector3d& d,
                                double lambda, const Eigen::Vector4d& q,
                                const body::JointGroupInfo& info, double margin) {
  auto pushed_out = [&](const Eigen::Vector4d& v, int j) {
    return (q[j] >= info.upper[j] - margin && v[j] > 0.0) ||
           (q[j] <= info.lower[j] + margin && v[j] < 0.0);
  };
  const Eigen::Vector4d plain = damped_inverse(J, d, lambda);
  Eigen::Vector4d zeroed = plain;
  for (int j = 0; j < 4; ++j) zeroed[j] = pushed_out(plain, j) ? 0.0 : plain[j];
  Eigen::Matrix<double, 3, 4> free = J;
  Eigen::Vector4d v = plain;
  for (int round = 0; round < 4; ++round) {  // each round leaves out one joint or more, or ends
    bool left_out = false;
    for (int j = 0; j < 4; ++j) {
      if (free.col(j).isZero() || !pushed_out(v, j)) continue;
      free.col(j).setZero();
      left_out = true;
    }
    if (!left_out) break;
    v = damped_inverse(free, d, lambda);
  }
  // In a corner every joint may be left out; the plain rule's zeroing then still moves the arm, and
  // can take it out of the corner.
  return free.isZero() ? zeroed : v;
}

std::vector<WeightedSample> ReachLearner::samples_near(const Eigen::Vector3d& h) const {
  std::vector<WeightedSample> near;
  for (int f = 0; f < sample_fields_.size(); ++f) {
    const double d = sample_fields_.distance(h, sample_fields_.field(f).centre);
    if (d > options_.activation_radius) continue;
    const double a = 1.0 - d / options_.activation_radius;
    for (const Sample& s : samples_[static_cast<std::size_t>(f)]) {
      if (s.dh.norm() > options_.min_sample_motion) near.push_back({a, s.dq, s.dh});
    }
  }
  return near;
}

std::optional<Eigen::Vector4d> ReachLearner::averaged_velocity(
    const std::vector<WeightedSample>& near, const Eigen::Vector3d& T, double wanted) const {
  // The weighted average of the samples whose hand motion points along T.
  Eigen::Vector4d sum_dq = Eigen::Vector4d::Zero();
  Eigen::Vector3d sum_dh = Eigen::Vector3d::Zero();
  double sum_w = 0.0;
  for (const WeightedSample& s : near) {
    const double c = std::max(0.0, s.dh.dot(T) / (s.dh.norm() * T.norm()));
    const double w = s.weight * c * c * c * c;
    sum_w += w;
    sum_dq += w * s.dq;
    sum_dh += w * s.dh;
  }
  if (!(sum_w > 0.0)) return std::nullopt;
  // Per step, the mean joint step moves the hand by the mean hand step: scale it to the speed.
  const double predicted = (sum_dh / sum_w).norm() / options_.step;
  return Eigen::Vector4d((sum_dq / sum_w) / options_.step *
                         (predicted > 0.0 ? wanted / predicted : 0.0));
}

std::optional<Eigen::Vector4d> ReachLearner::jacobian_velocity(
    const std::vector<WeightedSample>& near, const Eigen::Vector3d& T, double wanted,
    MovementType type, const Eigen::Vector4d& q, const body::JointGroupInfo& info) const {
  if (static_cast<int>(near.size()) < options_.jacobian_min_samples) return std::nullopt;
  const auto J = fit_local_jacobian(near, type == MovementType::kElbowLocked);
  if (!J) return std::nullopt;
  const Eigen::Vector3d d = T.normalized() * wanted;
  if (options_.limit_rule == "resolve") {
    return limited_inverse(*J, d, options_.jacobian_damping, q, info,
                           options_.limit_margin_deg * kDeg);
  }
  return damped_inverse(*J, d, options_.jacobian_damping);
}

Eigen::Vector4d ReachLearner::derive_velocity(const Eigen::Vector4d& q, const Eigen::Vector3d& h,
                                              const Eigen::Vector3d& target, MovementType type,
                                              const body::JointGroupInfo& info,
                                              std::mt19937_64& rng, bool* babble) const {
  const Eigen::Vector3d T = target - h;
  const std::vector<WeightedSample> near = samples_near(h);
  const double wanted = std::min(options_.speed, T.norm() / options_.slow_down_seconds);
  const std::optional<Eigen::Vector4d> averaged = averaged_velocity(near, T, wanted);
  const bool chance = std::uniform_real_distribution<double>(0.0, 1.0)(rng) < options_.babble_share;
  std::optional<Eigen::Vector4d> fitted;
  if (!chance && options_.velocity_rule == "local_jacobian") {
    fitted = jacobian_velocity(near, T, wanted, type, q, info);
  }
  *babble = !fitted && (!averaged || chance);
  Eigen::Vector4d v = fitted ? *fitted : *babble ? babble_velocity(type, rng) : *averaged;
  const double fastest = v.cwiseAbs().maxCoeff();
  const double limit = options_.max_joint_speed_deg * kDeg;
  if (fastest > limit) v *= limit / fastest;
  for (int j = 0; j < 4; ++j) {  // a joint at a limit does not push on outwards
    if ((q[j] >= info.upper[j] - 1e-6 && v[j] > 0.0) ||
        (q[j] <= info.lower[j] + 1e-6 && v[j] < 0.0)) {
      v[j] = 0.0;
    }
  }
  if (type == MovementType::kElbowLocked) v[kElbow] = 0.0;
  return v;
}

void ReachLearner::record(const Eigen::Vector3d& h, const Sample& s) {
  const auto field = sample_fields_.activate(h);
  if (field.created) samples_.emplace_back();
  auto& kept = samples_[static_cast<std::size_t>(field.field)];
  kept.push_back(s);
  if (static_cast<int>(kept.size()) > options_.samples_per_field) kept.pop_front();
}

void ReachLearner::learn_end(const Eigen::Vector3d& h, const Eigen::Vector4d& q, ReachMove& out) {
  const auto k = k_.activate(h);
  const auto m = m_.activate(q / kDeg);
  out.new_k_field = k.created;
  out.new_m_field = m.created;
  k_to_m_.ensure_sources(k_.size());
  k_to_m_.add(k.field, m.field, q / kDeg);
}

ReachMove ReachLearner::learn_here(const body::Body& body) {
  ReachMove out;
  out.hand = hand(body);
  out.target = out.hand;
  out.reached = true;
  if (!saturated()) learn_end(out.hand, reach_joints(body.joint_positions(group_)), out);
  return out;
}

ReachMove ReachLearner::move(body::Body& body, const Eigen::Vector3d& target, MovementType type,
                             std::mt19937_64& rng, const std::function<void(double)>& each_step) {
  const body::JointGroupInfo& info = body.joint_group(group_);
  ONTOGENY_CHECK(info.size() == 7, "ReachLearner: arm group '{}' has {} joints, expected 7", group_,
                 info.size());
  const bool learning = !saturated();
  ReachMove out;
  out.target = target;
  std::vector<Eigen::Vector3d> path{hand(body)};
  while (true) {
    const Eigen::VectorXd q = body.joint_positions(group_);
    const Eigen::Vector3d h = fk_.hand_point(q);
    out.error = (target - h).norm();
    if (out.error <= options_.tolerance) {
      out.reached = true;
      break;
    }
    const int n = static_cast<int>(path.size());
    if (n > options_.stuck_steps &&
        (h - path[static_cast<std::size_t>(n - 1 - options_.stuck_steps)]).norm() <
            options_.stuck_distance) {
      out.stuck = true;
      break;
    }
    if (out.steps >= options_.max_steps) break;
    bool babble = false;
    const Eigen::Vector4d v = derive_velocity(reach_joints(q), h, target, type, info, rng, &babble);
    Eigen::VectorXd command = Eigen::VectorXd::Zero(7);
    command.head<4>() = v;
    body.command_velocities(group_, command);
    if (each_step) each_step(out.steps * options_.step);
    body.advance(options_.step);
    const Eigen::VectorXd q_after = body.joint_positions(group_);
    const Eigen::Vector3d h_after = fk_.hand_point(q_after);
    if (learning) record(h, {reach_joints(q_after) - reach_joints(q), h_after - h});
    path.push_back(h_after);
    ++out.steps;
    out.babbles += babble ? 1 : 0;
  }
  body.command_velocities(group_, Eigen::VectorXd::Zero(7));
  out.hand = hand(body);
  if (learning) learn_end(out.hand, reach_joints(body.joint_positions(group_)), out);
  return out;
}

}  // namespace ontogeny::learning::reaching
