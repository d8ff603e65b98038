#pragma once
// Conformance kit for MujocoBody models: the checks every robot model must pass, in one line.
//
//   ONTOGENY_SIM_CONFORMANCE(HandEyeDefault, handeye_expectations(),
//                            [] { return make_handeye_platform(); });
//
// defines the GoogleTest cases HandEyeDefault.{Loads, NamesAndDimensions, ResetIsDeterministic,
// NoNaNUnderRandomCommands, RendersFrames, Kinematics}. The factory is the trailing macro argument,
// so it may contain commas.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "sim/mujoco_body.h"

namespace ontogeny::sim::testing {

using BodyFactory = std::function<std::unique_ptr<MujocoBody>()>;

// What an experiment relies on.
struct ConformanceExpectations {
  std::map<std::string, int> groups;  // group name -> number of joints
  std::vector<std::string> cameras;
  std::vector<std::string> touch_sensors;
  std::vector<std::string> frames;  // Body frames (frame_names) the experiment uses
  int control_periods = 300;        // length of the random command sequences
  std::uint64_t seed = 20240601;
};

namespace detail {

// Random command within limits: a position set-point, or a velocity of up to 2 rad/s.
inline void random_command(MujocoBody& body, std::mt19937_64& rng) {
  for (const auto& name : body.joint_group_names()) {
    const auto& g = body.joint_group(name);
    Eigen::VectorXd x(g.size());
    if (std::bernoulli_distribution(0.7)(rng)) {
      for (int j = 0; j < g.size(); ++j) {
        x[j] = std::uniform_real_distribution<double>(g.lower[j], g.upper[j])(rng);
      }
      body.command_positions(name, x);
    } else {
      for (int j = 0; j < g.size(); ++j) x[j] = std::uniform_real_distribution<double>(-2, 2)(rng);
      body.command_velocities(name, x);
    }
  }
}

// Joint positions of every group after each of `periods` random commands.
inline std::vector<Eigen::VectorXd> run_sequence(MujocoBody& body, int periods,
                                                 std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::VectorXd> trace;
  for (int i = 0; i < periods; ++i) {
    if (i % 20 == 0) random_command(body, rng);
    body.advance(body.control_period());
    for (const auto& name : body.joint_group_names()) {
      trace.push_back(body.joint_positions(name));
      trace.push_back(body.joint_velocities(name));
    }
  }
  return trace;
}

inline void expect_same_trace(const std::vector<Eigen::VectorXd>& a,
                              const std::vector<Eigen::VectorXd>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].size(), b[i].size());
    for (int j = 0; j < a[i].size(); ++j) {
      // Bit for bit: EXPECT_EQ, not NEAR.
      ASSERT_EQ(a[i][j], b[i][j]) << "sample " << i << " joint " << j;
    }
  }
}

}  // namespace detail

inline void check_loads(const BodyFactory& factory) {
  std::unique_ptr<MujocoBody> body;
  ASSERT_NO_THROW(body = factory());
  ASSERT_NE(body, nullptr);
  EXPECT_EQ(body->time(), 0.0);
  EXPECT_GT(body->timestep(), 0.0);
  EXPECT_GE(body->control_period(), body->timestep());
}

