#include "experiments/saccades/saccades_world.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "body/motion.h"
#include "sim/icub_platform.h"

namespace ontogeny::experiments::saccades {
namespace {

namespace names = sim::icub_names;

constexpr const char* kCamera = names::kLeftCamera;
constexpr const char* kEyeSite = names::kLeftEyeSite;

// Which toy stands for which detector (sim/icub_platform.h describes the toys).
const char* toy_of(StimulusKind kind) {
  switch (kind) {
    case StimulusKind::kColour:
      return names::kToyBodies[0];  // red ball
    case StimulusKind::kBright:
      return names::kToyBodies[2];  // bright cylinder
    case StimulusKind::kEdge:
      return names::kToyBodies[3];  // banded black box
    case StimulusKind::kMotion:
      return names::kToyBodies[1];  // two-coloured cube, shaken
  }
  return names::kToyBodies[0];
}

// Away from everything, out of view of any posture (behind the robot, under the floor level of
// its view).
Eigen::Vector3d away(int toy) { return {-2.5, -1.0 + 0.6 * toy, 0.3}; }

// Inside the table, or so low over it that the toy would sink into it.
bool in_table(const Eigen::Vector3d& p) {
  constexpr double kClearance = 0.035;  // the largest toy's half size and a little
  return p.x() > 0.15 - kClearance && p.x() < 0.75 + kClearance &&
         std::abs(p.y()) < 0.5 + kClearance && p.z() < sim::kIcubTableTop + kClearance;
}

Eigen::Vector3d direction(double azimuth, double elevation) {
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
          std::sin(elevation)};
}

}  // namespace

const char* stimulus_name(StimulusKind kind) {
  switch (kind) {
    case StimulusKind::kColour:
      return "colour";
    case StimulusKind::kBright:
      return "bright";
    case StimulusKind::kEdge:
      return "edge";
    case StimulusKind::kMotion:
      return "motion";
  }
  return "?";
}

std::optional<StimulusKind> stimulus_from_name(const std::string& name) {
  for (int k = 0; k < kStimulusKindCount; ++k) {
    if (name == stimulus_name(static_cast<StimulusKind>(k))) return static_cast<StimulusKind>(k);
  }
  return std::nullopt;
}

SaccadeWorld::SaccadeWorld(sim::MujocoBody& body, const perception::DevelopingVision& vision,
                           perception::FeatureOptions detectors, WorldOptions options,
                           std::uint64_t dropout_seed)
    : body_(body),
      vision_(vision),
      detectors_(std::move(detectors)),
      options_(options),
      dropout_rng_(dropout_seed),
      width_(vision.camera().width),
      height_(vision.camera().height) {
  clear();
}

void SaccadeWorld::set_stage(int stage) {
  perception::check_vision_stage(stage);
  stage_ = stage;
  detectors_.reset();
  cached_ = false;
}

double SaccadeWorld::field_radius_px() const { return vision_.filter(stage_).field_radius_px; }

void SaccadeWorld::clear() {
  for (int i = 0; i < names::kToyCount; ++i)
    body_.world().set_mocap_position(names::kToyBodies[i], away(i));
  shown_.reset();
  cached_ = false;
}

Eigen::Vector3d SaccadeWorld::point_at_pixel(const Eigen::Vector2d& pixel, double depth) const {
  // The camera's pose is not exposed (only its projection), so find the direction whose point at
  // `depth` projects onto `pixel`: a coarse search over directions, then Gauss-Newton.
  const Eigen::Vector3d eye = body_.world().site_position(kEyeSite);
  auto error_at = [&](const Eigen::Vector2d& a) -> std::optional<Eigen::Vector2d> {
    const auto px = body_.world().project_to_pixels(kCamera, eye + depth * direction(a.x(), a.y()));
    if (!px) return std::nullopt;
    return *px - pixel;
  };
  Eigen::Vector2d best(0.0, 0.0);
  double best_norm = std::numeric_limits<double>::infinity();
  const double step = 5.0 * std::numbers::pi / 180.0;
  for (double az = -std::numbers::pi; az < std::numbers::pi; az += step) {
    for (double el = -1.4; el <= 1.4; el += step) {
      const auto e = error_at({az, el});
      if (e && e->norm() < best_norm) {
        best_norm = e->norm();
        best = {az, el};
      }
    }
  }
  for (int it = 0; it < 10 && best_norm > 1e-3; ++it) {
    const Eigen::Vector2d e0 = *error_at(best);
    Eigen::Matrix2d jac;
    constexpr double kH = 1e-6;
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d a = best;
      a[j] += kH;
      const auto e = error_at(a);
      if (!e) return eye + depth * direction(best.x(), best.y());
      jac.col(j) = (*e - e0) / kH;
    }
    if (std::abs(jac.determinant()) < 1e-12) break;
    const Eigen::Vector2d next = best - jac.inverse() * e0;
    const auto e1 = error_at(next);
    if (!e1 || e1->norm() >= e0.norm()) break;
    best = next;
    best_norm = e1->norm();
  }
  return eye + depth * direction(best.x(), best.y());
}

