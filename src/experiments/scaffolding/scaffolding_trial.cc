#include "experiments/scaffolding/scaffolding_trial.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "body/body.h"
#include "core/check.h"
#include "sim/scaffolding_platform.h"

namespace ontogeny::experiments::scaffolding {

namespace n = sim::scaffolding_names;
namespace gc = learning::scaffolding;

namespace {

constexpr double kDeg = M_PI / 180.0;

// The platform's arm as the robot's reach sees it (Body frames and sensor).
const gc::ArmParts& arm_parts() {
  static const gc::ArmParts parts{n::kArm, n::kPalmSite, n::kWristFtSite, n::kWristForceTorque};
  return parts;
}

// One damped-least-squares step of the palm towards p_goal and the hand towards R_goal.
Eigen::VectorXd reach_step(const body::Body& body, const Eigen::Vector3d& p_goal,
                           const Eigen::Matrix3d& R_goal, double max_move, double max_turn) {
  return gc::reach_step(body, arm_parts(), p_goal, R_goal, max_move, max_turn);
}

// The robot's own kinematics: where its palm is and how its hand is turned (base frame).
Eigen::Vector3d palm_position(const body::Body& body) {
  return body.frame_pose(n::kPalmSite).translation();
}
Eigen::Matrix3d hand_rotation(const body::Body& body) {
  return body.frame_pose(n::kWristFtSite).linear();
}

// Scripted setup: teleports the arm so that the palm is at p with the hand at R.
// Returns the arm's set-points there.
Eigen::VectorXd place_arm(sim::MujocoBody& body, const Eigen::Vector3d& p,
                          const Eigen::Matrix3d& R) {
  Eigen::VectorXd q(7);
  q << 40, 0, 0, -50, 0, 0, 90;
  q *= kDeg;
  for (int it = 0; it < 300; ++it) {
    body.world().set_joint_positions(n::kArm, q);
    q = body.joint_positions(n::kArm);
    const Eigen::VectorXd dq = reach_step(body, p, R, 0.05, 0.2);
    if (dq.norm() < 1e-7) break;
    q += dq;
  }
  body.world().set_joint_positions(n::kArm, q);
  return body.joint_positions(n::kArm);
}

Eigen::VectorXd clamp_to_limits(const body::Body& body, Eigen::VectorXd q) {
  return gc::clamp_to_limits(body, n::kArm, std::move(q));
}

// The closed hand: thumb in opposition and curled, fingers curled (the grasp test's posture).
Eigen::VectorXd closed_hand() {
  Eigen::VectorXd q(16);
  q << 90, 10, 50, 50, 0, 90, 95, 0, 90, 95, 0, 90, 95, 0, 90, 95;
  return q * kDeg;
}

struct Perceived {
  body::RangeFrame frame;
  perception::RangeSegmentation seg;
  int object = -1;  // index into seg.objects, -1: not seen
};

// The object is the largest segment whose centroid is clear of the hand (the robot knows where
// its hand is from its kinematics).
Perceived perceive(sim::MujocoBody& body, const Eigen::Isometry3d& X_RC,
                   const perception::RangeSegmentationOptions& options, std::mt19937_64& rng) {
  Perceived out;
  out.frame = sim::capture_range(body, n::kRangeCamera, sim::RangeCameraOptions{}, rng);
  out.seg = perception::segment_range_image(out.frame, body.camera_intrinsics(n::kRangeCamera),
                                            X_RC, options);
  const Eigen::Vector3d palm = palm_position(body);
  for (std::size_t i = 0; i < out.seg.objects.size(); ++i) {
    if ((out.seg.objects[i].centroid_R - palm).norm() > 0.15) {
      out.object = static_cast<int>(i);
      break;
    }
  }
  return out;
}

// The sensor's gravity-compensated vertical load, N (positive: the hand is pulled down, so the
// wrist holds it up harder).
double vertical_load(const body::Body& body, const gc::GravityModel& gravity) {
  const body::ForceTorqueReading r = body.force_torque(n::kWristForceTorque);
  return (r.R_BS * gravity.external_force(r.R_BS, r.force)).z();
}

// The finger sites' positions (kFingerSites order) from the robot's kinematics, for the first
// touch.
std::vector<Eigen::Vector3d> finger_positions(const body::Body& body) {
  std::vector<Eigen::Vector3d> out;
  for (const char* s : n::kFingerSites) out.push_back(body.frame_pose(s).translation());
  return out;
}

}  // namespace

TurnedTrajectory turn_trajectory(const std::vector<Eigen::VectorXd>& q, int close_step,
                                 const Eigen::Vector3d& from_centre,
                                 const Eigen::Vector3d& to_centre, double angle) {
  ONTOGENY_CHECK(close_step >= 1 && close_step <= static_cast<int>(q.size()),
                 "turn_trajectory: close_step must be in [1, trajectory size], got {} for size {}",
                 close_step, q.size());
  TurnedTrajectory out;
  auto body = sim::make_scaffolding_platform({});
  // The recorded palm poses.
  std::vector<Eigen::Vector3d> p(q.size());
  std::vector<Eigen::Matrix3d> R(q.size());
  for (std::size_t k = 0; k < q.size(); ++k) {
    body->world().set_joint_positions(n::kArm, q[k]);
    p[k] = palm_position(*body);
    R[k] = hand_rotation(*body);
  }
  Eigen::Vector3d shift = to_centre - from_centre;
  shift.z() = 0.0;
  const Eigen::Vector3d axis(from_centre.x(), from_centre.y(), 0.0);
  const int last_reach = close_step - 1;
  Eigen::VectorXd qk = q.front();
  for (std::size_t k = 0; k < q.size(); ++k) {
    // The turned pose: a share s of the turn and move during the reach, all of it after.
    Eigen::Vector3d p_goal;
    Eigen::Matrix3d R_goal;
    if (static_cast<int>(k) <= last_reach) {
      const double x = last_reach > 0 ? double(k) / last_reach : 1.0;
      const double s = x * x * (3.0 - 2.0 * x);
      const Eigen::Matrix3d turn =
          Eigen::AngleAxisd(s * angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      p_goal = axis + s * shift + turn * (p[k] - axis);
      R_goal = turn * R[k];
    } else {
      const Eigen::Matrix3d turn =
          Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const std::size_t c = static_cast<std::size_t>(last_reach);
      p_goal = axis + shift + turn * (p[c] - axis) + (p[k] - p[c]);
      R_goal = turn * R[k];
    }
    // Solved from the previous solution moved by the recorded step (so the arm's redundant
    // motion follows the recording, and no turn gives the recording back).
    if (k > 0) qk = clamp_to_limits(*body, qk + (q[k] - q[k - 1]));
    for (int it = 0; it < 100; ++it) {
      body->world().set_joint_positions(n::kArm, qk);
      qk = body->joint_positions(n::kArm);
      const Eigen::VectorXd dq = reach_step(*body, p_goal, R_goal, 0.05, 0.2);
      if (dq.norm() < 1e-9) break;
      qk = clamp_to_limits(*body, qk + dq);
    }
    body->world().set_joint_positions(n::kArm, qk);
    out.max_position_error =
        std::max(out.max_position_error, (palm_position(*body) - p_goal).norm());
    out.max_orientation_error = std::max(
        out.max_orientation_error, gc::orientation_error(hand_rotation(*body), R_goal).norm());
    out.q.push_back(qk);
  }
  return out;
}

std::vector<Eigen::VectorXd> measured_replay(const std::vector<Eigen::VectorXd>& set_points,
                                             const std::vector<Eigen::VectorXd>& measured,
                                             int close_step, int blend_steps, int every,
                                             double settle_seconds) {
  ONTOGENY_CHECK(!measured.empty() && set_points.size() == measured.size() && close_step >= 0 &&
                     close_step <= static_cast<int>(measured.size()) && blend_steps >= 0 &&
                     every >= 1 && settle_seconds > 0,
                 "measured_replay: set-points and measured postures must be non-empty and as "
                 "many, close_step in [0, size], blend_steps >= 0, every >= 1, settle > 0");
  // The sag at every `every`-th posture (and the last): the arm told to go there on an empty
  // platform, left to settle.
  auto body = sim::make_scaffolding_platform({});
  std::vector<std::size_t> at;
  for (std::size_t k = 0; k < measured.size(); k += static_cast<std::size_t>(every))
    at.push_back(k);
  if (at.back() != measured.size() - 1) at.push_back(measured.size() - 1);
  std::vector<Eigen::VectorXd> sag;
  for (std::size_t k : at) {
    body->world().set_joint_positions(n::kArm, measured[k]);
    body->advance(settle_seconds);
    sag.push_back(measured[k] - body->joint_positions(n::kArm));
  }
  // Each measured posture plus its sag, interpolated between the samples; blended into the
  // recorded set-points over the last blend_steps before the close, the set-points from it on.
  std::vector<Eigen::VectorXd> out;
  out.reserve(measured.size());
  std::size_t i = 0;
  const int blend_from = close_step - blend_steps;
  for (std::size_t k = 0; k < measured.size(); ++k) {
    const int ki = static_cast<int>(k);
    if (ki >= close_step) {
      out.push_back(set_points[k]);
      continue;
    }
    while (i + 1 < at.size() && at[i + 1] <= k) ++i;
    const double u = i + 1 < at.size() ? double(k - at[i]) / double(at[i + 1] - at[i]) : 0.0;
    Eigen::VectorXd q = measured[k] + (1.0 - u) * sag[i];
    if (u > 0.0) q += u * sag[i + 1];
    if (ki >= blend_from) {
      const double w = double(ki - blend_from + 1) / double(blend_steps + 1);
      q = (1.0 - w) * q + w * set_points[k];
    }
    out.push_back(q);
  }
  return out;
}

perception::RangeSegmentationOptions table_segmentation() {
  perception::RangeSegmentationOptions o;
  o.region_of_interest = Eigen::AlignedBox3d(
      Eigen::Vector3d(sim::kTableMinX, -sim::kTableHalfWidth, sim::kTableTop + 0.005),
      Eigen::Vector3d(sim::kTableMaxX, sim::kTableHalfWidth, sim::kTableTop + 0.4));
  return o;
}

Eigen::Isometry3d range_camera_pose() {
  const sim::ScaffoldingPlatformParams p;
  const Eigen::Vector3d forward = (p.camera_target - p.camera_position).normalized();
  const Eigen::Vector3d x = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = -x.cross(forward);
  X.linear().col(2) = forward;
  X.translation() = p.camera_position;
  return X;
}

body::ImageRGB draw_range(const body::RangeFrame& frame, const std::vector<Eigen::Vector2i>& red,
                          const std::vector<Eigen::Vector2i>& yellow) {
  const int w = frame.depth.width, h = frame.depth.height;
  body::ImageRGB img(w, h);
  float lo = 1e9f, hi = 0.0f;
  for (float d : frame.depth.metres) {
    if (d > 0.0f && std::isfinite(d)) lo = std::min(lo, d), hi = std::max(hi, d);
  }
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const float d = frame.depth.metres[static_cast<std::size_t>(v) * w + u];
      const double g = d > 0.0f && hi > lo ? 230.0 * (hi - d) / (hi - lo) + 20.0 : 0.0;
      std::uint8_t* px = img.at(u, v);
      px[0] = px[1] = px[2] = static_cast<std::uint8_t>(std::clamp(g, 0.0, 255.0));
    }
  }
  for (const auto& p : red) {
    std::uint8_t* px = img.at(p.x(), p.y());
    px[0] = 220, px[1] = 30, px[2] = 30;
  }
  for (const auto& p : yellow) {
    std::uint8_t* px = img.at(p.x(), p.y());
    px[0] = 250, px[1] = 220, px[2] = 0;
  }
  return img;
}

