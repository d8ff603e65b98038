#include "experiments/reaching/icub_eyes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "body/motion.h"
#include "core/check.h"
#include "learning/saccades/vergence.h"
#include "perception/stereo_match.h"
#include "sim/icub_platform.h"

namespace ontogeny::experiments::reaching {

namespace n = sim::icub_names;
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kTilt = 0, kVersion = 1, kVergence = 2;  // in the eye group
constexpr int kNeckPitch = 0, kNeckYaw = 2;            // in the neck group
constexpr int kWristPitch = 5;                         // in an arm group

body::MoveOptions head_move() {
  body::MoveOptions m;
  m.tolerance = 0.002;
  m.settle_speed = 0.02;
  m.timeout = 1.0;
  return m;
}

}  // namespace

perception::DevelopingVisionOptions infant_vision_options() {
  perception::DevelopingVisionOptions o;
  o.scaling = perception::VisionScaling::kRelativeToMature;  // as `saccades`
  return o;
}

IcubEyes::IcubEyes(sim::MujocoBody& body, perception::FeatureOptions detectors, EyesOptions options)
    : body_(body),
      options_(options),
      left_vision_(perception::VisionTable::infant(), body.camera_intrinsics(n::kLeftCamera),
                   infant_vision_options()),
      right_vision_(perception::VisionTable::infant(), body.camera_intrinsics(n::kRightCamera),
                    infant_vision_options()),
      left_detectors_(detectors),
      right_detectors_(detectors),
      camera_(body.camera_intrinsics(n::kLeftCamera)) {
  ONTOGENY_CHECK(options_.vergence_match == "detector" ||
                     options_.vergence_match == "correlation" ||
                     options_.vergence_match == "motion_correlation",
                 "EyesOptions: vergence_match must be detector, correlation or motion_correlation, "
                 "got '{}'",
                 options_.vergence_match);
}

perception::DevelopedImage IcubEyes::developed(const char* camera) {
  ++frames_;
  const bool left = std::string(camera) == n::kLeftCamera;
  perception::DevelopedImage d =
      (left ? left_vision_ : right_vision_).apply(stage_, body_.capture_rgb(camera));
  if (views_) (*views_)[camera] = d.image;
  return d;
}

std::optional<Eigen::Vector2d> IcubEyes::find_hand(const char* camera,
                                                   const std::string& arm_group) {
  const Eigen::VectorXd rest = body_.joint_positions(arm_group);
  const perception::DevelopedImage before = developed(camera);
  Eigen::VectorXd wiggled = rest;
  const auto& info = body_.joint_group(arm_group);
  const double room_up = info.upper[kWristPitch] - rest[kWristPitch];
  wiggled[kWristPitch] += (room_up > options_.wiggle_deg * kDeg ? 1.0 : -1.0) *
                          options_.wiggle_deg * kDeg;  // towards the side with room
  body_.command_positions(arm_group, wiggled);
  body_.advance(options_.wiggle_seconds);
  const perception::DevelopedImage after = developed(camera);
  body_.command_positions(arm_group, rest);
  body_.advance(options_.wiggle_seconds);
  const bool left = std::string(camera) == n::kLeftCamera;
  if (options_.vergence_match == "motion_correlation") {
    // Only the hand moves, so the change shows its moving parts alone, the same in both eyes.
    body::ImageRGB change = perception::change_image(before.image, after.image);
    if (!left) {
      if (left_change_.empty()) return std::nullopt;
      return perception::match_on_row(left_change_, change, Eigen::Vector2d(camera_.cx, camera_.cy),
                                      options_.change_match);
    }
    left_change_ = std::move(change);
  }
  auto& detectors = left ? left_detectors_ : right_detectors_;
  const auto moving = detectors.motion_targets(before.image, after.image, &after.field_mask);
  if (moving.empty()) return std::nullopt;
  return moving.front().retina_px;
}

