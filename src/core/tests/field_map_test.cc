#include "core/field_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/check.h"

namespace ontogeny::core {
namespace {

constexpr double kTight = 1e-12;

FieldMap grid20() {
  return FieldMap::grid("vmm", Eigen::Vector2d(-0.5, -0.3), Eigen::Vector2d(0.5, 0.3), {20, 20},
                        1.0);
}

TEST(FieldMapGrid, ScalesInputToZeroToNineteen) {
  // Paper 001 eq. 1-2: the input range maps linearly onto [0, 19].
  const FieldMap map = grid20();
  EXPECT_EQ(map.capacity(), 400);
  EXPECT_NEAR(map.to_map_units(Eigen::Vector2d(-0.5, -0.3)).norm(), 0.0, kTight);
  const Eigen::VectorXd top = map.to_map_units(Eigen::Vector2d(0.5, 0.3));
  EXPECT_NEAR(top[0], 19.0, kTight);
  EXPECT_NEAR(top[1], 19.0, kTight);
  const Eigen::Vector2d p(0.123, -0.21);
  EXPECT_NEAR((map.to_raw_units(map.to_map_units(p)) - p).norm(), 0.0, kTight);
}

TEST(FieldMapGrid, CoveringMatchesBruteForceDistance) {
  // Two implementations agree: covering() against a direct distance test over all centres.
  const FieldMap map = grid20();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(-0.5, 0.5), uy(-0.3, 0.3);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    const Eigen::VectorXd m = map.to_map_units(p);
    std::vector<int> expected;
    for (int i = 0; i < map.capacity(); ++i) {
      if ((map.field(i).centre - m).norm() < map.field(i).radius) expected.push_back(i);
    }
    std::vector<int> got;
    double last = 2.0;
    for (const Activation& a : map.covering(p)) {
      got.push_back(a.field);
      EXPECT_LE(a.strength, last);  // strongest first
      EXPECT_GT(a.strength, 0.0);
      EXPECT_LE(a.strength, 1.0);
      last = a.strength;
    }
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, expected);
    // With radius 1 cell every interior point is covered, and the nearest field is among them.
    ASSERT_FALSE(got.empty());
    EXPECT_THAT(got, ::testing::Contains(map.nearest(p)));
  }
}

TEST(FieldMapGrid, StrengthIsOneAtCentreAndFallsLinearly) {
  const FieldMap map = grid20();
  const int i = 7 * 20 + 3;  // column 3, row 7 (dimension 0 fastest)
  const Eigen::VectorXd c = map.to_raw_units(map.field(i).centre);
  auto strength_at = [&](const Eigen::VectorXd& p) {
    for (const Activation& a : map.covering(p)) {
      if (a.field == i) return a.strength;
    }
    return 0.0;
  };
  EXPECT_NEAR(strength_at(c), 1.0, kTight);
  const Eigen::Vector2d half(0.5 * map.unit()[0], 0.0);  // half a cell along x
  EXPECT_NEAR(strength_at(c + half), 0.5, 1e-9);
  EXPECT_EQ(strength_at(c + 2.0 * half), 0.0);  // the rim is outside
}

TEST(FieldMapGrid, WorksInFourDimensions) {
  // Paper 000 reuses the maps in 3-D and 4-D spaces.
  const FieldMap map =
      FieldMap::grid("arm", Eigen::Vector4d::Zero(), Eigen::Vector4d::Ones(), {3, 4, 5, 6}, 0.9);
  EXPECT_EQ(map.capacity(), 3 * 4 * 5 * 6);
  const Eigen::Vector4d p(0.5, 1.0 / 3.0, 0.25, 0.2);  // exactly on a field centre
  const auto act = map.covering(p);
  ASSERT_FALSE(act.empty());
  EXPECT_NEAR(act.front().strength, 1.0, 1e-9);
  EXPECT_NEAR((map.to_raw_units(map.field(act.front().field).centre) - p).norm(), 0.0, 1e-9);
  try {
    map.covering(Eigen::Vector2d(0, 0));
    FAIL() << "expected an InternalError";
  } catch (const InternalError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("FieldMap(arm): input has dimension 2, expected 4"));
  }
}