namespace {

// One trial on its own platform, a method per phase. Physics trouble is not caught here: a
// body::PhysicsError ends the run, and the runner writes what the trials before it measured.
class Trial {
 public:
  Trial(const TrialSetup& setup, const TrialOptions& o, const gc::GravityModel& gravity,
        std::mt19937_64& rng)
      : setup_(setup), o_(o), gravity_(gravity), rng_(rng), body_(make_body(setup, o)) {
    // Draws of the caregiver, made whether or not it guides, so that a trial's perception noise
    // does not depend on the condition.
    std::normal_distribution<double> aim(0.0, o.caregiver.aim_noise);
    std::normal_distribution<double> aim_deg(0.0, o.caregiver.aim_noise_deg);
    aim_offset_ = Eigen::Vector3d(aim(rng), aim(rng), aim(rng));
    aim_turn_ = aim_deg(rng) * kDeg;
    helps_ = std::bernoulli_distribution(o.caregiver.help_probability);
    care_rng_.seed(rng());
  }

  TrialResult run() {
    try {
      run_phases();
    } catch (const Stopped&) {
      out_.stopped = true;
    }
    out_.sim_seconds = body_->time();
    return std::move(out_);
  }

 private:
  struct Stopped {};  // thrown by record_step when the run's stop request comes mid-trial