std::optional<Eigen::Vector2d> IcubEyes::find_toy(const char* camera) {
  const bool left = std::string(camera) == n::kLeftCamera;
  const perception::DevelopedImage d = developed(camera);
  auto& detectors = left ? left_detectors_ : right_detectors_;
  for (const auto& t : detectors.colour_targets(d.image, &d.field_mask)) {  // largest first
    if (left) {
      left_toy_colour_ = t.colour;
      return t.retina_px;
    }
    // The right eye's match: the left's colour, on (about) the left's fixated row.
    const bool same_colour = !left_toy_colour_ || t.colour == *left_toy_colour_;
    if (same_colour && std::abs(t.retina_px.y() - camera_.cy) <= options_.row_tolerance_px) {
      return t.retina_px;
    }
  }
  return std::nullopt;
}

bool IcubEyes::centre_once(const Eigen::Vector2d& pixel) {
  // The left eye's turn that centres the pixel: right of centre turns right (version down),
  // below turns down (tilt down).
  const double d_yaw = -std::atan((pixel.x() - camera_.cx) / camera_.fx);
  const double d_pitch = -std::atan((pixel.y() - camera_.cy) / camera_.fy);
  Eigen::VectorXd eyes = body_.joint_positions(n::kEyes);
  Eigen::VectorXd neck = body_.joint_positions(n::kNeck);
  const auto& e = body_.joint_group(n::kEyes);
  const auto& k = body_.joint_group(n::kNeck);
  const double margin = options_.eye_margin_deg * kDeg;
  auto split = [&](int eye, int neck_joint, double delta) {
    const double wanted = eyes[eye] + delta;
    const double held = std::clamp(wanted, e.lower[eye] + margin, e.upper[eye] - margin);
    eyes[eye] = held;
    neck[neck_joint] =
        std::clamp(neck[neck_joint] + (wanted - held), k.lower[neck_joint], k.upper[neck_joint]);
  };
  // The neck's fixed share of the whole gaze, the eyes the rest (what their range leaves to the
  // neck goes to it), so that one gaze is always one head configuration.
  auto share = [&](int eye, int neck_joint, double delta) {
    const double gaze = neck[neck_joint] + eyes[eye] + delta;
    neck[neck_joint] =
        std::clamp(options_.neck_share * gaze, k.lower[neck_joint], k.upper[neck_joint]);
    eyes[eye] = gaze - neck[neck_joint];
    split(eye, neck_joint, 0.0);
  };
  const Eigen::VectorXd eyes_before = eyes, neck_before = neck;
  if (options_.neck_share >= 0.0) {
    share(kVersion, kNeckYaw, d_yaw);
    share(kTilt, kNeckPitch, d_pitch);
  } else {
    split(kVersion, kNeckYaw, d_yaw);
    split(kTilt, kNeckPitch, d_pitch);
  }
  if ((eyes - eyes_before).norm() + (neck - neck_before).norm() < 1e-6) return false;
  body_.command_positions(n::kEyes, eyes);
  body::move_joints(body_, n::kNeck, neck, head_move());
  body::move_joints(body_, n::kEyes, eyes, head_move());
  return true;
}

bool IcubEyes::centre(const Finder& find, int& saccades) {
  for (int s = 0; s <= options_.max_saccades; ++s) {
    const auto pixel = find(n::kLeftCamera);
    if (!pixel) return false;
    const Eigen::Vector2d offset(pixel->x() - camera_.cx, pixel->y() - camera_.cy);
    if (offset.norm() <= options_.fovea_px) return true;
    if (s == options_.max_saccades || !centre_once(*pixel)) return false;
    ++saccades;
  }
  return false;
}

