#include "learning/saccades/saccade_learner.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "body/motion.h"
#include "core/check.h"
#include "core/exact_json.h"
#include "core/profile.h"
#include "core/stats.h"

namespace ontogeny::learning::saccades {
namespace {

int joint_index(const body::JointGroupInfo& group, const std::string& joint) {
  for (int i = 0; i < group.size(); ++i) {
    if (group.joints[static_cast<std::size_t>(i)] == joint) return i;
  }
  std::string names;
  for (const std::string& j : group.joints) {
    if (!names.empty()) names += ", ";
    names += j;
  }
  ONTOGENY_CHECK(false, "SaccadeLearner: group '{}' has no joint '{}' (it has: {})", group.name,
                 joint, names);
  return -1;
}

// A grid over relative movements: +-(joint span) per dimension.
core::FieldMap motor_map(std::string name, const Eigen::Vector2d& lower,
                         const Eigen::Vector2d& upper, const SaccadeOptions& o) {
  const Eigen::Vector2d span = upper - lower;
  return core::FieldMap::grid(std::move(name), -span, span, {o.motor_fields, o.motor_fields},
                              o.motor_radius_cells);
}

// `o`, which the caller must have validated (a bad option here is a bug).
SaccadeOptions checked(SaccadeOptions o) {
  const std::string problem = o.validate();
  ONTOGENY_CHECK(problem.empty(), "SaccadeOptions: {}", problem);
  return o;
}

}  // namespace

std::string SaccadeOptions::validate() const {
  if (!(retina_width > 0 && retina_height > 0)) {
    return fmt::format("retina_width and retina_height must be positive, got {}x{}", retina_width,
                       retina_height);
  }
  if (!(retina_rings >= 1 && retina_sectors >= 1)) {
    return fmt::format("retina_rings and retina_sectors must be >= 1, got {} and {}", retina_rings,
                       retina_sectors);
  }
  if (!(retina_overlap > 0.0)) {
    return fmt::format("retina_overlap must be > 0, got {}", retina_overlap);
  }
  if (!(merge_reach > 0.0)) return fmt::format("merge_reach must be > 0, got {}", merge_reach);
  if (!(motor_fields >= 2)) return fmt::format("motor_fields must be >= 2, got {}", motor_fields);
  if (!(motor_radius_cells > 0.0)) {
    return fmt::format("motor_radius_cells must be > 0, got {}", motor_radius_cells);
  }
  if (!(fovea_radius_px > 0.0)) {
    return fmt::format("fovea_radius_px must be > 0, got {}", fovea_radius_px);
  }
  if (!(max_saccades >= 1)) return fmt::format("max_saccades must be >= 1, got {}", max_saccades);
  if (!(babble_min_step > 0.0 && babble_max_step >= babble_min_step)) {
    return fmt::format("babble_min_step and babble_max_step need 0 < min <= max, got {} and {}",
                       babble_min_step, babble_max_step);
  }
  if (!(neck_babble_share >= 0.0 && neck_babble_share <= 1.0)) {
    return fmt::format("neck_babble_share must be in [0, 1], got {}", neck_babble_share);
  }
  if (!(eye_range_margin >= 0.0 && neck_recentre_margin >= eye_range_margin)) {
    return fmt::format(
        "eye_range_margin and neck_recentre_margin need 0 <= eye_range_margin <= "
        "neck_recentre_margin, got {} and {}",
        eye_range_margin, neck_recentre_margin);
  }
  if (!(move_tolerance > 0.0 && move_timeout > 0.0)) {
    return fmt::format("move_tolerance and move_timeout must be > 0, got {} and {}", move_tolerance,
                       move_timeout);
  }
  if (!(extrapolate_min_fields >= 0)) {
    return fmt::format("extrapolate_min_fields must be >= 0, got {}", extrapolate_min_fields);
  }
  if (!(extrapolate_scale_px > 0.0)) {
    return fmt::format("extrapolate_scale_px must be > 0, got {}", extrapolate_scale_px);
  }
  if (!(progress_window >= 1)) {
    return fmt::format("progress_window must be >= 1, got {}", progress_window);
  }
  return "";
}

SaccadeLearner::SaccadeLearner(body::Body& body, SaccadeOptions options)
    : body_(body),
      options_(checked(std::move(options))),
      fov_(options_.retina_width, options_.retina_height),
      retina_eye_(core::FieldMap::polar(
          "retina-eye", std::hypot(options_.retina_width / 2.0, options_.retina_height / 2.0),
          options_.retina_rings, options_.retina_sectors, options_.retina_overlap)),
      retina_neck_(retina_eye_.map()),
      eye_map_(core::FieldMap::grid("eye", Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones(), {2, 2},
                                    1.0)),
      neck_map_(eye_map_),
      eye_links_(retina_eye_.map().capacity()),
      neck_links_(retina_eye_.map().capacity()) {
  const body::JointGroupInfo& eyes = body_.joint_group(options_.eye_group);
  const body::JointGroupInfo& neck = body_.joint_group(options_.neck_group);
  version_ = joint_index(eyes, options_.eye_version_joint);
  tilt_ = joint_index(eyes, options_.eye_tilt_joint);
  pitch_ = joint_index(neck, options_.neck_pitch_joint);
  yaw_ = joint_index(neck, options_.neck_yaw_joint);
  eye_lower_ = {eyes.lower[version_], eyes.lower[tilt_]};
  eye_upper_ = {eyes.upper[version_], eyes.upper[tilt_]};
  neck_lower_ = {neck.lower[pitch_], neck.lower[yaw_]};
  neck_upper_ = {neck.upper[pitch_], neck.upper[yaw_]};
  eye_map_ = motor_map("eye-motor", eye_lower_, eye_upper_, options_);
  neck_map_ = motor_map("neck-motor", neck_lower_, neck_upper_, options_);
  set_field_of_view(options_.retina_width, options_.retina_height);
}

// --- development --------------------------------------------------------------------------------

void SaccadeLearner::set_field_of_view(double width_px, double height_px) {
  ONTOGENY_CHECK(width_px > 0.0 && width_px <= options_.retina_width && height_px > 0.0 &&
                     height_px <= options_.retina_height,
                 "SaccadeLearner::set_field_of_view: expected a size in (0, {}] x (0, {}] px, got "
                 "{} x {}",
                 options_.retina_width, options_.retina_height, width_px, height_px);
  fov_ = {width_px, height_px};
  // The fields whose centres the field of view covers; with a wider view, more of them.
  const core::FieldMap& map = retina_eye_.map();
  field_in_view_.assign(static_cast<std::size_t>(map.capacity()), false);
  for (int i : map.centres_in_box(-0.5 * fov_, 0.5 * fov_)) {
    field_in_view_[static_cast<std::size_t>(i)] = true;
  }
}

void SaccadeLearner::set_locked_joints(const std::vector<std::string>& joints) { locked_ = joints; }

bool SaccadeLearner::neck_free() const {
  auto locked = [&](const std::string& j) {
    return std::find(locked_.begin(), locked_.end(), j) != locked_.end();
  };
  return !locked(options_.neck_pitch_joint) || !locked(options_.neck_yaw_joint);
}

int SaccadeLearner::retina_fields_in_view() const {
  return static_cast<int>(std::count(field_in_view_.begin(), field_in_view_.end(), true));
}

int SaccadeLearner::retina_field_count() const {
  int n = 0;
  for (int i = 0; i < retina_eye_.map().capacity(); ++i) {
    if (retina_eye_.map().field(i).learned || retina_neck_.map().field(i).learned) ++n;
  }
  return n;
}

// --- geometry -----------------------------------------------------------------------------------

Eigen::Vector2d SaccadeLearner::to_retina(const RetinaTarget& t) const {
  ONTOGENY_CHECK(t.width > 0 && t.height > 0,
                 "SaccadeLearner: the target's image size must be positive, got {}x{}", t.width,
                 t.height);
  const Eigen::Vector2d size(t.width, t.height);
  const Eigen::Vector2d scale(options_.retina_width / size.x(), options_.retina_height / size.y());
  return (t.pixel - 0.5 * size).cwiseProduct(scale);
}

bool SaccadeLearner::in_fovea(const Eigen::Vector2d& retina) const {
  return retina.norm() <= options_.fovea_radius_px;
}

bool SaccadeLearner::in_view(const Eigen::Vector2d& retina) const {
  return (retina.cwiseAbs().array() <= 0.5 * fov_.array()).all();
}

std::optional<Eigen::Vector2d> SaccadeLearner::observe(const TargetLocator& locate) const {
  const std::optional<RetinaTarget> t = locate();
  if (!t) return std::nullopt;
  const Eigen::Vector2d r = to_retina(*t);
  if (!in_view(r)) return std::nullopt;  // the detector saw beyond what this stage may see
  return r;
}

Eigen::Vector2d SaccadeLearner::eye_posture() const {
  const Eigen::VectorXd q = body_.joint_positions(options_.eye_group);
  return {q[version_], q[tilt_]};
}

Eigen::Vector2d SaccadeLearner::neck_posture() const {
  const Eigen::VectorXd q = body_.joint_positions(options_.neck_group);
  return {q[pitch_], q[yaw_]};
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> SaccadeLearner::move_by(const Eigen::Vector2d& eye,
                                                                    const Eigen::Vector2d& neck) {
  auto held = [&](const std::string& j) {
    return std::find(locked_.begin(), locked_.end(), j) != locked_.end();
  };
  const Eigen::Vector2d eye0 = eye_posture(), neck0 = neck_posture();
  Eigen::VectorXd eye_goal = body_.joint_positions(options_.eye_group);
  Eigen::VectorXd neck_goal = body_.joint_positions(options_.neck_group);
  if (!held(options_.eye_version_joint)) eye_goal[version_] += eye.x();
  if (!held(options_.eye_tilt_joint)) eye_goal[tilt_] += eye.y();
  if (!held(options_.neck_pitch_joint)) neck_goal[pitch_] += neck.x();
  if (!held(options_.neck_yaw_joint)) neck_goal[yaw_] += neck.y();
  body::MoveOptions move;
  move.tolerance = options_.move_tolerance;
  move.settle_speed = 0.02;
  move.timeout = options_.move_timeout;
  // Both groups start together; the eyes are faster and arrive while the neck still moves.
  const body::JointGroupInfo& eyes = body_.joint_group(options_.eye_group);
  body_.command_positions(options_.eye_group, eye_goal.cwiseMax(eyes.lower).cwiseMin(eyes.upper));
  if (neck.squaredNorm() > 0.0) body::move_joints(body_, options_.neck_group, neck_goal, move);
  body::move_joints(body_, options_.eye_group, eye_goal, move);
  return {eye_posture() - eye0, neck_posture() - neck0};
}

// --- maps ---------------------------------------------------------------------------------------

void SaccadeLearner::offer(core::SampledFieldMap& map, const Eigen::Vector2d& at,
                           const Eigen::Vector2d& motor, double error) {
  // Only a field inside the present field of view may learn.
  const int i = map.map().nearest(at);
  if (!field_in_view_[static_cast<std::size_t>(i)]) return;
  // A field answers for its whole patch: a sample off its centre errs by that offset too.
  map.offer(i, at, motor, error + 0.25 * (map.map().field(i).centre - at).norm());
}

std::optional<Eigen::Vector2d> SaccadeLearner::eye_motor(const Eigen::Vector2d& retina) const {
  const auto m = retina_eye_.motor_near(retina, options_.merge_reach, [&](int i) {
    return field_in_view_[static_cast<std::size_t>(i)];
  });
  if (!m) return std::nullopt;
  return Eigen::Vector2d(*m);
}

std::optional<Eigen::Vector2d> SaccadeLearner::neck_motor(const Eigen::Vector2d& retina) const {
  const auto m = retina_neck_.motor_near(retina, options_.merge_reach, [&](int i) {
    return field_in_view_[static_cast<std::size_t>(i)];
  });
  if (!m) return std::nullopt;
  return Eigen::Vector2d(*m);
}

std::optional<Eigen::Vector2d> SaccadeLearner::extrapolated_motor(
    const core::SampledFieldMap& map, const Eigen::Vector2d& retina) const {
  if (options_.extrapolate_min_fields <= 0) return std::nullopt;
  // Weighted normal equations of motor = B p over the learned fields in view: B = C A^-1 with
  // A = sum w p p^T and C = sum w m p^T.
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero(), C = Eigen::Matrix2d::Zero();
  int n = 0;
  for (int i = 0; i < map.map().capacity(); ++i) {
    const core::Field& f = map.map().field(i);
    if (!f.learned || !field_in_view_[static_cast<std::size_t>(i)]) continue;
    const Eigen::Vector2d p = map.sample_at(i);
    const Eigen::Vector2d m = f.motor;
    const double d = (p - retina).norm() / options_.extrapolate_scale_px;
    const double w = 1.0 / (1.0 + d * d);
    A += w * p * p.transpose();
    C += w * m * p.transpose();
    ++n;
  }
  if (n < options_.extrapolate_min_fields) return std::nullopt;
  // The positions must span the plane, or B is unknown across them.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(A);
  const Eigen::Vector2d ev = eig.eigenvalues();  // ascending
  if (!(ev.x() > 1e-3 * ev.y())) return std::nullopt;
  return Eigen::Vector2d(C * A.inverse() * retina);
}

void SaccadeLearner::link_success(const Eigen::Vector2d& retina, const Eigen::Vector2d& eye,
                                  const Eigen::Vector2d& neck) {
  // The saccade centred the target: activate the motor fields of the movement made and link the
  // retina field the target was in to them.
  const int r = retina_eye_.map().nearest(retina);
  if (!field_in_view_[static_cast<std::size_t>(r)]) return;
  if (eye.norm() > 0.0) {
    const int e = eye_map_.nearest(eye);
    eye_map_.set_motor(e, eye);
    eye_links_.add(r, e, eye);
  }
  if (neck.norm() > 0.0) {
    const int n = neck_map_.nearest(neck);
    neck_map_.set_motor(n, neck);
    neck_links_.add(r, n, neck);
  }
}

// --- acting -------------------------------------------------------------------------------------

SaccadeResult SaccadeLearner::babble(const TargetLocator& locate, std::mt19937_64& rng,
                                     bool neck_only) {
  const core::ProfileScope scope(core::ProfileSection::kLearner);
  SaccadeResult out;
  const auto b = observe(locate);
  if (!b) return out;
  out.before = *b;
  std::uniform_real_distribution<double> log_step(std::log(options_.babble_min_step),
                                                  std::log(options_.babble_max_step));
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi), unit(0.0, 1.0);
  const bool neck = neck_free() && (unit(rng) < options_.neck_babble_share || neck_only);
  const double step = std::exp(log_step(rng));
  const double phi = angle(rng);
  const Eigen::Vector2d delta = step * Eigen::Vector2d(std::cos(phi), std::sin(phi));
  const auto [eye_made, neck_made] =
      neck ? move_by(Eigen::Vector2d::Zero(), delta) : move_by(delta, Eigen::Vector2d::Zero());
  out.made = true;
  out.eye_delta = eye_made;
  out.neck_delta = neck_made;
  out.neck_used = neck_made.norm() > 0.0;
  const auto a = observe(locate);
  if (!a) {
    out.lost = true;
    return out;
  }
  out.after = *a;
  if (options_.learn_online) {
    // The movement shifted the target from b to a: it would have centred a stimulus at b - a.
    if (neck) {
      if (neck_made.norm() > 0.0) offer(retina_neck_, *b - *a, neck_made, a->norm());
    } else if (eye_made.norm() > 0.0) {
      offer(retina_eye_, *b - *a, eye_made, a->norm());
    }
    if (in_fovea(*a)) link_success(*b, eye_made, neck_made);
  }
  return out;
}

double SaccadeLearner::neck_share(const Eigen::Vector2d& eye, double margin) const {
  // The share alpha of `eye` that would take the eyes past [lower + margin, upper - margin]; 0
  // when they would stay inside, or when they start outside and move back in.
  const Eigen::Vector2d e0 = eye_posture();
  const Eigen::Vector2d lo = eye_lower_.array() + margin;
  const Eigen::Vector2d hi = eye_upper_.array() - margin;
  double alpha = 0.0;
  for (int j = 0; j < 2; ++j) {
    const double goal = e0[j] + eye[j];
    const double bound = std::clamp(goal, std::min(lo[j], e0[j]), std::max(hi[j], e0[j]));
    if (bound != goal && std::abs(eye[j]) > 0.0) {
      alpha = std::max(alpha, 1.0 - (bound - e0[j]) / eye[j]);
    }
  }
  return std::clamp(alpha, 0.0, 1.0);
}

std::optional<Eigen::Vector2d> SaccadeLearner::recentring_shift(const Eigen::Vector2d& x,
                                                                const Eigen::Vector2d& eye,
                                                                double share) const {
  // The eyes already inside the margin near a limit and moving outwards: on that axis the neck
  // takes the whole shift and more, so that the eyes come back inside by the margin. That margin
  // is room for the neck's error: the neck's map has no posture input, and with the eyes far down
  // or aside its image gain differs from the one it learned; the eyes' map then corrects it
  // without meeting a limit. Version moves the image along x, tilt along y (near enough for a
  // share), so the extra is the target's offset on that axis scaled by the eyes' excess.
  const double margin = options_.neck_recentre_margin;
  const Eigen::Vector2d e0 = eye_posture();
  const Eigen::Vector2d lo = eye_lower_.array() + margin;
  const Eigen::Vector2d hi = eye_upper_.array() - margin;
  const Eigen::Vector2d half = 0.5 * fov_;
  Eigen::Vector2d y = share * x;
  bool beyond = false;
  for (int j = 0; j < 2; ++j) {
    const double goal = e0[j] + eye[j];
    const bool outwards = (goal < lo[j] && eye[j] < 0.0) || (goal > hi[j] && eye[j] > 0.0);
    if (!outwards || std::abs(eye[j]) < 1e-9) continue;
    const double alpha = (goal - std::clamp(goal, lo[j], hi[j])) / eye[j];
    if (alpha > 1.0) {
      y[j] = std::clamp(alpha * x[j], -half[j], half[j]);
      beyond = true;
    }
  }
  if (!beyond) return std::nullopt;
  return y;
}

SaccadeResult SaccadeLearner::saccade(const TargetLocator& locate) {
  const core::ProfileScope scope(core::ProfileSection::kLearner);
  SaccadeResult out;
  auto x = observe(locate);
  if (!x) return out;
  out.before = *x;
  out.after = *x;
  if (in_fovea(*x)) return out;
  // Where no learned field is near (the rim, learned least), the value extrapolated from the
  // learned ones still brings the target near the centre; a babbling movement would not.
  auto eye_value = [&](const Eigen::Vector2d& at) {
    auto m = eye_motor(at);
    return m ? m : extrapolated_motor(retina_eye_, at);
  };
  auto eye = eye_value(*x);

  // When the eyes would pass their range the neck joins first, taking the share of the shift the
  // eyes cannot make (and a margin more, so the eyes land inside their range); the eyes then make
  // the rest from where the target went, by their own map.
  if (!eye) return out;
  if (neck_free() && neck_share(*eye, options_.eye_range_margin) > 0.0) {
    auto neck = neck_motor(*x);
    if (!neck) neck = extrapolated_motor(retina_neck_, *x);
    if (!neck) {
      out.needs_neck = true;  // the neck must join but does not know this area yet
      return out;
    }
    // The neck moves the target by the share of the shift the eyes cannot make (a margin more);
    // beyond the whole shift on an axis, by its map's value for a target that far out.
    const double alpha = neck_share(*eye, options_.neck_recentre_margin);
    std::optional<Eigen::Vector2d> far;
    if (const auto y = recentring_shift(*x, *eye, alpha)) {
      far = neck_motor(*y);
      if (!far) far = extrapolated_motor(retina_neck_, *y);
    }
    const Eigen::Vector2d neck_goal = far ? *far : Eigen::Vector2d(alpha * *neck);
    const Eigen::Vector2d neck_made = move_by(Eigen::Vector2d::Zero(), neck_goal).second;
    out.made = out.learned = true;
    out.neck_delta = neck_made;
    out.neck_used = neck_made.norm() > 0.0;
    const auto moved = observe(locate);
    if (!moved) {
      out.lost = true;
      return out;
    }
    // The neck movement shifted the target from x to `moved`: a sample for the neck map.
    if (options_.learn_online && out.neck_used) {
      offer(retina_neck_, *x - *moved, neck_made, moved->norm());
    }
    out.after = *moved;
    if (in_fovea(*moved)) return out;
    x = moved;
    eye = eye_value(*x);
  }
  if (!eye) return out;

  const Eigen::Vector2d eye_made = move_by(*eye, Eigen::Vector2d::Zero()).first;
  out.made = out.learned = true;
  out.eye_delta = eye_made;
  const auto r = observe(locate);
  if (!r) {
    out.lost = true;
    return out;
  }
  out.after = *r;
  if (!options_.learn_online) return out;
  if (in_fovea(*r)) link_success(out.before, eye_made, out.neck_delta);
  // The movement is itself a sample, as a babbling one: it shifted the target from x to r, so it
  // would have centred a stimulus at x - r. This sample depends on no other field's value, so it
  // corrects an error that all the central fields share (a common offset, learned under an early
  // stage's blur and carried outwards): the refinement below cannot see one, because the
  // correction read at the residual carries the same offset, and a saccade that halves the error
  // never raised the used field's estimate.
  const double residual = r->norm();
  if (eye_made.norm() > 0.0) offer(retina_eye_, *x - *r, eye_made, residual);
  // The residual refines the field the eyes used: motor + the map's value at the residual is a
  // better value for x. A saccade that left more than half the error shows the value is poorer
  // than its estimate.
  const int f = retina_eye_.map().nearest(*x);
  if (residual > 0.5 * x->norm()) {
    retina_eye_.raise_error(f, residual);
  } else if (const auto correction = eye_motor(*r)) {
    offer(retina_eye_, *x, eye_made + *correction, 0.2 * residual);
  }
  return out;
}

Fixation SaccadeLearner::fixate(const TargetLocator& locate, std::mt19937_64& rng) {
  const core::ProfileScope scope(core::ProfileSection::kLearner);
  Fixation out;
  auto x = observe(locate);
  if (!x) {
    out.lost = true;
    return out;
  }
  const double start_error = x->norm();
  while (!in_fovea(*x) && out.saccades < options_.max_saccades) {
    SaccadeResult s = saccade(locate);
    if (!s.made) s = babble(locate, rng, s.needs_neck);
    if (!s.made) break;
    ++out.saccades;
    if (out.saccades == 1) {
      // A babbling movement is no saccade: without a learned one the error stays where it was.
      out.first_error_px = s.lost || !s.learned ? start_error : s.after.norm();
    }
    if (s.lost) {
      out.lost = true;
      break;
    }
    x = s.after;
  }
  if (out.saccades == 0) out.first_error_px = start_error;
  out.residual = *x;
  out.fixated = !out.lost && in_fovea(*x);

  ++fixations_;
  if (out.fixated) {
    ++fixated_;
    saccades_to_fixate_ += out.saccades;
    if (out.saccades <= 2) ++within_two_;
  }
  first_errors_.push_back(out.first_error_px);
  recent_errors_.push_back(out.first_error_px);
  const auto keep = static_cast<std::size_t>(options_.progress_window);
  if (recent_errors_.size() > keep) {
    recent_errors_.erase(recent_errors_.begin(),
                         recent_errors_.end() - static_cast<std::ptrdiff_t>(keep));
  }
  return out;
}

void SaccadeLearner::rest() {
  const Eigen::Vector2d eye = 0.5 * (eye_lower_ + eye_upper_) - eye_posture();
  const Eigen::Vector2d neck =
      neck_free() ? Eigen::Vector2d(0.5 * (neck_lower_ + neck_upper_) - neck_posture())
                  : Eigen::Vector2d::Zero();
  move_by(eye, neck);
}

// --- measures -----------------------------------------------------------------------------------

SaccadeMeasures SaccadeLearner::measures() const {
  SaccadeMeasures m;
  m.retina_fields = retina_field_count();
  m.eye_fields = eye_map_.learned_count();
  m.neck_fields = neck_map_.learned_count();
  m.links = eye_links_.size() + neck_links_.size();
  m.fixations = fixations_;
  m.fixated = fixated_;
  m.fixated_within_two = within_two_;
  m.mean_saccades_to_fixate =
      fixated_ > 0 ? static_cast<double>(saccades_to_fixate_) / fixated_ : 0.0;
  m.median_first_error_px = core::median(first_errors_).value_or(0.0);
  return m;
}

nlohmann::json SaccadeLearner::maps_to_json() const {
  return {{"retina_eye", retina_eye_.to_json()}, {"retina_neck", retina_neck_.to_json()},
          {"eye", eye_map_.learned_to_json()},   {"neck", neck_map_.learned_to_json()},
          {"eye_links", eye_links_.to_json()},   {"neck_links", neck_links_.to_json()}};
}

void SaccadeLearner::restore_maps(const nlohmann::json& j) {
  constexpr const char* kWhat = "SaccadeLearner::restore_maps";
  retina_eye_.restore(core::json_member(j, "retina_eye", kWhat));
  retina_neck_.restore(core::json_member(j, "retina_neck", kWhat));
  eye_map_.restore_learned(core::json_member(j, "eye", kWhat));
  neck_map_.restore_learned(core::json_member(j, "neck", kWhat));
  eye_links_ = core::LinkSet::from_json(core::json_member(j, "eye_links", kWhat));
  neck_links_ = core::LinkSet::from_json(core::json_member(j, "neck_links", kWhat));
}

void SaccadeLearner::reset_measures() {
  fixations_ = fixated_ = within_two_ = saccades_to_fixate_ = 0;
  first_errors_.clear();
  recent_errors_.clear();
}

bool SaccadeLearner::progress_ready() const {
  return recent_errors_.size() >= static_cast<std::size_t>(options_.progress_window);
}

double SaccadeLearner::progress_measure() const {
  return core::median(recent_errors_).value_or(0.0);
}

}  // namespace ontogeny::learning::saccades
