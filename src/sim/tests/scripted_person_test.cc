// ScriptedPerson against closed forms: waypoints at their arrival times, pauses, the two
// interpolation shapes, random scripts (kinds of leg, bounds, determinism), and the occluder pass
// as the NAO's top camera sees it.

#include "sim/scripted_person.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/check.h"
#include "sim/nao_platform.h"

namespace ontogeny::sim {
namespace {

namespace n = nao_names;
using ::testing::HasSubstr;

constexpr double kExact = 1e-12;  // m, positions that are closed forms of the script

ScriptedPerson three_legs(Interpolation interpolation) {
  return ScriptedPerson(Eigen::Vector3d(0, 0, 0),
                        {{Eigen::Vector3d(1, 0, 0), 2.0, 1.0},
                         {Eigen::Vector3d(1, 2, 0), 0.5, 0.0},
                         {Eigen::Vector3d(1, 2, 3), 1.0, 0.5}},
                        interpolation);
}

TEST(ScriptedPerson, PassesThroughWaypointsAtArrivalTimes) {
  for (auto interpolation : {Interpolation::kLinear, Interpolation::kMinimumJerk}) {
    const auto s = three_legs(interpolation);
    EXPECT_DOUBLE_EQ(s.arrival_time(0), 2.0);
    EXPECT_DOUBLE_EQ(s.arrival_time(1), 3.5);
    EXPECT_DOUBLE_EQ(s.arrival_time(2), 4.5);
    EXPECT_DOUBLE_EQ(s.total_duration(), 5.0);
    EXPECT_LT((s.position_at(-1) - s.start()).norm(), kExact);
    EXPECT_LT((s.position_at(0) - s.start()).norm(), kExact);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT((s.position_at(s.arrival_time(i)) - s.waypoints()[i].p_W).norm(), kExact) << i;
    }
    // Halfway along a leg both shapes are at the midpoint (min-jerk is symmetric).
    EXPECT_LT((s.position_at(1.0) - Eigen::Vector3d(0.5, 0, 0)).norm(), kExact);
    EXPECT_FALSE(s.finished(4.99));
    EXPECT_TRUE(s.finished(5.0));
    EXPECT_LT((s.position_at(100) - Eigen::Vector3d(1, 2, 3)).norm(), kExact);
  }
}

TEST(ScriptedPerson, PausesHoldStill) {
  const auto s = three_legs(Interpolation::kMinimumJerk);
  for (double t = 2.0; t <= 3.0; t += 0.05) {
    EXPECT_EQ(s.position_at(t), Eigen::Vector3d(1, 0, 0)) << t;
  }
  EXPECT_NE(s.position_at(3.05), Eigen::Vector3d(1, 0, 0));  // moving again
}

TEST(ScriptedPerson, InterpolationShapes) {
  const ScriptedPerson linear(Eigen::Vector3d::Zero(), {{Eigen::Vector3d(4, 0, 0), 2.0, 0.0}},
                              Interpolation::kLinear);
  const ScriptedPerson smooth(Eigen::Vector3d::Zero(), {{Eigen::Vector3d(4, 0, 0), 2.0, 0.0}},
                              Interpolation::kMinimumJerk);
  for (double u : {0.1, 0.25, 0.6, 0.9}) {
    EXPECT_NEAR(linear.position_at(2 * u).x(), 4 * u, kExact);
    const double s = 10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5);
    EXPECT_NEAR(smooth.position_at(2 * u).x(), 4 * s, kExact);
  }
  // Minimum jerk starts and ends at rest: finite-difference speed near the ends ~ 0.
  const double h = 1e-4;
  EXPECT_LT((smooth.position_at(h) - smooth.position_at(0)).norm() / h, 1e-6);
  EXPECT_LT((smooth.position_at(2) - smooth.position_at(2 - h)).norm() / h, 1e-6);
}

TEST(ScriptedPerson, RejectsBadLegs) {
  // The caller's bugs: failed checks (core::InternalError).
  EXPECT_THROW(ScriptedPerson(Eigen::Vector3d::Zero(), {{Eigen::Vector3d::Zero(), -1.0, 0.0}}),
               core::InternalError);
  EXPECT_THROW(ScriptedPerson(Eigen::Vector3d::Zero(), {{Eigen::Vector3d::Zero(), 1.0, NAN}}),
               core::InternalError);
  // A jump (duration 0) is allowed.
  const ScriptedPerson jump(Eigen::Vector3d::Zero(), {{Eigen::Vector3d(1, 0, 0), 0.0, 1.0}});
  EXPECT_EQ(jump.position_at(0.5), Eigen::Vector3d(1, 0, 0));
  std::mt19937_64 rng(1);
  EXPECT_THROW(ScriptedPerson::random_script(rng, {}, 3), core::InternalError);
  RandomScriptOptions bad;
  bad.min_pause = 3;
  try {
    ScriptedPerson::random_script(rng, {Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()}, 3, bad);
    FAIL() << "no exception";
  } catch (const core::InternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("min_pause"));
  }
}

// The person's box in front of the NAO (where the arm can almost reach and the camera sees).
PositionBox front_box() {
  return {Eigen::Vector3d(0.15, -0.2, 0.28), Eigen::Vector3d(0.45, 0.05, 0.45)};
}