  void run_phases() {
    if (look() && !setup_.perceive_only) {
      const double load_before = vertical_load(*body_, gravity_);
      const double z0 = object_height();
      aim_caregiver();
      reach_until_touch();
      if (!out_.aborted) {
        close_and_lift();
        judge(load_before, z0);
      }
    }
  }

  static std::unique_ptr<sim::MujocoBody> make_body(const TrialSetup& setup,
                                                    const TrialOptions& o) {
    sim::ScaffoldingPlatformParams params = o.platform;
    params.objects = {{*setup.object, setup.at, setup.yaw_deg}};
    return sim::make_scaffolding_platform(params);
  }
  const perception::ObjectCloud& cloud() const { return before_.seg.objects[before_.object]; }
  double object_height() const {
    return body_->world().free_body_pose(setup_.object->name).translation().z();
  }
  void record_step() {
    if (setup_.stop_requested && setup_.stop_requested()) throw Stopped{};
    out_.trajectory.push_back(q_cmd_);
    body_->advance(dt_);
    out_.measured.push_back(body_->joint_positions(n::kArm));
  }

  // Start: the hand open, back and above the table's front, clear of the camera's view of the
  // object; a moment for the object to settle; the object perceived, with the ground truth per
  // pixel (the geom its ray meets first). False if the object is not seen.
  bool look() {
    q_cmd_ = place_arm(*body_, setup_.at + Eigen::Vector3d(-0.25, -0.15, 0.2), R0_);
    body_->advance(0.3);
    before_ = perceive(*body_, X_RC_, o_.segmentation, rng_);
    if (before_.object < 0) {
      out_.note = "not seen";
      return false;
    }
    out_.seen = true;
    out_.points = cloud().points_R;
    out_.pixels = cloud().pixels;
    out_.centroid = cloud().centroid_R;
    const perception::NeighbourhoodTruncation cut = perception::truncated_neighbourhoods(
        before_.frame, body_->camera_intrinsics(n::kRangeCamera), X_RC_, before_.seg,
        before_.object, o_.truncation);
    out_.occluded = cut.occluded;
    out_.cut = cut.cut;
    const std::set<std::string> handles(setup_.object->handle_geoms.begin(),
                                        setup_.object->handle_geoms.end());
    const auto cam = body_->camera_intrinsics(n::kRangeCamera);
    for (const Eigen::Vector2i& px : cloud().pixels) {
      const Eigen::Vector3d ray_C((px.x() + 0.5 - cam.cx) / cam.fx,
                                  (px.y() + 0.5 - cam.cy) / cam.fy, 1.0);
      const auto geom = body_->world().ray_geom(X_RC_.translation(), X_RC_.linear() * ray_C);
      out_.true_handle.push_back(geom && handles.count(*geom) > 0);
    }
    if (setup_.perceive_only) out_.before = draw_range(before_.frame, cloud().pixels, {});
    return true;
  }

