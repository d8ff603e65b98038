#include "learning/scaffolding/handle_classifier.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>

#include "core/check.h"

namespace ontogeny::learning::scaffolding {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kVoxel = 0.005;  // m: the range camera's footprint at about 1.2 m

// A surface sample: where, and which part of the object it belongs to.
struct SurfacePoint {
  Eigen::Vector3d p;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();  // outward normal
  bool handle = false;                          // the true handle
  bool touched = false;                         // where the fingers land first on a guided lift
};

// A mug on the table (z up, base at z = 0): a cylinder of radius 4 cm and height 10 cm, open at
// the top, with 4 mm walls and bottom (outer and inner surfaces), and a handle on its +x side, a
// half torus (major radius 3 cm, tube radius 4 mm: an 8 mm thick handle) in the x-z plane. The
// fingers touch the handle's outer part (|phi| < 40 deg), so part of the handle stays "body" in the
// training labels, as in the paper. Then yawed by `yaw` about z and moved to `at`. Points lie on a
// grid of about 2.5 mm.
std::vector<SurfacePoint> mug(double yaw, const Eigen::Vector3d& at = Eigen::Vector3d::Zero()) {
  const double R = 0.04, H = 0.10, a = 0.03, r = 0.004, wall = 0.004, step = 0.0025;
  std::vector<SurfacePoint> pts;
  // Body wall and bottom.
  const int n_around = static_cast<int>(2 * M_PI * R / step);
  for (int i = 0; i < n_around; ++i) {
    const double t = 2 * M_PI * i / n_around;
    for (double z = 0; z <= H; z += step) {
      pts.push_back({{R * std::cos(t), R * std::sin(t), z}, {std::cos(t), std::sin(t), 0}});
    }
  }
  for (double x = -R; x <= R; x += step) {
    for (double y = -R; y <= R; y += step) {
      if (x * x + y * y <= R * R) pts.push_back({{x, y, 0.0}, -Eigen::Vector3d::UnitZ()});
      if (x * x + y * y <= (R - wall) * (R - wall))
        pts.push_back({{x, y, wall}, Eigen::Vector3d::UnitZ()});
    }
  }
  // The inside: the surface goes on over the rim, down the inner wall to the inner bottom.
  for (int i = 0; i < n_around; ++i) {
    const double t = 2 * M_PI * i / n_around;
    for (double z = wall; z <= H; z += step) {
      pts.push_back({{(R - wall) * std::cos(t), (R - wall) * std::sin(t), z},
                     {-std::cos(t), -std::sin(t), 0}});
    }
  }
  // Handle: centre of the arc on the wall at mid-height; phi from -80 to 80 deg (outside the wall).
  const Eigen::Vector3d c(R, 0, H / 2);
  for (double phi = -80 * kDeg; phi <= 80 * kDeg; phi += step / a) {
    const Eigen::Vector3d radial(std::cos(phi), 0, std::sin(phi));
    for (double psi = 0; psi < 2 * M_PI; psi += step / r) {
      const Eigen::Vector3d n = std::cos(psi) * radial + std::sin(psi) * Eigen::Vector3d::UnitY();
      pts.push_back({c + a * radial + r * n, n, true, std::abs(phi) < 40 * kDeg});
    }
  }
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (auto& s : pts) {
    s.p = Rz * s.p + at;
    s.n = Rz * s.n;
  }
  return pts;
}

std::vector<SurfacePoint> box(double sx, double sy, double sz) {
  std::vector<SurfacePoint> pts;
  const double step = 0.0025;
  for (double u = 0; u <= sx; u += step) {
    for (double v = 0; v <= sy; v += step) {
      pts.push_back({{u, v, 0}, -Eigen::Vector3d::UnitZ()});
      pts.push_back({{u, v, sz}, Eigen::Vector3d::UnitZ()});
    }
  }
  for (double u = 0; u <= sx; u += step) {
    for (double w = 0; w <= sz; w += step) {
      pts.push_back({{u, 0, w}, -Eigen::Vector3d::UnitY()});
      pts.push_back({{u, sy, w}, Eigen::Vector3d::UnitY()});
    }
  }
  for (double v = 0; v <= sy; v += step) {
    for (double w = 0; w <= sz; w += step) {
      pts.push_back({{0, v, w}, -Eigen::Vector3d::UnitX()});
      pts.push_back({{sx, v, w}, Eigen::Vector3d::UnitX()});
    }
  }
  return pts;
}

std::vector<SurfacePoint> ball(double radius) {
  std::vector<SurfacePoint> pts;
  const double step = 0.0025;
  for (double th = 0; th <= M_PI; th += step / radius) {
    const int count = std::max(1, static_cast<int>(2 * M_PI * radius * std::sin(th) / step));
    for (int i = 0; i < count; ++i) {
      const double ph = 2 * M_PI * i / count;
      const Eigen::Vector3d n(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph),
                              std::cos(th));
      pts.push_back({radius * n, n});
    }
  }
  return pts;
}

