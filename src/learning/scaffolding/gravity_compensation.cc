#include "learning/scaffolding/gravity_compensation.h"

#include <fmt/format.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/check.h"
#include "core/profile.h"

namespace ontogeny::learning::scaffolding {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

// Values lo, lo + step, ... up to hi inclusive (within a thousandth of a step, so 10-degree steps
// over [-60, 60] land on 60 exactly).
std::vector<double> grid(double lo, double hi, double step) {
  std::vector<double> v;
  const int n = static_cast<int>(std::floor((hi - lo) / step + 1e-3));
  for (int i = 0; i <= n; ++i) v.push_back(lo + i * step);
  return v;
}

bool finite(const GravitySample& s) {
  return s.R_BS.allFinite() && s.force.allFinite() && s.moment.allFinite();
}

}  // namespace

std::string GravityScanOptions::validate() const {
  for (int i = 0; i < 7; ++i) {
    if (!std::isfinite(initial_deg[i])) {
      return fmt::format("GravityScanOptions: initial_deg[{}] must be finite, got {}", i,
                         initial_deg[i]);
    }
  }
  if (!(q56_limit_deg >= 0.0) || !std::isfinite(q56_limit_deg)) {
    return fmt::format("GravityScanOptions: q56_limit_deg must be >= 0, got {}", q56_limit_deg);
  }
  if (!(q7_limit_deg >= 0.0) || !std::isfinite(q7_limit_deg)) {
    return fmt::format("GravityScanOptions: q7_limit_deg must be >= 0, got {}", q7_limit_deg);
  }
  if (!(step_deg > 0.0) || !std::isfinite(step_deg)) {
    return fmt::format("GravityScanOptions: step_deg must be > 0, got {}", step_deg);
  }
  return "";
}

std::vector<Eigen::VectorXd> gravity_scan_poses(const GravityScanOptions& options) {
  const std::string problem = options.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
  const std::vector<double> q56 =
      grid(-options.q56_limit_deg, options.q56_limit_deg, options.step_deg);
  const std::vector<double> q7 =
      grid(-options.q7_limit_deg, options.q7_limit_deg, options.step_deg);
  Eigen::VectorXd base(7);
  for (int i = 0; i < 7; ++i) base[i] = options.initial_deg[i] * kDegToRad;
  std::vector<Eigen::VectorXd> poses;
  poses.reserve(q56.size() * q56.size() * q7.size());
  for (double a : q56) {
    for (double b : q56) {
      for (double c : q7) {
        Eigen::VectorXd q = base;
        q[4] = a * kDegToRad;
        q[5] = b * kDegToRad;
        q[6] = c * kDegToRad;
        poses.push_back(q);
      }
    }
  }
  return poses;
}

Eigen::VectorXd gravity_features(const Eigen::Matrix3d& R_BS, bool offset) {
  Eigen::VectorXd x(offset ? 10 : 9);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) x[3 * r + c] = R_BS(r, c);
  }
  if (offset) x[9] = 1.0;
  return x;
}

GravityModel GravityModel::fit(const std::vector<GravitySample>& samples,
                               const GravityFitOptions& options) {
  std::vector<int> all(samples.size());
  std::iota(all.begin(), all.end(), 0);
  return fit(samples, all, options);
}

GravityModel GravityModel::fit(const std::vector<GravitySample>& samples,
                               const std::vector<int>& indices, const GravityFitOptions& options) {
  const core::ProfileScope scope(core::ProfileSection::kLearner);
  ONTOGENY_CHECK(!indices.empty(), "GravityModel::fit: no samples");
  const int inputs = options.offset ? 10 : 9;
  const int n = static_cast<int>(indices.size());
  // X: one flattened orientation per row; Y = [Y_f Y_m].
  Eigen::MatrixXd X(n, inputs);
  Eigen::MatrixXd Y(n, 6);
  for (int i = 0; i < n; ++i) {
    const int k = indices[i];
    ONTOGENY_CHECK(k >= 0 && k < static_cast<int>(samples.size()),
                   "GravityModel::fit: index {} outside the {} samples", k, samples.size());
    const GravitySample& s = samples[k];
    ONTOGENY_CHECK(finite(s), "GravityModel::fit: sample {} has a non-finite value", k);
    X.row(i) = gravity_features(s.R_BS, options.offset).transpose();
    Y.row(i) << s.force.transpose(), s.moment.transpose();
  }
  // W = X^+ Y (eq. 1): the complete orthogonal decomposition gives the pseudo-inverse solution,
  // minimum norm where X is rank-deficient.
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(X);
  const Eigen::MatrixXd W = cod.solve(Y);
  return GravityModel(W.leftCols(3), W.rightCols(3), options.offset);
}

