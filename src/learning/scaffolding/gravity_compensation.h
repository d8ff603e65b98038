#pragma once
// Learned gravity compensation of a wrist force/torque sensor (paper 003, Sec. II-B.2, eq. 1,
// Table I and Fig. 2).
//
// The hand hanging below the sensor (and, on the paper's robot, its heavy cables) loads the sensor
// even when nobody touches the hand. At low speed that load depends only on the sensor's
// orientation R. The paper learns it by least squares: each row of X is R flattened into 9
// numbers, the rows of Y_f and Y_m are the raw force and moment readings, and
//
//   W_f = X^+ Y_f,   W_m = X^+ Y_m                                                   (eq. 1)
//
// so that f_hat(R) = W_f^T vec(R) and m_hat(R) = W_m^T vec(R). A rigid load fits exactly: with
// gravity g_B and a hand of mass m whose centre of mass sits at c_S in the sensor frame,
// f_S = m R^T g_B and m_S = c_S x f_S, both linear in the entries of R.
//
// Frames and units. R = R_BS: the sensor frame's axes as columns in the robot's base frame B
// (body::Body's; gravity g_B is constant there), the orientation a robot knows from its forward
// kinematics (body::ForceTorqueReading::R_BS). Forces are newtons and moments newton-metres,
// both in the sensor frame, as the sensor reports them. vec(R) is row-major: (R00, R01, R02, R10,
// ..., R22).
//
// The data come from the paper's scan (gravity_scan_poses): from the initial arm posture
// q = (90, 0, 0, -90, 0, 0, -80) deg, q5 and q6 over [-60, 60] deg and q7 over [-180, 180] deg in
// 10 deg steps, each independently. The fit is assessed by two-fold cross-validation with
// repeats and the paper's relative errors per axis,
//
//   e_j^Fx = |f_j^x - f_hat^x(R_j)| / mean_k |f_k^x|   (k over the test fold)
//
// and their axis averages E_j^F = (e_j^Fx + e_j^Fy + e_j^Fz) / 3 (likewise for moments).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace ontogeny::learning::scaffolding {

// --- the scan ---------------------------------------------------------------------------------

struct GravityScanOptions {
  // The arm posture the scan starts from, degrees (the paper's values).
  std::array<double, 7> initial_deg{90.0, 0.0, 0.0, -90.0, 0.0, 0.0, -80.0};
  double q56_limit_deg = 60.0;  // q5 and q6 in [-limit, +limit]
  double q7_limit_deg = 180.0;  // q7 in [-limit, +limit]
  double step_deg = 10.0;
  // "" or a message naming the field at fault.
  std::string validate() const;
};

// The scan's arm postures, radians, 7 joints each: q1..q4 at the initial posture, (q5, q6, q7)
// on the grid, q7 varying fastest, then q6, then q5. Both ends of each range are included
// (the paper's [-180, +180]: q7 = -180 and +180 give the same orientation, as on the robot).
// With the defaults: 13 x 13 x 37 = 6253 postures. Options that fail validate() are a failed
// check (core::InternalError) with its message.
std::vector<Eigen::VectorXd> gravity_scan_poses(const GravityScanOptions& options = {});

// --- samples and the fit ----------------------------------------------------------------------

// One reading at rest: the sensor's orientation and what it reported.
struct GravitySample {
  Eigen::Matrix3d R_BS = Eigen::Matrix3d::Identity();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N, sensor frame
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // N m, sensor frame
};

struct GravityFitOptions {
  // false: eq. 1 as printed, 9 inputs. true: a tenth input fixed at 1, so that a constant sensor
  // offset can be learned too (no linear function of R's entries is constant over orientations).
  bool offset = false;
};

// vec(R) row-major, followed by a 1 when `offset` is set: the row of X for R.
Eigen::VectorXd gravity_features(const Eigen::Matrix3d& R_BS, bool offset);

// The learned predictor f_hat(R), m_hat(R). Immutable once fitted.
class GravityModel {
 public:
  // Least squares by the pseudo-inverse (eq. 1; the minimum-norm solution where the scan does not
  // determine every weight, e.g. too few samples). No samples, an index out of range or a
  // non-finite value is a failed check (core::InternalError) naming the sample.
  static GravityModel fit(const std::vector<GravitySample>& samples,
                          const GravityFitOptions& options = {});
  // The same on a subset of `samples` (indices into it), without copying.
  static GravityModel fit(const std::vector<GravitySample>& samples,
                          const std::vector<int>& indices, const GravityFitOptions& options = {});