TEST(FieldMapGrid, CentresInBoxSelectsExactlyTheInteriorCentres) {
  // Paper 001 eq. 12: the PVS selects VMM fields whose centres fall in a square area.
  const FieldMap map = grid20();
  const Eigen::Vector2d lo(-0.1, -0.1), hi(0.1, 0.05);
  int expected = 0;
  for (int i = 0; i < map.capacity(); ++i) {
    const Eigen::VectorXd c = map.to_raw_units(map.field(i).centre);
    if ((c.array() >= lo.array()).all() && (c.array() <= hi.array()).all()) ++expected;
  }
  EXPECT_GT(expected, 0);
  EXPECT_EQ(static_cast<int>(map.centres_in_box(lo, hi).size()), expected);
}

TEST(FieldMapPolar, FieldsGrowTowardThePeripheryAndCoverTheRetina) {
  const double R = 160.0;
  const FieldMap map = FieldMap::polar("vm", R, 20, 20);
  EXPECT_EQ(map.capacity(), 400);
  // Radius grows monotonically with eccentricity, ring by ring.
  double last_radius = 0.0;
  for (int ring = 0; ring < 20; ++ring) {
    const Field& f = map.field(ring * 20);
    EXPECT_GE(f.radius, last_radius);
    last_radius = f.radius;
  }
  EXPECT_GT(map.field(19 * 20).radius, 10.0 * map.field(0).radius);
  // Every point of the retina disc is covered by at least one field (property).
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int tested = 0;
  while (tested < 2000) {
    const Eigen::Vector2d p(R * u(rng), R * u(rng));
    if (p.norm() > R * 0.95) continue;
    ++tested;
    EXPECT_FALSE(map.covering(p).empty()) << "uncovered point " << p.transpose();
  }
  // More fields per unit area at the centre than in the periphery.
  const auto centre_fields = map.centres_in_box(Eigen::Vector2d(-20, -20), Eigen::Vector2d(20, 20));
  const auto edge_fields = map.centres_in_box(Eigen::Vector2d(100, -20), Eigen::Vector2d(140, 20));
  EXPECT_GT(centre_fields.size(), 4 * edge_fields.size());
}

TEST(FieldMap, SetMotorMarksLearned) {
  FieldMap map = grid20();
  EXPECT_EQ(map.learned_count(), 0);
  map.set_motor(5, Eigen::Vector2d(0.1, 0.2));
  map.set_motor(5, Eigen::Vector2d(0.3, 0.4));
  EXPECT_EQ(map.learned_count(), 1);
  EXPECT_EQ(map.field(5).uses, 2);
  EXPECT_EQ(map.field(5).motor, Eigen::VectorXd(Eigen::Vector2d(0.3, 0.4)));
  map.clear_learning();
  EXPECT_EQ(map.learned_count(), 0);
}

TEST(LinkSet, CountsNewAndMultipleLinks) {
  // Paper 001 Fig. 13: a "new link" is a source field's first link; further links from an already
  // linked source field are "multiple links".
  LinkSet links(10);
  EXPECT_EQ(links.add(3, 7, Eigen::Vector2d(1, 2)), LinkKind::kNew);
  EXPECT_EQ(links.add(3, 8, Eigen::Vector2d(1, 3)), LinkKind::kMultiple);
  EXPECT_EQ(links.add(3, 7, Eigen::Vector2d(9, 9)), LinkKind::kExisting);
  EXPECT_EQ(links.add(4, 7, Eigen::Vector2d(1, 2)), LinkKind::kNew);
  EXPECT_EQ(links.new_count(), 2);
  EXPECT_EQ(links.multiple_count(), 1);
  EXPECT_EQ(links.size(), 3);
  EXPECT_EQ(links.linked_source_count(), 2);
  EXPECT_TRUE(links.linked(3, 8));
  EXPECT_FALSE(links.linked(8, 3));
  EXPECT_EQ(links.links_from(3).size(), 2u);
  // The existing link keeps its first motor value.
  EXPECT_EQ(links.links()[static_cast<std::size_t>(links.links_from(3)[0])].motor,
            Eigen::VectorXd(Eigen::Vector2d(1, 2)));
  EXPECT_THROW(links.add(10, 1, Eigen::Vector2d(0, 0)), std::out_of_range);
}