inline void check_names_and_dimensions(const BodyFactory& factory,
                                       const ConformanceExpectations& expect) {
  auto body = factory();
  for (const auto& [name, size] : expect.groups) {
    ASSERT_NO_THROW(body->joint_group(name)) << "group " << name;
    const auto& g = body->joint_group(name);
    EXPECT_EQ(g.name, name);
    EXPECT_EQ(g.size(), size) << "group " << name;
    ASSERT_EQ(g.lower.size(), g.size());
    ASSERT_EQ(g.upper.size(), g.size());
    for (int j = 0; j < g.size(); ++j) EXPECT_LT(g.lower[j], g.upper[j]) << g.joints[j];
    EXPECT_EQ(body->joint_positions(name).size(), g.size());
    EXPECT_EQ(body->joint_velocities(name).size(), g.size());
  }
  const auto group_names = body->joint_group_names();
  EXPECT_EQ(std::set<std::string>(group_names.begin(), group_names.end()).size(),
            group_names.size())
      << "group names repeat";
  const auto cams = body->camera_names();
  for (const auto& cam : expect.cameras) {
    EXPECT_NE(std::find(cams.begin(), cams.end(), cam), cams.end()) << "camera " << cam;
    const auto k = body->camera_intrinsics(cam);
    EXPECT_GT(k.width, 0);
    EXPECT_GT(k.height, 0);
    EXPECT_GT(k.fx, 0);
    EXPECT_GT(k.fy, 0);
  }
  const auto touch = body->touch_sensor_names();
  for (const auto& s : expect.touch_sensors) {
    EXPECT_NE(std::find(touch.begin(), touch.end(), s), touch.end()) << "touch sensor " << s;
    EXPECT_EQ(body->touch(s), 0.0) << "touch sensor " << s << " reads at rest";
  }
  EXPECT_THROW(body->joint_group("no_such_group"), body::UnknownNameError);
  EXPECT_THROW(body->touch("no_such_sensor"), body::UnknownNameError);
  EXPECT_THROW(body->camera_intrinsics("no_such_camera"), body::UnknownNameError);
}

inline void check_reset_deterministic(const BodyFactory& factory,
                                      const ConformanceExpectations& expect) {
  auto body = factory();
  body->reset();
  const auto first = detail::run_sequence(*body, expect.control_periods, expect.seed);
  body->reset();
  EXPECT_EQ(body->time(), 0.0);
  const auto second = detail::run_sequence(*body, expect.control_periods, expect.seed);
  detail::expect_same_trace(first, second);
  // A fresh instance behaves the same as a reset one.
  auto other = factory();
  detail::expect_same_trace(first,
                            detail::run_sequence(*other, expect.control_periods, expect.seed));
}

inline void check_no_nan(const BodyFactory& factory, const ConformanceExpectations& expect) {
  auto body = factory();
  std::vector<Eigen::VectorXd> trace;
  ASSERT_NO_THROW(trace = detail::run_sequence(*body, 2 * expect.control_periods, expect.seed + 1));
  for (const auto& x : trace) EXPECT_TRUE(x.allFinite());
  for (const auto& s : expect.touch_sensors) EXPECT_TRUE(std::isfinite(body->touch(s)));
  EXPECT_EQ(body->physics_steps(),
            static_cast<std::uint64_t>(std::llround(2 * expect.control_periods *
                                                    body->control_period() / body->timestep())));
}

inline void check_renders(const BodyFactory& factory, const ConformanceExpectations& expect) {
  auto body = factory();
  for (const auto& cam : expect.cameras) {
    const auto k = body->camera_intrinsics(cam);
    const auto rgb = body->capture_rgb(cam);
    ASSERT_EQ(rgb.width, k.width);
    ASSERT_EQ(rgb.height, k.height);
    ASSERT_EQ(rgb.pixels.size(), static_cast<std::size_t>(k.width) * k.height * 3);
    bool varied = false;
    for (std::size_t i = 3; i < rgb.pixels.size() && !varied; ++i) {
      varied = rgb.pixels[i] != rgb.pixels[i % 3];
    }
    EXPECT_TRUE(varied) << "camera " << cam << " rendered a single colour";
    const auto depth = body->capture_depth(cam);
    EXPECT_EQ(depth.width, k.width);
    EXPECT_EQ(depth.height, k.height);
    EXPECT_EQ(depth.metres.size(), static_cast<std::size_t>(k.width) * k.height);
  }
}