  Eigen::Vector3d predict_force(const Eigen::Matrix3d& R_BS) const;   // N, sensor frame
  Eigen::Vector3d predict_moment(const Eigen::Matrix3d& R_BS) const;  // N m, sensor frame
  // What the hand's own load does not explain: the reading minus the prediction. This is the
  // caregiver's push that force-guided motion follows.
  Eigen::Vector3d external_force(const Eigen::Matrix3d& R_BS, const Eigen::Vector3d& force) const;
  Eigen::Vector3d external_moment(const Eigen::Matrix3d& R_BS, const Eigen::Vector3d& moment) const;

  // W_f and W_m: one row per input (9, or 10 with the offset), one column per axis.
  const Eigen::MatrixXd& force_weights() const { return W_f_; }
  const Eigen::MatrixXd& moment_weights() const { return W_m_; }
  bool offset() const { return offset_; }

 private:
  GravityModel(Eigen::MatrixXd W_f, Eigen::MatrixXd W_m, bool offset)
      : W_f_(std::move(W_f)), W_m_(std::move(W_m)), offset_(offset) {}
  Eigen::MatrixXd W_f_, W_m_;
  bool offset_ = false;
};

// --- assessment -------------------------------------------------------------------------------

// The paper's relative errors of `model` on the samples `test` (indices into `samples`): one row
// per test sample, columns x, y, z. The reference mean_k |f_k^x| is taken over the test samples;
// an axis whose reference is below `min_reference` uses min_reference instead (an axis that
// carries no load would otherwise divide by zero).
struct RelativeErrors {
  Eigen::MatrixX3d force;   // e^F, one row per test sample
  Eigen::MatrixX3d moment;  // e^M
};
RelativeErrors relative_errors(const GravityModel& model, const std::vector<GravitySample>& samples,
                               const std::vector<int>& test, double min_reference = 1e-9);

// One random halving of 0..n-1: `first` holds floor(n/2) indices, `second` the rest, each in
// increasing order; together they hold every index once.
struct TwoFoldSplit {
  std::vector<int> first, second;
};
// `repeats` independent halvings. The permutation is a Fisher-Yates shuffle driven by the raw
// 64-bit output of `rng` (no std distribution), so a seed gives the same folds everywhere.
std::vector<TwoFoldSplit> two_fold_splits(int n, int repeats, std::mt19937_64& rng);

// A normalised histogram over [0, max): `fraction[i]` is the share of all values in bin i; values
// at or above max are counted in `overflow` (a share too), so fractions plus overflow sum to 1.
struct ErrorHistogram {
  double max = 0.0;
  std::vector<double> fraction;
  double overflow = 0.0;
  double bin_width() const { return fraction.empty() ? 0.0 : max / fraction.size(); }
};
ErrorHistogram error_histogram(const std::vector<double>& values, int bins, double max);

struct AxisStats {
  double mean = 0.0;    // of e over every test sample of every fold
  double stddev = 0.0;  // population standard deviation of the same values
};

struct CrossValidationOptions {
  int repeats = 500;  // the paper's Table I
  std::uint64_t seed = 1;
  GravityFitOptions fit;
  int histogram_bins = 40;
  double histogram_max = 0.4;  // relative error (0.4 = 40 %)
  double min_reference = 1e-9;
  // Asked before every repeat (about a millisecond apart); true ends the cross-validation with
  // GravityCrossValidation::stopped set. Unset: every repeat runs.
  std::function<bool()> stop_requested = nullptr;
  std::string validate() const;
};

// Table I and Fig. 2.
struct GravityCrossValidation {
  std::array<AxisStats, 3> force;        // e^Fx, e^Fy, e^Fz (fractions, not percent)
  std::array<AxisStats, 3> moment;       // e^Mx, e^My, e^Mz
  double force_mean = 0.0;               // mean of E^F over all test samples of all folds
  double moment_mean = 0.0;              // mean of E^M
  ErrorHistogram force_histogram;        // of E^F (Fig. 2, left)
  ErrorHistogram moment_histogram;       // of E^M (Fig. 2, right)
  std::vector<double> fold_force_mean;   // mean E^F per fold, 2 per repeat
  std::vector<double> fold_moment_mean;  // mean E^M per fold
  int folds = 0;
  int samples = 0;
  bool stopped = false;  // CrossValidationOptions::stop_requested ended it early
};

// Two-fold cross-validation with `repeats` random halvings: each half is fitted and tested on
// the other. Invalid options or fewer than 2 samples are a failed check (core::InternalError).
GravityCrossValidation cross_validate_gravity(const std::vector<GravitySample>& samples,
                                              const CrossValidationOptions& options = {});

}  // namespace ontogeny::learning::scaffolding