TEST(MergeMotor, IsTheWeightedMean) {
  // Closed form: weights 1 and 3 put the result three quarters of the way to the second value.
  const Eigen::VectorXd m =
      merge_motor({{1.0, Eigen::Vector2d(0.0, 4.0)}, {3.0, Eigen::Vector2d(4.0, 0.0)}});
  EXPECT_NEAR(m[0], 3.0, kTight);
  EXPECT_NEAR(m[1], 1.0, kTight);
  // A single value merges to itself; the result is invariant to scaling all weights.
  EXPECT_EQ(merge_motor({{0.2, Eigen::Vector2d(1, 2)}}), Eigen::VectorXd(Eigen::Vector2d(1, 2)));
  const Eigen::VectorXd scaled =
      merge_motor({{10.0, Eigen::Vector2d(0.0, 4.0)}, {30.0, Eigen::Vector2d(4.0, 0.0)}});
  EXPECT_NEAR((scaled - m).norm(), 0.0, kTight);
  EXPECT_THROW(merge_motor({}), InternalError);
  EXPECT_THROW(merge_motor({{0.0, Eigen::Vector2d(1, 2)}}), InternalError);
}

TEST(MergeLinkedMotor, IsTheSourceStrengthWeightedMeanOfTheLinkedTargets) {
  // Closed form: source 0 (strength 0.75) links targets 1 and 2, source 1 (strength 0.25) links
  // target 2 again; target 3 is linked but unlearned. Weights: t1 0.75, t2 0.75 + 0.25.
  FieldMap targets = FieldMap::grid("HSM", Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), {2, 2}, 1);
  targets.set_motor(1, Eigen::Vector2d(0.0, 4.0));
  targets.set_motor(2, Eigen::Vector2d(4.0, 0.0));
  LinkSet links(2);
  links.add(0, 1, Eigen::Vector2d::Zero());
  links.add(0, 2, Eigen::Vector2d::Zero());
  links.add(1, 2, Eigen::Vector2d::Zero());
  links.add(1, 3, Eigen::Vector2d::Zero());
  const std::vector<Activation> sources{{0, 0.75, 0.25}, {1, 0.25, 0.75}};
  const auto m = merge_linked_motor(sources, links, targets);
  ASSERT_TRUE(m.has_value());
  const Eigen::Vector2d expected =
      (0.75 * Eigen::Vector2d(0, 4) + 1.0 * Eigen::Vector2d(4, 0)) / 1.75;
  EXPECT_NEAR((*m - expected).norm(), 0.0, kTight);
  // Only the unlearned target invoked, or no source active: nothing to reach with.
  EXPECT_FALSE(merge_linked_motor({{1, 1.0, 0.0}}, LinkSet(2), targets).has_value());
  LinkSet only_unlearned(2);
  only_unlearned.add(0, 3, Eigen::Vector2d::Zero());
  EXPECT_FALSE(merge_linked_motor({{0, 1.0, 0.0}}, only_unlearned, targets).has_value());
  EXPECT_FALSE(merge_linked_motor({}, links, targets).has_value());
}

TEST(MergeMotor, LocalLinearIsExactForAffineMaps) {
  // Oracle: motor = A p + b exactly; the fit must return A at + b whatever the weights.
  Eigen::Matrix2d A;
  A << 0.7, -0.2, 0.1, 1.3;
  const Eigen::Vector2d b(0.05, -0.4);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0), w(0.1, 1.0);
  std::vector<PlacedMotor> values;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector2d p(u(rng), u(rng));
    values.push_back({w(rng), p, A * p + b});
  }
  const Eigen::Vector2d at(0.3, -0.6);
  EXPECT_NEAR((merge_motor_local_linear(values, at) - (A * at + b)).norm(), 0.0, 1e-9);
  // The plain weighted mean is biased here: the linear correction is doing real work.
  std::vector<WeightedMotor> plain;
  for (const auto& v : values) plain.push_back({v.weight, v.motor});
  EXPECT_GT((merge_motor(plain) - (A * at + b)).norm(), 0.05);
}