  // The caregiver's target: the palm outside the handle's bar, the fingers along it.
  void aim_caregiver() {
    guided_ = setup_.guided && setup_.object->has_handle();
    if (!setup_.object->has_handle()) return;
    Eigen::Vector3d bar = Eigen::Vector3d::Zero();
    for (const auto& g : setup_.object->handle_geoms) bar += body_->world().geom_position(g);
    bar /= static_cast<double>(setup_.object->handle_geoms.size());
    Eigen::Vector3d d = bar - body_->world().free_body_pose(setup_.object->name).translation();
    d.z() = 0.0;
    d = Eigen::AngleAxisd(aim_turn_, Eigen::Vector3d::UnitZ()) * d.normalized();
    d_care_ = d;
    R_care_ = gc::hand_facing(-d);
    p_care_ = bar + o_.caregiver.grasp_out * d - o_.caregiver.grasp_back * R_care_.col(2) +
              Eigen::Vector3d(0, 0, o_.caregiver.grasp_height) + aim_offset_;
  }

  // The caregiver (scripted; it sees the world) at time t: pushes the palm towards its grasp.
  void push_as_caregiver(double t) {
    const int w = static_cast<int>(t / o_.caregiver.help_window);
    if (w != window_) window_ = w, helping_ = helps_(care_rng_);
    Eigen::Vector3d e_care = p_care_ - body_->world().site_position(n::kPalmSite);
    if (o_.caregiver.hold_radius > 0.0 && e_care.norm() < o_.caregiver.hold_radius) {
      holding_ = true;
    }
    if (holding_) e_care -= o_.caregiver.hold_press * d_care_;
    if (helping_ || holding_) {
      const Eigen::Vector3d f =
          gc::clip_norm(o_.caregiver.force_gain * e_care, o_.caregiver.max_force);
      const Eigen::Vector3d m = gc::clip_norm(
          o_.caregiver.moment_gain *
              gc::orientation_error(body_->world().site_rotation(n::kWristFtSite), R_care_),
          o_.caregiver.max_moment);
      sim::set_caregiver_wrench(*body_, f, m);
    } else {
      sim::clear_caregiver_wrench(*body_);
    }
  }

