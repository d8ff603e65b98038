#include "learning/handeye/visual_system.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "body/motion.h"
#include "core/check.h"
#include "core/profile.h"

namespace ontogeny::learning::handeye {
namespace {

// The retina map reaches the image corners.
double retina_radius(const body::CameraIntrinsics& k) {
  return std::hypot(k.width / 2.0, k.height / 2.0);
}

}  // namespace

double shift_tolerance(const Eigen::Vector2d& shift) { return 3.0 + 0.15 * shift.norm(); }

Shift consensus_shift(const std::vector<Stimulus>& before, const std::vector<Stimulus>& after,
                      const Eigen::Vector2d& expected) {
  Shift best;
  for (const Stimulus& b : before) {
    for (const Stimulus& a : after) {
      const Eigen::Vector2d shift = a.retina - b.retina;
      const double tolerance = shift_tolerance(shift);
      int inliers = 0;
      for (const Stimulus& b2 : before) {
        for (const Stimulus& a2 : after) {
          if ((a2.retina - b2.retina - shift).norm() < tolerance) ++inliers;
        }
      }
      const bool nearer = (shift - expected).norm() < (best.shift - expected).norm();
      if (inliers > best.inliers || (inliers == best.inliers && inliers > 0 && nearer)) {
        best = {shift, inliers};
      }
    }
  }
  return best;
}

VisualSystem::VisualSystem(body::Body& body, VisualSystemOptions options)
    : body_(body),
      options_(std::move(options)),
      vm_(core::FieldMap::polar("VM", retina_radius(body.camera_intrinsics(options_.camera)),
                                options_.vm_rings, options_.vm_sectors, options_.vm_overlap)) {
  const body::CameraIntrinsics k = body_.camera_intrinsics(options_.camera);
  centre_ = {k.cx, k.cy};
  ONTOGENY_CHECK(eye_group().size() == 2,
                 "VisualSystem: eye group '{}' must have 2 joints (pan, tilt), got {}",
                 options_.eye_group, eye_group().size());
}

const body::JointGroupInfo& VisualSystem::eye_group() const {
  return body_.joint_group(options_.eye_group);
}

Eigen::Vector2d VisualSystem::eye_posture() const {
  return body_.joint_positions(options_.eye_group);
}

std::vector<Stimulus> VisualSystem::look() {
  const body::ImageRGB image = body_.capture_rgb(options_.camera);
  ++frames_;
  std::vector<Stimulus> out;
  for (const perception::Blob& b :
       perception::find_color_blobs(image, options_.target_colour, options_.min_blob_area)) {
    // Blob centroids are pixel indices; a pixel's centre lies half a pixel in.
    out.push_back({b.centroid + Eigen::Vector2d(0.5, 0.5) - centre_, b.area});
  }
  return out;
}

std::vector<Stimulus> VisualSystem::changes(const std::vector<Stimulus>& before,
                                            const std::vector<Stimulus>& after) const {
  std::vector<Stimulus> out;
  for (const Stimulus& a : after) {
    const bool seen = std::any_of(before.begin(), before.end(), [&](const Stimulus& b) {
      return (a.retina - b.retina).norm() <= options_.new_blob_match_px;
    });
    if (!seen) out.push_back(a);
  }
  return out;
}

bool VisualSystem::in_fovea(const Eigen::Vector2d& retina) const {
  return retina.norm() <= options_.fovea_radius_px;
}

void VisualSystem::rest() {
  const body::JointGroupInfo& eye = eye_group();
  move_eye_by(0.5 * (eye.lower + eye.upper) - eye_posture());
}

void VisualSystem::move_eye_by(const Eigen::Vector2d& delta) {
  body::MoveOptions move;
  move.tolerance = options_.eye_tolerance;
  move.settle_speed = 0.02;
  move.timeout = 1.0;
  body::move_joints(body_, options_.eye_group, eye_posture() + delta, move);
}

void VisualSystem::record_sample(const Eigen::Vector2d& retina, const Eigen::Vector2d& motor,
                                 double quality) {
  // A field answers for its whole patch, so a sample taken off-centre errs by that offset too.
  const int i = vm_.map().nearest(retina);
  const double error = quality + 0.25 * (vm_.map().field(i).centre - retina).norm();
  vm_.offer(i, retina, motor, error);
}

BabbleStats VisualSystem::learn_by_babbling(int movements, int refinements, std::mt19937_64& rng,
                                            const std::function<bool()>& stop) {
  const core::ProfileScope scope(core::ProfileSection::kLearner);
  auto stopped = [&] { return stop && stop(); };
  BabbleStats stats;
  const body::JointGroupInfo& eye = eye_group();
  std::uniform_real_distribution<double> log_step(std::log(0.01), std::log(0.45));  // 0.6..26 deg
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);