bool SaccadeWorld::present(StimulusKind kind, double radius_px, std::mt19937_64& rng) {
  clear();
  const Eigen::Vector2d centre(width_ / 2.0, height_ / 2.0);
  const double margin = options_.rim_margin_px;
  const double r = std::min(radius_px, centre.norm()) - margin;
  if (r <= 0.0) return false;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> depth(options_.min_depth, options_.max_depth);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const Eigen::Vector2d offset(r * u(rng), r * u(rng));
    const double d = depth(rng);
    if (offset.norm() > r) continue;
    const Eigen::Vector2d px = centre + offset;
    if (px.x() < margin || px.x() > width_ - margin || px.y() < margin ||
        px.y() > height_ - margin) {
      continue;
    }
    const Eigen::Vector3d p = point_at_pixel(px, d);
    if (in_table(p)) continue;
    toy_centre_ = p;
    shown_ = kind;
    shake_.setZero();
    if (kind == StimulusKind::kMotion) {
      // Across the line of sight, in a random direction.
      const Eigen::Vector3d sight = (p - body_.world().site_position(kEyeSite)).normalized();
      Eigen::Vector3d a = sight.cross(Eigen::Vector3d::UnitZ());
      if (a.norm() < 1e-6) a = Eigen::Vector3d::UnitY();
      a.normalize();
      const Eigen::Vector3d b = sight.cross(a).normalized();
      const double phi = std::uniform_real_distribution<double>(0.0, 2 * std::numbers::pi)(rng);
      shake_ = options_.motion_step_m * (std::cos(phi) * a + std::sin(phi) * b);
    }
    body_.world().set_mocap_position(toy_of(kind), toy_centre_ + 0.5 * shake_);
    cached_ = false;
    return true;
  }
  return false;
}

void SaccadeWorld::show_all_toys() {
  clear();
  // From the centre outwards, so that the widening field reveals them one after another.
  const Eigen::Vector2d centre(width_ / 2.0, height_ / 2.0);
  const Eigen::Vector2d at[4] = {{0.0, 0.0}, {-45.0, 20.0}, {70.0, -45.0}, {-120.0, -75.0}};
  const StimulusKind kinds[4] = {StimulusKind::kColour, StimulusKind::kMotion,
                                 StimulusKind::kBright, StimulusKind::kEdge};
  const double scale = width_ / 320.0;
  for (int i = 0; i < 4; ++i) {
    body_.world().set_mocap_position(toy_of(kinds[i]), point_at_pixel(centre + scale * at[i], 0.5));
  }
}

body::ImageRGB SaccadeWorld::capture_raw() { return body_.capture_rgb(kCamera); }

perception::DevelopedImage SaccadeWorld::develop(const body::ImageRGB& raw) const {
  perception::DevelopedImage d = vision_.apply(stage_, raw);
  if (views_) (*views_)[kCamera] = d.image;
  return d;
}

body::ImageRGB SaccadeWorld::frame() {
  ++counters_.frames;
  if (outage_left_ == 0 && options_.dropout_rate > 0.0 &&
      std::uniform_real_distribution<double>(0.0, 1.0)(dropout_rng_) < options_.dropout_rate) {
    outage_left_ = options_.dropout_frames;
    ++counters_.outages;
  }
  if (outage_left_ > 0) {
    --outage_left_;
    ++counters_.frames_dropped;
    return {};
  }
  return body_.capture_rgb(kCamera);
}

body::ImageRGB SaccadeWorld::wait_for_frame() {
  for (int k = 0; k <= options_.retry_frames; ++k) {
    body::ImageRGB img = frame();
    if (!img.empty()) return img;
    body_.advance(options_.frame_period);  // the next frame comes a frame period later
  }
  ++counters_.gave_up;
  return {};
}

std::optional<learning::saccades::RetinaTarget> SaccadeWorld::locate() {
  if (!shown_) return std::nullopt;
  if (cached_ && cached_time_ == body_.time()) return cached_target_;
  cached_ = true;
  cached_time_ = body_.time();
  cached_target_ = look(*shown_);
  cached_time_ = body_.time();  // a look at a shaken toy takes a frame period
  return cached_target_;
}