Eigen::Vector3d GravityModel::predict_force(const Eigen::Matrix3d& R_BS) const {
  return W_f_.transpose() * gravity_features(R_BS, offset_);
}

Eigen::Vector3d GravityModel::predict_moment(const Eigen::Matrix3d& R_BS) const {
  return W_m_.transpose() * gravity_features(R_BS, offset_);
}

Eigen::Vector3d GravityModel::external_force(const Eigen::Matrix3d& R_BS,
                                             const Eigen::Vector3d& force) const {
  return force - predict_force(R_BS);
}

Eigen::Vector3d GravityModel::external_moment(const Eigen::Matrix3d& R_BS,
                                              const Eigen::Vector3d& moment) const {
  return moment - predict_moment(R_BS);
}

RelativeErrors relative_errors(const GravityModel& model, const std::vector<GravitySample>& samples,
                               const std::vector<int>& test, double min_reference) {
  const int n = static_cast<int>(test.size());
  RelativeErrors out;
  out.force.resize(n, 3);
  out.moment.resize(n, 3);
  if (n == 0) return out;
  // Absolute residuals first, and the reference mean |f_k| per axis over the test set.
  Eigen::Array3d ref_f = Eigen::Array3d::Zero(), ref_m = Eigen::Array3d::Zero();
  for (int i = 0; i < n; ++i) {
    const GravitySample& s = samples.at(static_cast<std::size_t>(test[i]));
    out.force.row(i) = (s.force - model.predict_force(s.R_BS)).cwiseAbs().transpose();
    out.moment.row(i) = (s.moment - model.predict_moment(s.R_BS)).cwiseAbs().transpose();
    ref_f += s.force.cwiseAbs().array();
    ref_m += s.moment.cwiseAbs().array();
  }
  ref_f = (ref_f / n).max(min_reference);
  ref_m = (ref_m / n).max(min_reference);
  for (int i = 0; i < n; ++i) {
    out.force.row(i) = (out.force.row(i).array() / ref_f.transpose()).matrix();
    out.moment.row(i) = (out.moment.row(i).array() / ref_m.transpose()).matrix();
  }
  return out;
}

std::vector<TwoFoldSplit> two_fold_splits(int n, int repeats, std::mt19937_64& rng) {
  ONTOGENY_CHECK(n >= 0 && repeats >= 0,
                 "two_fold_splits: n and repeats must be >= 0, got {} and {}", n, repeats);
  std::vector<TwoFoldSplit> splits;
  splits.reserve(static_cast<std::size_t>(repeats));
  std::vector<int> perm(static_cast<std::size_t>(n));
  for (int r = 0; r < repeats; ++r) {
    std::iota(perm.begin(), perm.end(), 0);
    // Fisher-Yates on raw 64-bit draws; the modulo bias is below n / 2^64.
    for (int i = n - 1; i > 0; --i) {
      const auto j = static_cast<int>(rng() % static_cast<std::uint64_t>(i + 1));
      std::swap(perm[i], perm[j]);
    }
    TwoFoldSplit s;
    s.first.assign(perm.begin(), perm.begin() + n / 2);
    s.second.assign(perm.begin() + n / 2, perm.end());
    std::sort(s.first.begin(), s.first.end());
    std::sort(s.second.begin(), s.second.end());
    splits.push_back(std::move(s));
  }
  return splits;
}

ErrorHistogram error_histogram(const std::vector<double>& values, int bins, double max) {
  ONTOGENY_CHECK(bins >= 1 && max > 0.0,
                 "error_histogram: bins must be >= 1 and max > 0, got {} and {}", bins, max);
  ErrorHistogram h;
  h.max = max;
  h.fraction.assign(static_cast<std::size_t>(bins), 0.0);
  if (values.empty()) return h;
  const double w = 1.0 / static_cast<double>(values.size());
  for (double v : values) {
    if (!(v < max)) {  // also NaN: never lost, counted as beyond the range
      h.overflow += w;
      continue;
    }
    const int b = std::clamp(static_cast<int>(v / max * bins), 0, bins - 1);
    h.fraction[static_cast<std::size_t>(b)] += w;
  }
  return h;
}