  // The reach (or a replayed trajectory) until the first touch. The robot's reach: the palm's
  // path from where it is to the object's centre, the hand at R0; guidance shifts the path and
  // turns the hand.
  void reach_until_touch() {
    gc::FirstTouchDetector touch(o_.touch);
    gc::GuidedReach reach(*body_, arm_parts(), gravity_, out_.centroid, R0_, o_.reach);
    const bool replay = setup_.replay != nullptr;
    const int steps =
        replay ? setup_.replay_close_step : static_cast<int>(std::lround(o_.reach_seconds / dt_));
    for (int k = 0; k < steps; ++k) {
      if (guided_) push_as_caregiver(k * dt_);
      if (replay) {
        q_cmd_ = (*setup_.replay)[static_cast<std::size_t>(k)];
      } else {
        // The robot: its own reach plus what the compensated sensor reading asks for.
        gc::GuidedReach::Step s = reach.step(*body_, q_cmd_);
        q_cmd_ = std::move(s.q);
        if (s.stopped) {
          body_->command_positions(n::kArm, q_cmd_);
          sim::clear_caregiver_wrench(*body_);
          out_.aborted = true;
          out_.note = "caregiver force beyond the safety limit";
          break;
        }
      }
      q_cmd_ = clamp_to_limits(*body_, q_cmd_);
      body_->command_positions(n::kArm, q_cmd_);
      record_step();
      if (touch.update(body_->time(), out_.points, finger_positions(*body_))) {
        out_.touched = true;
        if (!replay) break;
      }
    }
    sim::clear_caregiver_wrench(*body_);
    out_.first_touch.assign(out_.points.size(), false);
    if (touch.touched()) {
      for (int i : touch.touched_points()) out_.first_touch[static_cast<std::size_t>(i)] = true;
    }
    if (out_.aborted) out_.before = draw_range(before_.frame, cloud().pixels, {});
  }