std::optional<learning::saccades::RetinaTarget> SaccadeWorld::look(StimulusKind kind) {
  ++counters_.looks;
  const char* toy = toy_of(kind);
  // The shaken toy: one frame at one end of its shake, the next a frame period later at the
  // other, with the eyes still; motion is measured between the two.
  if (kind == StimulusKind::kMotion) {
    detectors_.reset();
    body_.world().set_mocap_position(toy, toy_centre_ - 0.5 * shake_);
    const body::ImageRGB first = wait_for_frame();
    if (first.empty()) return std::nullopt;
    detectors_.detect(develop(first));
    body_.world().set_mocap_position(toy, toy_centre_ + 0.5 * shake_);
    body_.advance(options_.frame_period);
  }
  const body::ImageRGB raw = wait_for_frame();
  if (raw.empty()) return std::nullopt;
  const perception::Features f = detectors_.detect(develop(raw));
  if (kind != StimulusKind::kMotion) detectors_.reset();  // the eyes may move before the next
  std::optional<Eigen::Vector2d> px;
  switch (kind) {
    case StimulusKind::kColour:
      for (const auto& t : f.colour) {
        if (t.colour == 0) {  // red: the ball
          px = t.retina_px;
          break;
        }
      }
      break;
    case StimulusKind::kBright:
      if (!f.bright.empty()) px = f.bright.front().retina_px;
      break;
    case StimulusKind::kEdge:
      if (!f.edges.empty()) px = f.edges.front().retina_px;
      break;
    case StimulusKind::kMotion:
      if (!f.motion.empty()) px = f.motion.front().retina_px;
      break;
  }
  if (!px) return std::nullopt;
  ++counters_.looks_seen;
  return learning::saccades::RetinaTarget{*px, width_, height_};
}

learning::saccades::TargetLocator SaccadeWorld::locator() {
  return [this] { return locate(); };
}

std::optional<Eigen::Vector2d> SaccadeWorld::true_retina() const {
  if (!shown_) return std::nullopt;
  const auto px =
      body_.world().project_to_pixels(kCamera, body_.world().body_position(toy_of(*shown_)));
  if (!px) return std::nullopt;
  const Eigen::Vector2d size(width_, height_);
  return (*px - 0.5 * size).cwiseProduct(Eigen::Vector2d(320.0 / width_, 240.0 / height_));
}

void look_around(sim::MujocoBody& body, bool neck_free, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  constexpr double kDeg = std::numbers::pi / 180.0;
  const body::JointGroupInfo& eyes = body.joint_group(names::kEyes);
  Eigen::VectorXd e = body.joint_positions(names::kEyes);
  e[0] = eyes.lower[0] + u(rng) * (eyes.upper[0] - eyes.lower[0]);  // tilt
  e[1] = eyes.lower[1] + u(rng) * (eyes.upper[1] - eyes.lower[1]);  // version
  e[2] = 0.0;                                                       // vergence
  body::MoveOptions move;
  move.tolerance = 0.002;
  move.settle_speed = 0.02;
  move.timeout = 2.0;
  if (neck_free) {
    Eigen::VectorXd n = body.joint_positions(names::kNeck);
    n[0] = (-20.0 + 30.0 * u(rng)) * kDeg;  // pitch -20..10 deg
    n[1] = 0.0;                             // roll
    n[2] = (-25.0 + 50.0 * u(rng)) * kDeg;  // yaw -25..25 deg
    body.command_positions(names::kEyes, e);
    body::move_joints(body, names::kNeck, n, move);
  }
  body::move_joints(body, names::kEyes, e, move);
}

Posture posture(const sim::MujocoBody& body) {
  return {body.joint_positions(names::kEyes), body.joint_positions(names::kNeck)};
}
void restore(sim::MujocoBody& body, const Posture& p) {
  body::MoveOptions move;
  move.tolerance = 0.002;
  move.settle_speed = 0.02;
  move.timeout = 2.0;
  body.command_positions(names::kEyes, p.eyes);
  body::move_joints(body, names::kNeck, p.neck, move);
  body::move_joints(body, names::kEyes, p.eyes, move);
}

Eigen::Vector2d learner_field_of_view(const perception::StageFilter& f, int width, int height,
                                      const learning::saccades::SaccadeOptions& o) {
  const Eigen::Vector2d scale(static_cast<double>(o.retina_width) / width,
                              static_cast<double>(o.retina_height) / height);
  const double r = f.field_radius_px;
  const double w = std::isinf(r) ? width : std::min<double>(width, 2.0 * r);
  const double h = std::isinf(r) ? height : std::min<double>(height, 2.0 * r);
  return {w * scale.x(), h * scale.y()};
}

}  // namespace ontogeny::experiments::saccades