// What a range camera up and to one side sees of an object: the points whose surface faces it
// (back faces culled; no occlusion), with their truth and touch labels.
struct View {
  Points points;
  std::vector<bool> handle, touched;
};
View visible(const std::vector<SurfacePoint>& pts) {
  const Eigen::Vector3d view = Eigen::Vector3d(-1, -1, 1.5).normalized();
  View v;
  for (const auto& s : pts) {
    if (s.n.dot(view) <= 0) continue;
    v.points.push_back(s.p);
    v.handle.push_back(s.handle);
    v.touched.push_back(s.touched);
  }
  return v;
}

// The voxels of what the camera sees, with voxel-level truth and touch labels.
struct Voxelized {
  Points voxels;
  std::vector<bool> handle, touched;
};
Voxelized voxelized(const std::vector<SurfacePoint>& pts) {
  const View seen = visible(pts);
  const VoxelCloud v = voxelize(seen.points, kVoxel);
  return {v.centres, voxel_labels(v, seen.handle), voxel_labels(v, seen.touched)};
}

HandleClassifier trained_on_mugs(HandleClassifierOptions options = {}) {
  HandleClassifier c(options);
  for (int k = 0; k < 5; ++k) {  // five guided lifts at five orientations (paper Fig. 4)
    const Voxelized m = voxelized(mug(k * 72 * kDeg, {0.4, -0.1 * k, 0.0}));
    c.add_interaction({m.voxels, m.touched});
  }
  return c;
}

TEST(Voxelize, BinsPointsIndependentlyOfOrder) {
  const Points a{{0.001, 0.001, 0.001}, {0.004, 0.002, 0.001}, {0.012, 0.0, -0.001}};
  const Points b{a[2], a[0], a[1]};
  const VoxelCloud va = voxelize(a, 0.005), vb = voxelize(b, 0.005);
  ASSERT_EQ(va.centres.size(), 2u);
  EXPECT_EQ(va.centres, vb.centres);
  EXPECT_EQ(va.voxel_of, (std::vector<int>{0, 0, 1}));
  EXPECT_TRUE(va.centres[0].isApprox(Eigen::Vector3d(0.0025, 0.0025, 0.0025)));
  EXPECT_TRUE(va.centres[1].isApprox(Eigen::Vector3d(0.0125, 0.0025, -0.0025)));
  EXPECT_EQ(voxel_labels(va, {false, true, false}), (std::vector<bool>{true, false}));
  EXPECT_THROW(voxelize(a, 0.0), core::InternalError);
}

// The spatial hash must agree with brute force.
TEST(DistanceHistogram, NeighbourCountsMatchBruteForce) {
  const Voxelized m = voxelized(mug(0.3));
  const HandleClassifier c;
  const double delta = c.options().delta;
  const int bins = c.options().bins;
  const auto counts = neighbour_distance_counts(m.voxels, delta, bins);
  for (int i : {0, 17, 400, static_cast<int>(m.voxels.size()) - 1}) {
    std::vector<int> brute(bins, 0);
    for (std::size_t j = 0; j < m.voxels.size(); ++j) {
      const double d = (m.voxels[i] - m.voxels[j]).norm();
      if (static_cast<int>(j) != i && d < delta) ++brute[static_cast<int>(d / delta * bins)];
    }
    EXPECT_EQ(counts[i], brute) << "voxel " << i;
    const std::vector<double> p = c.voxel_histogram(m.voxels, i);
    const double total = std::accumulate(brute.begin(), brute.end(), 0.0);
    for (int k = 0; k < bins; ++k) EXPECT_DOUBLE_EQ(p[k], brute[k] / total);
  }
}