bool IcubEyes::head_follows() {
  Eigen::VectorXd eyes = body_.joint_positions(n::kEyes);
  Eigen::VectorXd neck = body_.joint_positions(n::kNeck);
  const auto& k = body_.joint_group(n::kNeck);
  const double left_eye_yaw = eyes[kVersion] - 0.5 * eyes[kVergence];
  const double yaw =
      std::clamp(neck[kNeckYaw] + left_eye_yaw, k.lower[kNeckYaw], k.upper[kNeckYaw]);
  const double pitch =
      std::clamp(neck[kNeckPitch] + eyes[kTilt], k.lower[kNeckPitch], k.upper[kNeckPitch]);
  eyes[kVersion] -= yaw - neck[kNeckYaw];
  eyes[kTilt] -= pitch - neck[kNeckPitch];
  if (std::abs(yaw - neck[kNeckYaw]) + std::abs(pitch - neck[kNeckPitch]) < 0.5 * kDeg) {
    return false;
  }
  neck[kNeckYaw] = yaw, neck[kNeckPitch] = pitch;
  body_.command_positions(n::kEyes, eyes);
  body::move_joints(body_, n::kNeck, neck, head_move());
  body::move_joints(body_, n::kEyes, eyes, head_move());
  return true;
}

// The right eye's finder: the left's, or the left's foveal patch found in the right image.
Finder IcubEyes::right_finder(const Finder& find) {
  if (options_.vergence_match != "correlation") return find;
  const perception::DevelopedImage left = developed(n::kLeftCamera);
  return [this, left](const char* camera) {
    return perception::match_on_row(left.image, developed(camera).image,
                                    Eigen::Vector2d(camera_.cx, camera_.cy));
  };
}

Look IcubEyes::fixate(const Finder& find) {
  Look look;
  look.fixated = centre(find, look.saccades);
  for (int r = 0; look.fixated && options_.head_follows && r < 2 && head_follows(); ++r) {
    look.fixated = centre(find, look.saccades);
  }
  if (look.fixated) {
    const Finder right = right_finder(find);
    const auto verged = learning::saccades::converge_eyes(
        body_,
        [&]() -> std::optional<double> {
          const auto p = right(n::kRightCamera);
          if (!p) return std::nullopt;
          return p->x() - body_.camera_intrinsics(n::kRightCamera).cx;
        },
        options_.vergence);
    look.converged = verged.converged;
  }
  look.gaze = gaze();
  look.head = head();
  return look;
}

learning::reaching::Gaze IcubEyes::gaze() const {
  const Eigen::VectorXd eyes = body_.joint_positions(n::kEyes);
  const Eigen::VectorXd neck = body_.joint_positions(n::kNeck);
  return {(neck[kNeckYaw] + eyes[kVersion]) / kDeg, (neck[kNeckPitch] + eyes[kTilt]) / kDeg,
          eyes[kVergence] / kDeg};
}

Eigen::VectorXd IcubEyes::head() const {
  Eigen::VectorXd h(6);
  h << body_.joint_positions(n::kNeck), body_.joint_positions(n::kEyes);
  return h;
}

void IcubEyes::look_to(const Eigen::VectorXd& head) {
  body_.command_positions(n::kEyes, head.tail<3>());
  body::move_joints(body_, n::kNeck, head.head<3>(), head_move());
  body::move_joints(body_, n::kEyes, head.tail<3>(), head_move());
}

std::vector<Eigen::VectorXd> IcubEyes::search_postures(bool left_side) const {
  const double side = left_side ? 1.0 : -1.0;  // neck yaw: positive looks left
  std::vector<Eigen::VectorXd> out;
  for (const double pitch_deg : {-30.0, -40.0}) {
    for (const double yaw_deg : {20.0, 0.0, 40.0}) {
      Eigen::VectorXd h = Eigen::VectorXd::Zero(6);
      h[kNeckPitch] = pitch_deg * kDeg;
      h[kNeckYaw] = side * yaw_deg * kDeg;
      out.push_back(h);
    }
  }
  return out;
}

}  // namespace ontogeny::experiments::reaching