  // Phase 1: random saccades of every size. A stimulus seen at b before a movement m and at a
  // after it says that m shifts the retina by (a - b); so m would have centred a stimulus at
  // (b - a). That holds exactly for a pure image translation and approximately for a rotating
  // camera, the better the nearer a is to the centre: |a| is the sample's quality.
  std::vector<Stimulus> before = look();
  for (int k = 0; k < movements && !stopped(); ++k) {
    const double step = std::exp(log_step(rng));
    const double phi = angle(rng);
    const Eigen::Vector2d start = eye_posture();
    Eigen::Vector2d target = start + step * Eigen::Vector2d(std::cos(phi), std::sin(phi));
    target = target.cwiseMax(eye.lower).cwiseMin(eye.upper);
    move_eye_by(target - start);
    const Eigen::Vector2d moved = eye_posture() - start;
    std::vector<Stimulus> after = look();
    ++stats.movements;

    // Every stimulus shifts by nearly the same vector: take the shift most pairs agree on.
    const Shift best = consensus_shift(before, after);
    // One stimulus on each side is unambiguous; otherwise require agreement of two.
    // Wrong pairings make wrong samples that no later sample can outvote, so demand that nearly
    // every stimulus seen in both frames agree.
    const int both = static_cast<int>(std::min(before.size(), after.size()));
    const bool trusted = (best.inliers >= 2 && best.inliers >= both - 1) ||
                         (before.size() == 1 && after.size() == 1);
    if (trusted) {
      for (const Stimulus& b : before) {
        for (const Stimulus& a : after) {
          const Eigen::Vector2d shift = a.retina - b.retina;
          if ((shift - best.shift).norm() >= shift_tolerance(best.shift)) continue;
          record_sample(b.retina - a.retina, moved, a.retina.norm());
          ++stats.samples;
        }
      }
    }
    before = std::move(after);
  }

  // Phase 2: directed saccades. The residual r a saccade leaves is itself corrected by the VM,
  // so motor + VM(r) is a better value for the field that made the saccade.
  for (int k = 0; k < refinements && !stopped(); ++k) {
    const std::vector<Stimulus> seen = look();
    if (seen.empty()) {
      rest();
      continue;
    }
    std::uniform_int_distribution<std::size_t> pick(0, seen.size() - 1);
    const Eigen::Vector2d x = seen[pick(rng)].retina;
    const auto motor = saccade_motor(x);
    if (!motor || in_fovea(x)) continue;
    move_eye_by(*motor);
    const std::vector<Stimulus> now = look();
    if (now.empty()) continue;
    const auto nearest = std::min_element(now.begin(), now.end(), [](const auto& a, const auto& b) {
      return a.retina.norm() < b.retina.norm();
    });
    const Eigen::Vector2d r = nearest->retina;
    if (r.norm() > 0.5 * x.norm()) continue;  // probably not the same stimulus
    const auto correction = saccade_motor(r);
    if (!correction) continue;
    record_sample(x, *motor + *correction, 0.2 * r.norm());
    ++stats.samples;
  }
  stats.fields_learned = vm_.map().learned_count();
  return stats;
}

std::optional<Eigen::Vector2d> VisualSystem::saccade_motor(const Eigen::Vector2d& retina) const {
  const auto motor = vm_.motor_near(retina, 2.0);
  if (!motor) return std::nullopt;
  return Eigen::Vector2d(*motor);
}

double VisualSystem::pvs_half_width(const Eigen::Vector2d& retina) const {
  for (const core::Activation& a : vm_.map().covering(retina)) {
    const core::Field& f = vm_.map().field(a.field);
    if (!f.learned) continue;
    // rad per px of this field: its motor over its eccentricity.
    const double gain = f.motor.norm() / std::max(f.centre.norm(), 1.0);
    return f.radius * gain;
  }
  return 0.0;
}

std::optional<Eigen::Vector2d> VisualSystem::pvs(const Eigen::Vector2d& eye,
                                                 const Eigen::Vector2d& retina) const {
  // Paper 001 Sec. 5: "the retinotopic position and the eye position are simply summed".
  const auto motor = saccade_motor(retina);
  if (!motor) return std::nullopt;
  return Eigen::Vector2d(eye + *motor);
}

Fixation VisualSystem::fixate(const Eigen::Vector2d& retina) { return fixate(retina, look()); }

Fixation VisualSystem::fixate(const Eigen::Vector2d& retina, const std::vector<Stimulus>& view) {
  const core::ProfileScope scope(core::ProfileSection::kLearner);
  Fixation out;
  Eigen::Vector2d x = retina;
  std::vector<Stimulus> before = view;
  bool lost = false;
  while (!in_fovea(x) && out.saccades < options_.max_saccades) {
    const auto motor = saccade_motor(x);
    if (!motor) break;
    move_eye_by(*motor);
    ++out.saccades;
    std::vector<Stimulus> after = look();
    // Where did the target go? Everything static moved by the same shift as the target.
    // The saccade meant to bring the target to the centre: a shift of -x is what it expected.
    const Shift s = consensus_shift(before, after, -x);
    const Eigen::Vector2d predicted = x + s.shift;
    const auto target =
        std::min_element(after.begin(), after.end(), [&](const auto& a, const auto& b) {
          return (a.retina - predicted).norm() < (b.retina - predicted).norm();
        });
    if (s.inliers == 0 || target == after.end() ||
        (target->retina - predicted).norm() > shift_tolerance(s.shift)) {
      lost = true;  // out of view, or no consistent shift
      break;
    }
    const Eigen::Vector2d r = target->retina;
    if (options_.learn_online) {
      // Every saccade teaches the VM. A saccade that left more than half the error shows the
      // field's value is poor, whatever its estimate said; and the residual's own correction
      // gives a better value when the residual is small.
      const int f = vm_.map().nearest(x);
      if (r.norm() > 0.5 * x.norm()) vm_.raise_error(f, r.norm());
      if (r.norm() < 0.5 * x.norm()) {
        if (const auto correction = saccade_motor(r)) {
          record_sample(x, *motor + *correction, 0.2 * r.norm());
        }
      }
    }
    x = r;
    before = std::move(after);
  }
  out.fixated = !lost && in_fovea(x);
  out.eye = eye_posture();
  out.residual = x;
  const auto refined = pvs(out.eye, x);
  out.vmm_position = refined && !lost ? *refined : out.eye;
  return out;
}

}  // namespace ontogeny::learning::handeye