// A surface puts more distances near delta than a thin part does: the handle's CDF lies above
// the body's (Fig. 5), clearly at mid-range.
TEST(HandleClassifier, HandleHistogramIsShiftedToShortDistances) {
  const HandleClassifier c = trained_on_mugs();
  ASSERT_TRUE(c.trained());
  EXPECT_EQ(c.interactions(), 5);
  const auto pH = c.p_handle(), pB = c.p_body();
  double FH = 0, FB = 0, ks = 0;
  for (int k = 0; k + 1 < c.options().bins; ++k) {
    FH += pH[k];
    FB += pB[k];
    EXPECT_GE(FH, FB) << "bin " << k;
    ks = std::max(ks, FH - FB);
  }
  EXPECT_GT(ks, 0.1);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(std::accumulate(c.interaction_handle_histogram(i).begin(),
                                c.interaction_handle_histogram(i).end(), 0.0),
                1.0, 1e-12);
  }
}

// Trained on first-touch points (part of the handle), it finds the whole handle of the mug at an
// orientation it has not seen, with few false handle voxels.
TEST(HandleClassifier, FindsTheHandleOfTheTrainingMugAtANewOrientation) {
  const HandleClassifier c = trained_on_mugs();
  const Voxelized m = voxelized(mug(33 * kDeg, {0.1, 0.2, 0.0}));
  const LabelScore s = score_labels(c.handle_labels(m.voxels), m.handle);
  EXPECT_GE(s.precision(), 0.8) << "tp " << s.true_positive << " fp " << s.false_positive;
  EXPECT_GE(s.recall(), 0.6) << "tp " << s.true_positive << " fn " << s.false_negative;
  std::printf("mug: precision %.3f recall %.3f (%zu voxels, %d true handle)\n", s.precision(),
              s.recall(), m.voxels.size(), s.true_positive + s.false_negative);
}

// Objects without a handle: surfaces everywhere, so few voxels look like a handle.
TEST(HandleClassifier, FewFalseHandlesOnABoxAndABall) {
  const HandleClassifier c = trained_on_mugs();
  for (const auto& [name, pts] :
       {std::pair{"box", box(0.08, 0.06, 0.10)}, std::pair{"ball", ball(0.05)}}) {
    const Voxelized o = voxelized(pts);
    const LabelScore s = score_labels(c.handle_labels(o.voxels), o.handle);
    EXPECT_LE(s.false_fraction(), 0.1) << name;
    std::printf("%s: false handle fraction %.3f (%zu voxels)\n", name, s.false_fraction(),
                o.voxels.size());
  }
}

// The paper's per-voxel test (no pooling) still finds the handle, with more false handle voxels
// (the reason for the pooling default; these bounds guard the measured 0.6 / 0.7).
TEST(HandleClassifier, PerVoxelTestAsInThePaperIsNoisier) {
  HandleClassifierOptions o;
  o.pool_radius = 0.0;
  HandleClassifier c(o);
  for (int k = 0; k < 5; ++k) {
    const Voxelized m = voxelized(mug(k * 72 * kDeg, {0.4, -0.1 * k, 0.0}));
    c.add_interaction({m.voxels, m.touched});
  }
  const Voxelized m = voxelized(mug(33 * kDeg, {0.1, 0.2, 0.0}));
  const LabelScore s = score_labels(c.handle_labels(m.voxels), m.handle);
  EXPECT_GE(s.precision(), 0.45);
  EXPECT_GE(s.recall(), 0.5);
  std::printf("mug, per-voxel test: precision %.3f recall %.3f\n", s.precision(), s.recall());
}

// With noise on the points (a few millimetres, what the range filters leave of the camera's
// 1 cm), single voxels' histograms scatter; pooling over one delta (the default) keeps the
// precision that pooling over 1 cm loses, for some recall (measured 0.98 / 0.47 against
// 0.56 / 0.66).
TEST(HandleClassifier, PoolingOverDeltaKeepsPrecisionOnNoisyViews) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.003);
  auto noisy = [&](std::vector<SurfacePoint> pts) {
    for (auto& s : pts) s.p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    return voxelized(pts);
  };
  std::vector<Voxelized> lifts;
  for (int k = 0; k < 5; ++k) lifts.push_back(noisy(mug(k * 72 * kDeg, {0.4, -0.1 * k, 0.0})));
  const Voxelized test = noisy(mug(33 * kDeg, {0.1, 0.2, 0.0}));
  auto score = [&](double pool_radius) {
    HandleClassifierOptions o;
    o.pool_radius = pool_radius;
    HandleClassifier c(o);
    for (const Voxelized& m : lifts) c.add_interaction({m.voxels, m.touched});
    return score_labels(c.handle_labels(test.voxels), test.handle);
  };
  const LabelScore by_delta = score(HandleClassifierOptions{}.delta), by_cm = score(0.01);
  std::printf("noisy mug: precision %.3f recall %.3f pooled over delta, %.3f %.3f over 1 cm\n",
              by_delta.precision(), by_delta.recall(), by_cm.precision(), by_cm.recall());
  EXPECT_EQ(HandleClassifierOptions{}.pool_radius, HandleClassifierOptions{}.delta);
  EXPECT_GE(by_delta.precision(), 0.8);
  EXPECT_GE(by_delta.recall(), 0.4);
  EXPECT_GT(by_delta.precision(), by_cm.precision() + 0.2);
}