TEST(MergeMotor, LocalLinearFallsBackToTheMeanWhenPositionsAreDegenerate) {
  // Two samples cannot fix a 2-D affine map; collinear samples neither.
  const std::vector<PlacedMotor> two{{1.0, Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 0)},
                                     {1.0, Eigen::Vector2d(1, 0), Eigen::Vector2d(2, 2)}};
  EXPECT_NEAR((merge_motor_local_linear(two, Eigen::Vector2d(5, 5)) - Eigen::Vector2d(1, 1)).norm(),
              0.0, kTight);
  const std::vector<PlacedMotor> line{{1.0, Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 0)},
                                      {1.0, Eigen::Vector2d(1, 1), Eigen::Vector2d(3, 3)},
                                      {1.0, Eigen::Vector2d(2, 2), Eigen::Vector2d(6, 6)}};
  EXPECT_NEAR(
      (merge_motor_local_linear(line, Eigen::Vector2d(0, 9)) - Eigen::Vector2d(3, 3)).norm(), 0.0,
      kTight);
  // Far outside the samples an affine fit extrapolates; the merge keeps the mean instead.
  const std::vector<PlacedMotor> tri{{1.0, Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 0)},
                                     {1.0, Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 0)},
                                     {1.0, Eigen::Vector2d(0, 1), Eigen::Vector2d(0, 1)}};
  EXPECT_NEAR(
      (merge_motor_local_linear(tri, Eigen::Vector2d(0.2, 0.3)) - Eigen::Vector2d(0.2, 0.3)).norm(),
      0.0, 1e-9);
  EXPECT_NEAR(
      (merge_motor_local_linear(tri, Eigen::Vector2d(20, 20)) - Eigen::Vector2d(1, 1) / 3.0).norm(),
      0.0, 1e-9);
}

TEST(SampledFieldMap, KeepsEachFieldsBestSampleAndRaisesErrors) {
  SampledFieldMap m(FieldMap::polar("retina", 100.0, 4, 8));
  EXPECT_EQ(m.map().learned_count(), 0);
  EXPECT_TRUE(std::isinf(m.error(3)));
  EXPECT_FALSE(m.motor_near(Eigen::Vector2d(10, 0), 2.0).has_value());
  EXPECT_TRUE(m.offer(3, Eigen::Vector2d(1, 2), Eigen::Vector2d(0.1, 0.2), 5.0));
  EXPECT_FALSE(m.offer(3, Eigen::Vector2d(2, 2), Eigen::Vector2d(0.3, 0.3), 6.0));  // worse
  EXPECT_EQ(m.map().field(3).motor, Eigen::VectorXd(Eigen::Vector2d(0.1, 0.2)));
  EXPECT_TRUE(m.offer(3, Eigen::Vector2d(2, 2), Eigen::Vector2d(0.3, 0.3), 4.0));  // better
  EXPECT_EQ(m.sample_at(3), Eigen::VectorXd(Eigen::Vector2d(2, 2)));
  EXPECT_EQ(m.map().field(3).uses, 2);
  m.raise_error(3, 1.0);  // lower than the estimate: no change
  EXPECT_EQ(m.error(3), 4.0);
  m.raise_error(3, 9.0);
  EXPECT_EQ(m.error(3), 9.0);
}

TEST(SampledFieldMap, MotorNearIsExactForAnAffineMotorOnAGrid) {
  // Oracle: samples of an affine function, off the field centres, merge to its value.
  SampledFieldMap m(
      FieldMap::grid("motor", Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1), {9, 9}, 1.0));
  const Eigen::Matrix2d A{{0.5, -0.2}, {0.1, 0.3}};
  const Eigen::Vector2d b(0.05, -0.02);
  for (int i = 0; i < m.map().capacity(); ++i) {
    const Eigen::VectorXd p = m.map().to_raw_units(m.map().field(i).centre) +
                              Eigen::Vector2d(0.03 * (i % 3), -0.02 * (i % 5));
    m.offer(i, p, A * p + b, 0.0);
  }
  const Eigen::Vector2d at(0.37, -0.41);
  const auto merged = m.motor_near(at, 1.5);
  ASSERT_TRUE(merged.has_value());
  EXPECT_NEAR((*merged - (A * at + b)).norm(), 0.0, 1e-9);
  // `use` filters the fields: none allowed, nothing merged.
  EXPECT_FALSE(m.motor_near(at, 1.5, [](int) { return false; }).has_value());
}

}  // namespace
}  // namespace ontogeny::core