  // Close the fingers, then lift: the replay's recorded lift, or straight up and back towards
  // the shoulder (horizontally), the hand's orientation held.
  void close_and_lift() {
    out_.close_step = static_cast<int>(out_.trajectory.size());
    const Eigen::VectorXd open = body_->joint_positions(n::kHand);
    const int close_steps = std::max(1, static_cast<int>(std::lround(o_.close_seconds / dt_)));
    for (int i = 1; i <= close_steps; ++i) {
      body_->command_positions(n::kHand,
                               open + (closed_hand() - open) * (double(i) / close_steps));
      body_->advance(dt_);
    }
    body_->advance(0.2);
    if (setup_.replay) {
      for (std::size_t k = setup_.replay_close_step; k < setup_.replay->size(); ++k) {
        q_cmd_ = (*setup_.replay)[k];
        body_->command_positions(n::kArm, q_cmd_);
        record_step();
      }
    } else {
      const Eigen::Matrix3d R_hold = hand_rotation(*body_);
      auto move_palm = [&](const Eigen::Vector3d& by, int move_steps) {
        const Eigen::Vector3d from = palm_position(*body_);
        for (int i = 1; i <= move_steps; ++i) {
          const Eigen::Vector3d goal = from + by * (double(i) / move_steps);
          q_cmd_ = clamp_to_limits(*body_, q_cmd_ + reach_step(*body_, goal, R_hold, 0.01, 0.02));
          body_->command_positions(n::kArm, q_cmd_);
          record_step();
        }
      };
      move_palm(Eigen::Vector3d(0, 0, o_.lift_height),
                std::max(1, static_cast<int>(std::lround(o_.lift_seconds / dt_))));
      Eigen::Vector3d back = -palm_position(*body_);
      back.z() = 0.0;
      move_palm(o_.carry_back * back.normalized(),
                std::max(1, static_cast<int>(std::lround(o_.carry_seconds / dt_))));
    }
    body_->advance(o_.hold_seconds);
  }

  // Success: the table seen again where the object stood, and the load on the sensor.
  void judge(double load_before, double z0) {
    out_.load_gain = vertical_load(*body_, gravity_) - load_before;
    const Perceived after = perceive(*body_, X_RC_, o_.segmentation, rng_);
    int table = 0;
    for (const Eigen::Vector2i& px : cloud().pixels) {
      const std::size_t i = static_cast<std::size_t>(px.y()) * after.frame.depth.width + px.x();
      const float d0 = before_.frame.depth.metres[i], d1 = after.frame.depth.metres[i];
      const bool dark = !after.frame.amplitude.empty() &&
                        after.frame.amplitude[i] < o_.segmentation.min_amplitude;
      if (dark || d1 <= 0.0f || d1 > d0 + 0.03f) ++table;
    }
    out_.table_seen = cloud().pixels.empty() ? 0.0 : double(table) / cloud().pixels.size();
    out_.lifted = out_.table_seen >= o_.min_table_seen && out_.load_gain >= o_.min_load;
    out_.rise_true = object_height() - z0;
    std::vector<Eigen::Vector2i> touched_px;
    for (std::size_t i = 0; i < out_.points.size(); ++i) {
      if (out_.first_touch[i]) touched_px.push_back(cloud().pixels[i]);
    }
    out_.before = draw_range(before_.frame, cloud().pixels, touched_px);
    std::vector<Eigen::Vector2i> after_px;
    for (const auto& obj : after.seg.objects) {
      after_px.insert(after_px.end(), obj.pixels.begin(), obj.pixels.end());
    }
    out_.after = draw_range(after.frame, after_px, {});
    if (!out_.trajectory.empty() && !out_.trajectory.back().allFinite()) {
      throw body::PhysicsError("scaffolding trial: the arm's last set-point is not finite");
    }
  }

  const TrialSetup& setup_;
  const TrialOptions& o_;
  const gc::GravityModel& gravity_;
  std::mt19937_64& rng_;
  std::unique_ptr<sim::MujocoBody> body_;
  const double dt_ = body_->control_period();
  const Eigen::Isometry3d X_RC_ = range_camera_pose();
  const Eigen::Matrix3d R0_ = gc::hand_facing(Eigen::Vector3d::UnitY());  // the fixed orientation
  Eigen::Vector3d aim_offset_ = Eigen::Vector3d::Zero();
  double aim_turn_ = 0.0;
  std::bernoulli_distribution helps_;
  std::mt19937_64 care_rng_;
  TrialResult out_;
  Perceived before_;
  Eigen::VectorXd q_cmd_;  // the servos' set-points (the arm sags a little below)
  // The caregiver's target and its state.
  Eigen::Vector3d p_care_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_care_ = R0_;
  Eigen::Vector3d d_care_ = Eigen::Vector3d::Zero();  // from the object's centre to its handle
  bool guided_ = false, helping_ = false, holding_ = false;
  int window_ = -1;
};

}  // namespace

TrialResult run_trial(const TrialSetup& setup, const TrialOptions& o,
                      const gc::GravityModel& gravity, std::mt19937_64& rng) {
  return Trial(setup, o, gravity, rng).run();
}

}  // namespace ontogeny::experiments::scaffolding