// The paper's voxels are "three dimensional points": trained and tested on a view's points
// themselves (a cube then called handle when one of its points is), not on the cubes' centres,
// the classifier sees the surface without the cubes' grid. On noisy views of the mug, scored on
// the same cubes against the same truth, it does at least as well (measured: precision 1.00,
// recall 0.53 against 0.97, 0.52); on the experiment's perceived views the gain is larger
// (README).
TEST(HandleClassifier, OnTheViewsPointsItDoesAtLeastAsWellAsOnCubeCentres) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.003);
  auto seen = [&](const std::vector<SurfacePoint>& pts) {
    View v = visible(pts);
    for (auto& p : v.points) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    return v;
  };
  std::vector<View> lifts;
  for (int k = 0; k < 5; ++k) lifts.push_back(seen(mug(k * 72 * kDeg, {0.4, -0.1 * k, 0.0})));
  const View test = seen(mug(33 * kDeg, {0.1, 0.2, 0.0}));
  const VoxelCloud cubes = voxelize(test.points, kVoxel);
  const std::vector<bool> truth = voxel_labels(cubes, test.handle);

  HandleClassifier on_points, on_centres;
  for (const View& m : lifts) {
    on_points.add_interaction({m.points, m.touched});
    const VoxelCloud v = voxelize(m.points, kVoxel);
    on_centres.add_interaction({v.centres, voxel_labels(v, m.touched)});
  }
  const LabelScore by_points =
      score_labels(voxel_labels(cubes, on_points.handle_labels(test.points)), truth);
  const LabelScore by_centres = score_labels(on_centres.handle_labels(cubes.centres), truth);
  std::printf(
      "noisy mug, cubes scored: precision %.3f recall %.3f on points, %.3f %.3f on "
      "centres\n",
      by_points.precision(), by_points.recall(), by_centres.precision(), by_centres.recall());
  EXPECT_GE(by_points.recall(), by_centres.recall());
  EXPECT_GE(by_points.precision(), by_centres.precision());
}

TEST(HandleClassifier, SignedTestAsPrintedCallsHandleVoxelsBody) {
  HandleClassifierOptions o;
  o.test = CdfTest::kSignedAsPrinted;
  HandleClassifier c(o);
  for (int k = 0; k < 5; ++k) {
    const Voxelized m = voxelized(mug(k * 72 * kDeg));
    c.add_interaction({m.voxels, m.touched});
  }
  const Voxelized m = voxelized(mug(33 * kDeg));
  const LabelScore s = score_labels(c.handle_labels(m.voxels), m.handle);
  // The reason the default takes absolute values: the printed form misses most of the handle.
  EXPECT_LT(s.recall(), 0.3);
}

// Distances do not change under a rigid motion. Voxel centres sit on a lattice, so some distances
// fall exactly on bin edges and round-off may move them by a bin: nearly all labels must agree.
TEST(HandleClassifier, IsInvariantToRigidMotion) {
  const HandleClassifier c = trained_on_mugs();
  const Voxelized m = voxelized(mug(0.0));
  const Eigen::Isometry3d X = Eigen::Translation3d(0.3, -0.2, 0.1) *
                              Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  Points moved;
  for (const auto& v : m.voxels) moved.push_back(X * v);
  const auto a = c.handle_labels(m.voxels), b = c.handle_labels(moved);
  int differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ += a[i] != b[i];
  EXPECT_LE(differ, static_cast<int>(a.size()) / 100);
}