std::string CrossValidationOptions::validate() const {
  if (repeats < 1)
    return fmt::format("CrossValidationOptions: repeats must be >= 1, got {}", repeats);
  if (histogram_bins < 1) {
    return fmt::format("CrossValidationOptions: histogram_bins must be >= 1, got {}",
                       histogram_bins);
  }
  if (!(histogram_max > 0.0) || !std::isfinite(histogram_max)) {
    return fmt::format("CrossValidationOptions: histogram_max must be > 0, got {}", histogram_max);
  }
  if (!(min_reference > 0.0)) {
    return fmt::format("CrossValidationOptions: min_reference must be > 0, got {}", min_reference);
  }
  return "";
}

GravityCrossValidation cross_validate_gravity(const std::vector<GravitySample>& samples,
                                              const CrossValidationOptions& options) {
  const core::ProfileScope scope(core::ProfileSection::kLearner);
  const std::string problem = options.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
  const int n = static_cast<int>(samples.size());
  ONTOGENY_CHECK(n >= 2, "cross_validate_gravity: need at least 2 samples, got {}", n);
  std::mt19937_64 rng(options.seed);
  const std::vector<TwoFoldSplit> splits = two_fold_splits(n, options.repeats, rng);

  GravityCrossValidation out;
  // Running sums per axis of e and e^2 over every tested sample; E^F and E^M go straight into
  // Fig. 2's histograms (counts here, shares at the end) so memory does not grow with repeats.
  Eigen::Array3d sum_f = Eigen::Array3d::Zero(), sq_f = Eigen::Array3d::Zero();
  Eigen::Array3d sum_m = Eigen::Array3d::Zero(), sq_m = Eigen::Array3d::Zero();
  double total_Ef = 0.0, total_Em = 0.0;
  out.force_histogram = error_histogram({}, options.histogram_bins, options.histogram_max);
  out.moment_histogram = out.force_histogram;
  auto count_into = [&](ErrorHistogram& h, double v) {
    if (!(v < h.max)) {
      h.overflow += 1.0;
      return;
    }
    const int bins = static_cast<int>(h.fraction.size());
    h.fraction[static_cast<std::size_t>(
        std::clamp(static_cast<int>(v / h.max * bins), 0, bins - 1))] += 1.0;
  };
  for (const TwoFoldSplit& split : splits) {
    if (options.stop_requested && options.stop_requested()) {
      out.stopped = true;
      break;
    }
    for (int fold = 0; fold < 2; ++fold) {
      const std::vector<int>& train = fold == 0 ? split.first : split.second;
      const std::vector<int>& test = fold == 0 ? split.second : split.first;
      if (test.empty()) continue;
      const GravityModel model = GravityModel::fit(samples, train, options.fit);
      const RelativeErrors e = relative_errors(model, samples, test, options.min_reference);
      sum_f += e.force.colwise().sum().transpose().array();
      sq_f += e.force.array().square().colwise().sum().transpose();
      sum_m += e.moment.colwise().sum().transpose().array();
      sq_m += e.moment.array().square().colwise().sum().transpose();
      const Eigen::VectorXd Ef = e.force.rowwise().mean();
      const Eigen::VectorXd Em = e.moment.rowwise().mean();
      for (Eigen::Index i = 0; i < Ef.size(); ++i) {
        count_into(out.force_histogram, Ef[i]);
        count_into(out.moment_histogram, Em[i]);
      }
      total_Ef += Ef.sum();
      total_Em += Em.sum();
      out.fold_force_mean.push_back(Ef.mean());
      out.fold_moment_mean.push_back(Em.mean());
      ++out.folds;
      out.samples += static_cast<int>(test.size());
    }
  }
  const double count = out.samples;
  for (int a = 0; a < 3; ++a) {
    const double mf = sum_f[a] / count, mm = sum_m[a] / count;
    out.force[a] = {mf, std::sqrt(std::max(0.0, sq_f[a] / count - mf * mf))};
    out.moment[a] = {mm, std::sqrt(std::max(0.0, sq_m[a] / count - mm * mm))};
  }
  out.force_mean = total_Ef / count;
  out.moment_mean = total_Em / count;
  for (ErrorHistogram* h : {&out.force_histogram, &out.moment_histogram}) {
    for (double& f : h->fraction) f /= count;
    h->overflow /= count;
  }
  return out;
}

}  // namespace ontogeny::learning::scaffolding
