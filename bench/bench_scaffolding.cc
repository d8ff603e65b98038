// Paper 003's learning parts at the paper's sizes: the gravity fit on the full scan (6253
// orientations, eq. 1), one two-fold cross-validation repeat, and the handle classifier
// (training on five guided lifts and labelling a mug of about 1300 voxels at 5 mm).

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>

#include "learning/scaffolding/gravity_compensation.h"
#include "learning/scaffolding/handle_classifier.h"

namespace {

using namespace ontogeny::learning::scaffolding;

// Rigid-hand readings over the scan, through a physics-free wrist.
std::vector<GravitySample> scan_samples() {
  std::vector<GravitySample> out;
  for (const Eigen::VectorXd& q : gravity_scan_poses()) {
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(q[3] + q[4], Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(q[5], Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(q[6], Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
    GravitySample s;
    s.R_BS = R;
    s.force = 0.9 * R.transpose() * Eigen::Vector3d(0, 0, -9.81);
    s.moment = Eigen::Vector3d(0.01, 0, 0.08).cross(s.force);
    out.push_back(s);
  }
  return out;
}

void BM_GravityFit(benchmark::State& state) {
  const auto samples = scan_samples();
  for (auto _ : state) benchmark::DoNotOptimize(GravityModel::fit(samples));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(samples.size()));
}
BENCHMARK(BM_GravityFit)->Unit(benchmark::kMillisecond);

void BM_GravityCrossValidationRepeat(benchmark::State& state) {
  const auto samples = scan_samples();
  CrossValidationOptions o;
  o.repeats = 1;
  for (auto _ : state) benchmark::DoNotOptimize(cross_validate_gravity(samples, o));
}
BENCHMARK(BM_GravityCrossValidationRepeat)->Unit(benchmark::kMillisecond);

// A mug's visible voxels (cylinder of 4 cm radius and 10 cm height, 8 mm thick half-torus
// handle), yawed, with the touched outer part of the handle labelled.
LabelledObject mug(double yaw) {
  const double R = 0.04, H = 0.10, a = 0.03, r = 0.004, step = 0.0025;
  const Eigen::Vector3d view = Eigen::Vector3d(-1, -1, 1.5).normalized();
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Points pts;
  std::vector<bool> touched;
  auto add = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& n, bool t) {
    if ((Rz * n).dot(view) <= 0) return;
    pts.push_back(Rz * p);
    touched.push_back(t);
  };
  const int around = static_cast<int>(2 * M_PI * R / step);
  for (int i = 0; i < around; ++i) {
    const double t = 2 * M_PI * i / around;
    for (double z = 0; z <= H; z += step) {
      add({R * std::cos(t), R * std::sin(t), z}, {std::cos(t), std::sin(t), 0}, false);
    }
  }
  for (double phi = -80 * M_PI / 180; phi <= 80 * M_PI / 180; phi += step / a) {
    const Eigen::Vector3d radial(std::cos(phi), 0, std::sin(phi));
    for (double psi = 0; psi < 2 * M_PI; psi += step / r) {
      const Eigen::Vector3d n = std::cos(psi) * radial + std::sin(psi) * Eigen::Vector3d::UnitY();
      add(Eigen::Vector3d(R, 0, H / 2) + a * radial + r * n, n, std::abs(phi) < 40 * M_PI / 180);
    }
  }
  const VoxelCloud v = voxelize(pts, 0.005);
  return {v.centres, voxel_labels(v, touched)};
}

void BM_HandleClassifierTrainFive(benchmark::State& state) {
  std::vector<LabelledObject> lifts;
  for (int k = 0; k < 5; ++k) lifts.push_back(mug(k * 72 * M_PI / 180));
  for (auto _ : state) {
    HandleClassifier c;
    for (const auto& l : lifts) c.add_interaction(l);
    benchmark::DoNotOptimize(c.p_handle());
  }
}
BENCHMARK(BM_HandleClassifierTrainFive)->Unit(benchmark::kMillisecond);

void BM_HandleClassifierClassify(benchmark::State& state) {
  HandleClassifier c;
  for (int k = 0; k < 5; ++k) c.add_interaction(mug(k * 72 * M_PI / 180));
  const LabelledObject test = mug(0.5);
  for (auto _ : state) benchmark::DoNotOptimize(c.handle_labels(test.voxels));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(test.voxels.size()));
}
BENCHMARK(BM_HandleClassifierClassify)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