TEST(HandleClassifier, ChecksInputAndState) {
  HandleClassifier c;
  EXPECT_FALSE(c.trained());
  EXPECT_THROW(c.classify({{0, 0, 0}}), core::InternalError);
  try {
    c.add_interaction({{{0, 0, 0}, {1, 0, 0}}, {true}});
    FAIL();
  } catch (const core::InternalError& e) {
    EXPECT_THAT(e.what(),
                ::testing::HasSubstr("HandleClassifier::add_interaction: 1 labels for 2 voxels"));
  }
  HandleClassifierOptions o;
  o.delta = -1;
  EXPECT_EQ(o.validate(), "HandleClassifierOptions: delta must be > 0 metres, got -1");
  EXPECT_THROW(HandleClassifier{o}, core::InternalError);
}

// Voxels whose neighbourhood the view cut off join neither histogram: p_H and p_B are the
// normalised sums of the other voxels' distance counts, by brute force.
TEST(HandleClassifier, TruncatedVoxelsJoinNeitherHistogram) {
  const Voxelized m = voxelized(mug(0.7));
  std::vector<bool> truncated(m.voxels.size());
  for (std::size_t i = 0; i < truncated.size(); ++i) truncated[i] = i % 3 == 0;
  HandleClassifier c;
  c.add_interaction({m.voxels, m.touched, truncated});
  const int bins = c.options().bins;
  const auto counts = neighbour_distance_counts(m.voxels, c.options().delta, bins);
  std::vector<double> h(bins, 0.0), b(bins, 0.0);
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (truncated[i]) continue;
    for (int k = 0; k < bins; ++k) (m.touched[i] ? h : b)[k] += counts[i][k];
  }
  const double sh = std::accumulate(h.begin(), h.end(), 0.0);
  const double sb = std::accumulate(b.begin(), b.end(), 0.0);
  for (int k = 0; k < bins; ++k) {
    EXPECT_DOUBLE_EQ(c.p_handle()[k], h[k] / sh) << "bin " << k;
    EXPECT_DOUBLE_EQ(c.p_body()[k], b[k] / sb) << "bin " << k;
  }
  EXPECT_THROW(c.add_interaction({m.voxels, m.touched, {true}}), core::InternalError);
}

// Barred voxels are called body, untested. Without pooling the others keep their decisions; with
// it, a voxel's pooled histogram leaves the barred ones out, so barring every voxel but one gives
// that voxel its own, unpooled decision.
TEST(HandleClassifier, BarredVoxelsAreBodyAndLeaveTheOthersPooledWithoutThem) {
  const Voxelized m = voxelized(mug(33 * kDeg, {0.1, 0.2, 0.0}));
  std::vector<bool> truncated(m.voxels.size());
  for (std::size_t i = 0; i < truncated.size(); ++i) truncated[i] = m.handle[i] && i % 2 == 0;
  HandleClassifierOptions own;
  own.pool_radius = 0.0;
  const HandleClassifier unpooled = trained_on_mugs(own);
  const auto plain = unpooled.classify(m.voxels);
  const auto barred = unpooled.classify(m.voxels, truncated);
  for (std::size_t i = 0; i < m.voxels.size(); ++i) {
    EXPECT_EQ(barred[i].barred, truncated[i]);
    EXPECT_EQ(barred[i].handle, truncated[i] ? false : plain[i].handle) << "voxel " << i;
  }
  const HandleClassifier pooled = trained_on_mugs();
  const std::size_t keep = std::find(m.handle.begin(), m.handle.end(), true) - m.handle.begin();
  std::vector<bool> all_but_one(m.voxels.size(), true);
  all_but_one[keep] = false;
  ASSERT_GT(pooled.options().pool_radius, 0.0);
  const VoxelDecision alone = pooled.classify(m.voxels, all_but_one)[keep];
  EXPECT_DOUBLE_EQ(alone.to_handle, plain[keep].to_handle);  // the same five lifts, unpooled
  EXPECT_DOUBLE_EQ(alone.to_body, plain[keep].to_body);
  EXPECT_THROW(pooled.classify(m.voxels, {true}), core::InternalError);
}

