#pragma once
// Constrained DOF exploration (paper 002 Sec. II-C): one DOF at a time, home -> h+l -> home ->
// h-l -> home, recording visuo-proprioceptive patterns at 20 Hz only on the way out from home;
// plus one idle sequence at home. 2N+1 sequences for N DOF; no babbling.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "body/body.h"
#include "learning/mtrnn/mtrnn.h"

namespace ontogeny::learning::pas {

// The visual feature of interest, normalised to [0, 1] per image axis (and [0, 1] size for a
// distance cue, if the caller includes one); nullopt when it is not seen.
using FeatureObserver = std::function<std::optional<Eigen::VectorXd>()>;

struct ExplorationOptions {
  double amplitude = 0.15;      // rad, the same l for every DOF ("a few degrees")
  int steps = 10;               // samples after the home sample on each excursion
  double sample_period = 0.05;  // s: 20 Hz, the paper's joint sampling and PAS update rate
  int feature_dims = 2;         // dimension of v_f
  // Asked before every excursion; true ends the exploration there, with ExplorationData::stopped
  // set (its sequences are then too few for a PAS). Unset: every excursion runs.
  std::function<bool()> stop_requested = nullptr;
};

// Maps joint positions to [0, 1] by the group's limits, and back.
struct JointNormaliser {
  Eigen::VectorXd lower, upper;
  Eigen::VectorXd normalise(const Eigen::VectorXd& q) const;
  Eigen::VectorXd joints(const Eigen::VectorXd& p) const;
};

struct ExplorationData {
  std::vector<mtrnn::Sequence> sequences;  // patterns x = [v_f; p], eq. (1)
  std::vector<int> dof;                    // the DOF each sequence moves; -1 for idle
  std::vector<int> direction;              // +1 (to h+l), -1 (to h-l), 0 (idle)
  int feature_dims = 0;
  int samples = 0;          // patterns recorded
  int feature_missing = 0;  // samples where the feature was not seen (previous value kept)
  bool feature_ever_seen = false;
  bool stopped = false;  // ExplorationOptions::stop_requested ended it early
  JointNormaliser normaliser;
};

// Runs the exploration on `group` from `home` (radians). A home outside the limits, a group
// without joints or an observed feature not of options.feature_dims values is a failed check
// (core::InternalError).
ExplorationData explore_constrained(body::Body& body, const std::string& group,
                                    const Eigen::VectorXd& home, const FeatureObserver& observe,
                                    const ExplorationOptions& options = {});

}  // namespace ontogeny::learning::pas
