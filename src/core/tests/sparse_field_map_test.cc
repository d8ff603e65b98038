#include "core/sparse_field_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/check.h"

namespace ontogeny::core {
namespace {

// Random points in [0, 1)^3 (times `scale`), seeded.
std::vector<Eigen::VectorXd> random_points(int n, int dims, double scale, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, scale);
  std::vector<Eigen::VectorXd> out;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd x(dims);
    for (int k = 0; k < dims; ++k) x[k] = u(rng);
    out.push_back(x);
  }
  return out;
}

// The properties a grown map must have, against brute force: every stimulus lies within a
// radius of some centre (the map covers its experience), centres are more than a radius apart
// (a field is made only where none reaches), each activation chose the nearest field, and the
// uses add up to the activations.
TEST(SparseFieldMap, GrowsACoverOfItsExperienceWithCentresARadiusApart) {
  SparseFieldMap map("K", 3, 0.1);
  const auto points = random_points(2000, 3, 1.0, 7);
  int created = 0;
  for (const auto& x : points) {
    const int before = map.size();
    const auto a = map.activate(x);
    created += a.created ? 1 : 0;
    // Brute force: the nearest existing centre, and whether it reaches.
    int nearest = -1;
    double best = INFINITY;
    for (int i = 0; i < before; ++i) {
      const double d = (map.field(i).centre - x).norm();
      if (d < best) best = d, nearest = i;
    }
    if (best <= 0.1) {
      EXPECT_FALSE(a.created);
      EXPECT_EQ(a.field, nearest);
    } else {
      EXPECT_TRUE(a.created);
      EXPECT_EQ(a.field, before);
      EXPECT_EQ(map.field(a.field).centre, x);
    }
  }
  EXPECT_EQ(created, map.size());
  int uses = 0;
  for (int i = 0; i < map.size(); ++i) {
    uses += map.field(i).uses;
    for (int j = 0; j < i; ++j) EXPECT_GT((map.field(i).centre - map.field(j).centre).norm(), 0.1);
  }
  EXPECT_EQ(uses, 2000);
  for (const auto& x : points) ASSERT_TRUE(map.find(x).has_value());
  // Centres more than 0.1 apart: balls of radius 0.05 about them are disjoint and lie in the
  // cube grown by 0.05, so there are at most vol(cube) / vol(ball) of them.
  const double half_ball = 4.0 / 3.0 * M_PI * std::pow(0.05, 3);
  EXPECT_LE(map.size(), static_cast<int>(std::pow(1.1, 3) / half_ball));
  EXPECT_GT(map.size(), 100);  // and the map did grow (1 field per 20 stimuli)
}

TEST(SparseFieldMap, CoveringIsEveryFieldWithinTheRadiusStrongestFirst) {
  SparseFieldMap map("M", 2, 0.3);
  for (const auto& x : random_points(300, 2, 2.0, 3)) map.activate(x);
  for (const auto& x : random_points(50, 2, 2.0, 4)) {
    const auto c = map.covering(x);
    int expected = 0;
    for (int i = 0; i < map.size(); ++i) expected += (map.field(i).centre - x).norm() <= 0.3;
    ASSERT_EQ(static_cast<int>(c.size()), expected);
    for (std::size_t k = 0; k < c.size(); ++k) {
      EXPECT_NEAR(c[k].strength, 1.0 - (map.field(c[k].field).centre - x).norm() / 0.3, 1e-12);
      if (k > 0) {
        EXPECT_GE(c[k - 1].strength, c[k].strength);
      }
    }
    if (!c.empty()) {
      EXPECT_EQ(*map.find(x), c.front().field);
    }
  }
}

// On a circular dimension (a direction in degrees) 359 and 1 are 2 apart.
TEST(SparseFieldMap, CircularDimensionsWrap) {
  SparseFieldMap map("dir", 2, 5.0, {360.0, 0.0});
  EXPECT_NEAR(map.distance(Eigen::Vector2d(359.0, 0.0), Eigen::Vector2d(1.0, 0.0)), 2.0, 1e-12);
  EXPECT_NEAR(map.distance(Eigen::Vector2d(0.0, 359.0), Eigen::Vector2d(0.0, 1.0)), 358.0, 1e-12);
  map.activate(Eigen::Vector2d(359.0, 0.0));
  const auto a = map.activate(Eigen::Vector2d(2.0, 1.0));
  EXPECT_FALSE(a.created);
  EXPECT_EQ(map.size(), 1);
}