TEST(ScriptedPerson, RandomScriptHasPausesSuddenMovesAndDepthChanges) {
  const PositionBox box = front_box();
  const RandomScriptOptions o;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    const auto s = ScriptedPerson::random_script(rng, box, 8, o);
    ASSERT_EQ(s.waypoints().size(), 8u);
    int pauses = 0, sudden = 0, depth = 0;
    Eigen::Vector3d at = s.start();
    for (const auto& w : s.waypoints()) {
      EXPECT_TRUE((w.p_W.array() >= box.lo.array()).all() &&
                  (w.p_W.array() <= box.hi.array()).all())
          << w.p_W.transpose();
      pauses += w.pause >= o.min_pause;
      sudden += w.duration <= o.sudden_max_duration;
      // A depth leg: only x changes, by at least a quarter of the box's depth.
      const Eigen::Vector3d d = w.p_W - at;
      depth += d.y() == 0 && d.z() == 0 && std::abs(d.x()) >= 0.25 * (box.hi.x() - box.lo.x());
      at = w.p_W;
    }
    EXPECT_GE(pauses, 1) << "seed " << seed;
    EXPECT_GE(sudden, 1) << "seed " << seed;
    EXPECT_GE(depth, 1) << "seed " << seed;
  }
}

TEST(ScriptedPerson, SameSeedSameScript) {
  auto script = [](std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    return ScriptedPerson::random_script(rng, front_box(), 6);
  };
  const auto a = script(42), b = script(42), c = script(43);
  ASSERT_EQ(a.waypoints().size(), b.waypoints().size());
  EXPECT_EQ(a.start(), b.start());
  for (std::size_t i = 0; i < a.waypoints().size(); ++i) {
    EXPECT_EQ(a.waypoints()[i].p_W, b.waypoints()[i].p_W);
    EXPECT_EQ(a.waypoints()[i].duration, b.waypoints()[i].duration);
    EXPECT_EQ(a.waypoints()[i].pause, b.waypoints()[i].pause);
  }
  EXPECT_NE(a.start(), c.start());
}

// The occluder pass: at the middle of the pass the blue marker projects inside the occluder's
// projected box and is farther from the lens than the occluder: hidden. At both ends it is not.
TEST(ScriptedPerson, OccluderPassHidesTheMarkerHalfway) {
  auto body = make_nao_platform();
  const Eigen::Vector3d occluder(0.35, -0.02, 0.34);
  body->world().set_mocap_position(n::kOccluderBody, occluder);
  const Eigen::Vector3d lens = body->world().site_position(n::kTopCameraSite);
  const auto legs = ScriptedPerson::occluder_pass(lens, occluder, 0.1, 0.18, 1.0, 1.5, 0.5);
  const ScriptedPerson person(body->world().body_position(n::kPersonMarkerBody), legs);
  const double t_mid = person.arrival_time(0) + legs[0].pause + 0.5 * legs[1].duration;

  // The occluder's projected box: the bounding box of its eight corners.
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (int c = 0; c < 8; ++c) {
    Eigen::Vector3d corner = occluder;
    for (int k = 0; k < 3; ++k) corner[k] += ((c >> k) & 1 ? 1 : -1) * kNaoOccluderHalfSize[k];
    const auto uv = body->world().project_to_pixels(n::kTopCamera, corner);
    ASSERT_TRUE(uv.has_value());
    lo = lo.cwiseMin(*uv);
    hi = hi.cwiseMax(*uv);
  }
  auto hidden = [&](double t) {
    person.apply(*body, n::kPersonMarkerBody, t);
    const Eigen::Vector3d p = body->world().body_position(n::kPersonMarkerBody);
    const auto uv = body->world().project_to_pixels(n::kTopCamera, p);
    EXPECT_TRUE(uv.has_value());
    const bool inside = (uv->array() >= lo.array()).all() && (uv->array() <= hi.array()).all();
    return inside && (p - lens).norm() > (occluder - lens).norm();
  };
  for (double t : {person.arrival_time(0), t_mid, person.arrival_time(1)}) {
    const auto uv = body->world().project_to_pixels(n::kTopCamera, person.position_at(t));
    std::cout << "pass at t = " << t << " s: marker " << person.position_at(t).transpose()
              << " projects to " << uv->transpose() << " px; occluder box " << lo.transpose()
              << " .. " << hi.transpose() << " px\n";
  }
  EXPECT_TRUE(hidden(t_mid));
  EXPECT_FALSE(hidden(person.arrival_time(0)));
  EXPECT_FALSE(hidden(person.arrival_time(1)));
  // The renderer agrees: no blue pixel halfway, a blue blob at its end.
  auto blue_pixels = [&](double t) {
    person.apply(*body, n::kPersonMarkerBody, t);
    const auto img = body->capture_rgb(n::kTopCamera);
    int count = 0;
    for (int i = 0; i < img.width * img.height; ++i) {
      const std::uint8_t* px = &img.pixels[3 * i];
      count += px[2] > 120 && px[2] > 2 * px[0] && px[2] > 1.5 * px[1];
    }
    return count;
  };
  EXPECT_EQ(blue_pixels(t_mid), 0);
  EXPECT_GT(blue_pixels(person.arrival_time(1)), 100);  // A lies left of the image, B in it
}

TEST(ScriptedPerson, OccluderPassRejectsAVerticalLineOfSight) {
  EXPECT_THROW(ScriptedPerson::occluder_pass(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero(), 0.1,
                                             0.1, 1, 1),
               core::InternalError);
}

}  // namespace
}  // namespace ontogeny::sim
