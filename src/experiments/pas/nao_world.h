#pragma once
// What the two PAS experiments (pas-head, pas-arm) share: the NAO platform's config keys, the
// marker colours and the feature a colour marker gives, and small helpers.

#include <Eigen/Core>
#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "learning/mtrnn/mtrnn.h"
#include "perception/color_blobs.h"
#include "sim/nao_platform.h"

namespace ontogeny::experiments::nao_world {

// robot.arm_link_scale and robot.locked_joints, added to both experiments' schemas.
void add_platform_keys(core::ConfigSchema& schema);
sim::NaoPlatformParams platform_params(const core::Config& config);

// The colours as the robot sees them (models/nao/nao_platform.xml): the orange-red cup (H ~18),
// the green arm-tip marker (H ~120), the blue person marker (H ~226).
perception::HsvRange cup_colour();
perception::HsvRange arm_tip_colour();
perception::HsvRange person_marker_colour();

// The feature a marker gives (paper 002 Sec. III-A): its centroid normalised to [0, 1] per image
// axis and, when `with_size`, its contour size as the distance cue: the contour's extent,
// max(width, height) / image height (larger = nearer; 1 fills the image height). The extent, not
// the area, because the arm's links cross the arm-tip marker and cut strips out of its area
// while its outline keeps the marker's diameter.
Eigen::VectorXd blob_feature(const perception::Blob& blob, int width, int height, bool with_size);

// True if `blob` looks like a whole disc (a spherical marker not cut by anything in front of
// it): its area is at least `fill` of the disc its extent spans.
bool looks_whole(const perception::Blob& blob, double fill = 0.8);

// An MTRNN of paper 002's Table I: io / fast / slow context neurons; every network there has
// time constants 7 (io), 20 (fast) and 20 (slow).
learning::mtrnn::MtrnnConfig table_one_network(int io, int fast_context, int slow_context);
// Training options from the experiment's `prefix`.epochs and `prefix`.learning_rate keys.
learning::mtrnn::TrainingOptions training_options(const core::Config& config,
                                                  const std::string& prefix);

double seconds_since(std::chrono::steady_clock::time_point t0);
// Mean of `values`, null when empty.
nlohmann::json mean_or_null(const std::vector<double>& values);
// Median of `values`, null when empty.
nlohmann::json median_or_null(std::vector<double> values);

}  // namespace ontogeny::experiments::nao_world