TEST(SparseFieldMap, FindNeitherCreatesNorCountsAndJsonRoundTrips) {
  SparseFieldMap map("V", 2, 0.5, {0.0, 180.0});
  EXPECT_FALSE(map.find(Eigen::Vector2d(0.0, 0.0)).has_value());
  EXPECT_EQ(map.size(), 0);
  for (const auto& x : random_points(40, 2, 3.0, 9)) map.activate(x);
  const int uses0 = map.field(0).uses;
  map.find(map.field(0).centre);
  EXPECT_EQ(map.field(0).uses, uses0);
  const SparseFieldMap back = SparseFieldMap::from_json(map.to_json());
  EXPECT_EQ(back.to_json(), map.to_json());
  EXPECT_EQ(back.size(), map.size());
  EXPECT_EQ(back.name(), "V");
}

TEST(SparseFieldMap, MisuseIsAFailedCheck) {
  EXPECT_THROW(SparseFieldMap("x", 0, 1.0), InternalError);
  EXPECT_THROW(SparseFieldMap("x", 2, 0.0), InternalError);
  EXPECT_THROW(SparseFieldMap("x", 2, 1.0, {360.0}), InternalError);
  SparseFieldMap map("x", 2, 1.0);
  EXPECT_THROW(map.activate(Eigen::Vector3d::Zero()), InternalError);
  EXPECT_THROW(map.activate(Eigen::Vector2d(NAN, 0.0)), InternalError);
  EXPECT_THROW(SparseFieldMap::from_json({{"name", "x"}}), InternalError);
}

// A LinkSet between growing maps makes room for new sources and writes its links out.
TEST(LinkSetGrowing, EnsureSourcesMakesRoomAndJsonListsTheLinks) {
  LinkSet links(0);
  links.ensure_sources(3);
  EXPECT_EQ(links.add(2, 5, Eigen::Vector2d(1.0, 2.0)), LinkKind::kNew);
  EXPECT_EQ(links.add(2, 6, Eigen::Vector2d(3.0, 4.0)), LinkKind::kMultiple);
  links.ensure_sources(1);  // never shrinks
  EXPECT_TRUE(links.linked(2, 5));
  const nlohmann::json j = links.to_json();
  ASSERT_EQ(j["links"].size(), 2u);
  EXPECT_EQ(j["links"][1]["to"], 6);
  EXPECT_EQ(j["links"][1]["motor"], nlohmann::json({3.0, 4.0}));
  EXPECT_EQ(j["new"], 1);
  EXPECT_EQ(j["multiple"], 1);
}

// from_json(to_json()) gives back the same links, sources and counts: it answers and grows as
// the original does.
TEST(LinkSetJson, FromJsonRestoresLinksSourcesAndCounts) {
  LinkSet links(4);
  links.add(0, 1, Eigen::Vector2d(0.1, 1.0 / 3.0));
  links.add(0, 2, Eigen::Vector2d(-0.0, 5e-324));
  links.add(3, 1, Eigen::Vector2d(std::nextafter(1.0, 2.0), 2.0));
  const nlohmann::json j = links.to_json();
  LinkSet back = LinkSet::from_json(nlohmann::json::parse(j.dump()));
  EXPECT_EQ(back.to_json().dump(), j.dump());
  EXPECT_EQ(back.new_count(), 2);
  EXPECT_EQ(back.multiple_count(), 1);
  EXPECT_EQ(back.links_from(0), links.links_from(0));
  EXPECT_TRUE(back.links_from(2).empty());  // an unlinked source is still there
  for (int i = 0; i < links.size(); ++i) {
    EXPECT_EQ(back.links()[i].motor, links.links()[i].motor);
  }
  // Both grow alike from here.
  EXPECT_EQ(back.add(2, 0, Eigen::Vector2d::Ones()), links.add(2, 0, Eigen::Vector2d::Ones()));
  EXPECT_EQ(back.add(3, 0, Eigen::Vector2d::Ones()), links.add(3, 0, Eigen::Vector2d::Ones()));
  EXPECT_EQ(back.to_json().dump(), links.to_json().dump());
}

TEST(LinkSetJson, MalformedDocumentsAreRefused) {
  LinkSet links(2);
  links.add(1, 0, Eigen::Vector2d::Zero());
  const nlohmann::json good = links.to_json();
  EXPECT_THROW(LinkSet::from_json(nlohmann::json::array()), InternalError);
  nlohmann::json beyond = good;
  beyond["sources"] = 1;  // the link leaves source 1
  EXPECT_THROW(LinkSet::from_json(beyond), InternalError);
  nlohmann::json twice = good;
  twice["links"].push_back(good["links"][0]);
  twice["multiple"] = 1;
  EXPECT_THROW(LinkSet::from_json(twice), InternalError);
  nlohmann::json counts = good;
  counts["new"] = 2;
  EXPECT_THROW(LinkSet::from_json(counts), InternalError);
  nlohmann::json motor = good;
  motor["links"][0]["motor"] = "none";
  EXPECT_THROW(LinkSet::from_json(motor), InternalError);
}

}  // namespace
}  // namespace ontogeny::core