// The body's kinematics (body::Body's frames) against two oracles: the world probe's site of the
// same name (a MujocoBody frame is a site, read bit for bit), and central finite differences of
// frame_pose for every joint of every group, at the middle of the joint ranges (clear of the
// limits, which would clamp the steps). Also: each rotation is one, and unknown names throw.
inline void check_kinematics(const BodyFactory& factory, const ConformanceExpectations& expect) {
  constexpr double kStep = 1e-6;         // rad or m, finite-difference step
  constexpr double kJacobianTol = 1e-6;  // per unit joint rate: Jacobian vs finite differences
  constexpr double kRotationTol = 1e-9;  // |R^T R - I|, |det R - 1|
  auto body = factory();
  const auto frames = body->frame_names();
  for (const auto& f : expect.frames) {
    EXPECT_NE(std::find(frames.begin(), frames.end(), f), frames.end()) << "frame " << f;
  }
  EXPECT_THROW(body->frame_pose("no_such_frame"), body::UnknownNameError);
  EXPECT_THROW(body->frame_jacobian("no_such_frame", body->joint_group_names().front()),
               body::UnknownNameError);
  for (const auto& f : frames) {
    EXPECT_THROW(body->frame_jacobian(f, "no_such_group"), body::UnknownNameError) << f;
  }
  for (const auto& group : body->joint_group_names()) {
    const auto& g = body->joint_group(group);
    const Eigen::VectorXd q = 0.5 * (g.lower + g.upper);
    for (const auto& f : frames) {
      body->world().set_joint_positions(group, q);
      const Eigen::Isometry3d X = body->frame_pose(f);
      const Eigen::Matrix3d R = X.linear();
      EXPECT_EQ(Eigen::Vector3d(X.translation()), body->world().site_position(f)) << f;
      EXPECT_EQ(R, body->world().site_rotation(f)) << f;
      EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), kRotationTol) << f;
      EXPECT_NEAR(R.determinant(), 1.0, kRotationTol) << f;
      const Eigen::MatrixXd J = body->frame_jacobian(f, group);
      ASSERT_EQ(J.rows(), 6) << f;
      ASSERT_EQ(J.cols(), g.size()) << f << " in " << group;
      for (int j = 0; j < g.size(); ++j) {
        auto pose_at = [&](double dq) {
          Eigen::VectorXd qj = q;
          qj[j] += dq;
          body->world().set_joint_positions(group, qj);
          return body->frame_pose(f);
        };
        const Eigen::Isometry3d plus = pose_at(kStep), minus = pose_at(-kStep);
        const Eigen::Vector3d v = (plus.translation() - minus.translation()) / (2 * kStep);
        const Eigen::AngleAxisd turn(plus.linear() * minus.linear().transpose());
        const Eigen::Vector3d w = turn.axis() * turn.angle() / (2 * kStep);
        EXPECT_LT((J.col(j).head<3>() - v).norm(), kJacobianTol)
            << f << " joint " << g.joints[j] << ": " << J.col(j).head<3>().transpose() << " vs "
            << v.transpose();
        EXPECT_LT((J.col(j).tail<3>() - w).norm(), kJacobianTol)
            << f << " joint " << g.joints[j] << ": " << J.col(j).tail<3>().transpose() << " vs "
            << w.transpose();
      }
    }
  }
}

}  // namespace ontogeny::sim::testing

#define ONTOGENY_SIM_CONFORMANCE(Suite, expectations, ...)                           \
  TEST(Suite, Loads) { ::ontogeny::sim::testing::check_loads(__VA_ARGS__); }         \
  TEST(Suite, NamesAndDimensions) {                                                  \
    ::ontogeny::sim::testing::check_names_and_dimensions(__VA_ARGS__, expectations); \
  }                                                                                  \
  TEST(Suite, ResetIsDeterministic) {                                                \
    ::ontogeny::sim::testing::check_reset_deterministic(__VA_ARGS__, expectations);  \
  }                                                                                  \
  TEST(Suite, NoNaNUnderRandomCommands) {                                            \
    ::ontogeny::sim::testing::check_no_nan(__VA_ARGS__, expectations);               \
  }                                                                                  \
  TEST(Suite, RendersFrames) {                                                       \
    ::ontogeny::sim::testing::check_renders(__VA_ARGS__, expectations);              \
  }                                                                                  \
  TEST(Suite, Kinematics) { ::ontogeny::sim::testing::check_kinematics(__VA_ARGS__, expectations); }