TEST(LabelScoreTest, CountsAndRatios) {
  const LabelScore s =
      score_labels({true, true, false, false, true}, {true, false, true, false, true});
  EXPECT_EQ(s.true_positive, 2);
  EXPECT_EQ(s.false_positive, 1);
  EXPECT_EQ(s.false_negative, 1);
  EXPECT_EQ(s.true_negative, 1);
  EXPECT_DOUBLE_EQ(s.precision(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.recall(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.false_fraction(), 0.2);
  EXPECT_DOUBLE_EQ(score_labels({false}, {false}).precision(), 1.0);
}

TEST(Regions, LargestMarkedRegionAndItsOffset) {
  Points v;
  std::vector<bool> marked;
  for (int i = 0; i < 5; ++i) {  // a marked run of 5 at x = 0.10 .. 0.14
    v.push_back({0.10 + 0.01 * i, 0, 0});
    marked.push_back(true);
  }
  for (int i = 0; i < 3; ++i) {  // a marked run of 3 far away
    v.push_back({-0.2, 0.01 * i, 0});
    marked.push_back(true);
  }
  for (int i = 0; i < 12; ++i) {  // unmarked
    v.push_back({0.0, 0.0, 0.01 * i});
    marked.push_back(false);
  }
  const auto regions = marked_regions(v, marked, 0.015);
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_EQ(regions[0], (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(regions[1], (std::vector<int>{5, 6, 7}));
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : v) centre += p;
  centre /= v.size();
  const auto off = largest_region_offset(v, marked, 0.015);
  ASSERT_TRUE(off);
  EXPECT_TRUE(off->isApprox(Eigen::Vector3d(0.12, 0, 0) - centre));
  EXPECT_FALSE(largest_region_offset(v, std::vector<bool>(v.size(), false), 0.015));
}

ArmTrajectory tagged(double tag) { return {0.01, {Eigen::VectorXd::Constant(7, tag)}}; }

Eigen::Vector3d at_azimuth(double deg, double r = 0.06) {
  return {r * std::cos(deg * kDeg), r * std::sin(deg * kDeg), 0.01};
}

TEST(GraspLookup, AzimuthKeyWrapsAround) {
  GraspLookupTable t(LookupKey::kAzimuth);
  EXPECT_FALSE(t.nearest({1, 0, 0}));
  for (double deg : {0.0, 90.0, 180.0, -90.0}) t.add(at_azimuth(deg), tagged(deg));
  const auto m = t.nearest(at_azimuth(-170.0, 0.09));  // nearest is 180 across the wrap
  ASSERT_TRUE(m);
  EXPECT_EQ(m->index, 2);
  EXPECT_NEAR(m->distance, 10 * kDeg, 1e-9);
  EXPECT_EQ(t.trajectory(m->index).q[0][0], 180.0);
  EXPECT_EQ(t.nearest(at_azimuth(100.0))->index, 1);
  EXPECT_EQ(t.nearest(at_azimuth(-60.0))->index, 3);
  EXPECT_EQ(t.nearest(at_azimuth(359.0))->index, 0);
  EXPECT_NEAR(angle_between_azimuths(179 * kDeg, -179 * kDeg), 2 * kDeg, 1e-12);
  EXPECT_NEAR(angle_between_azimuths(0.0, M_PI), M_PI, 1e-12);
}

TEST(GraspLookup, RelativePositionKeyIsEuclidean) {
  GraspLookupTable t;
  t.add({0.05, 0, 0}, tagged(0));
  t.add({0, 0.05, 0}, tagged(1));
  t.add({0.02, 0.02, 0.05}, tagged(2));
  const auto m = t.nearest({0.04, 0.01, 0});
  ASSERT_TRUE(m);
  EXPECT_EQ(m->index, 0);
  EXPECT_NEAR(m->distance, std::hypot(0.01, 0.01), 1e-12);
  EXPECT_EQ(t.nearest({0.02, 0.02, 0.04})->index, 2);
  EXPECT_THROW(t.add({std::nan(""), 0, 0}, {}), core::InternalError);
}

// End to end on the synthetic mug: the lookup picks the stored lift whose handle placement is
// nearest the one the classifier finds on a new placement.
TEST(GraspLookup, PicksTheStoredLiftForANewMugOrientation) {
  const HandleClassifier c = trained_on_mugs();
  GraspLookupTable t(LookupKey::kAzimuth);
  for (int k = 0; k < 5; ++k) {
    const Voxelized m = voxelized(mug(k * 72 * kDeg));
    t.add(*largest_region_offset(m.voxels, m.touched, 2 * kVoxel), tagged(k));
  }
  for (int k = 0; k < 5; ++k) {
    const Voxelized m = voxelized(mug((k * 72 + 20) * kDeg, {0.05, 0.05, 0}));
    const auto off = largest_region_offset(m.voxels, c.handle_labels(m.voxels), 2 * kVoxel);
    ASSERT_TRUE(off);
    EXPECT_EQ(t.nearest(*off)->index, k);
  }
}

}  // namespace
}  // namespace ontogeny::learning::scaffolding
