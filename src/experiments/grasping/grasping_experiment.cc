#include "experiments/grasping/grasping_experiment.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include "core/progress.h"
#include "experiments/grasping/grasping_results.h"
#include "experiments/grasping/grasping_settings.h"
#include "experiments/grasping/icub_hand.h"
#include "experiments/icub_toys.h"
#include "learning/grasping/power_grasp.h"
#include "sim/icub_platform.h"
#include "sim/model_template.h"
#include "sim/object_file.h"

namespace ontogeny::experiments {

namespace n = sim::icub_names;
using grasping::GraspingResults;
using grasping::GraspingSettings;
using learning::grasping::HandLayout;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kReflexWait = 1.0;  // s the palm has to feel the toy before the grasp starts

sim::IcubPlatformParams platform(const GraspingSettings& s, std::vector<sim::ObjectModel> toys) {
  sim::IcubPlatformParams p = s.robot;
  p.objects = std::move(toys);
  return p;
}

// The experimenter's hold on a toy for one grasp.
struct Hold {
  double offset_x = 0.0, offset_z = 0.0;  // m along the palm's width and length
  double turn_deg = 0.0;                  // about the palm normal
};

class Protocol {
 public:
  Protocol(const RunContext& ctx, GraspingResults& out, std::vector<sim::ObjectModel> toys)
      : ctx_(ctx),
        out_(out),
        s_(out.settings),
        toys_(std::move(toys)),
        right_(s_.hand == "right"),
        hand_(grasping::icub_hand_layout(right_)),
        body_(sim::make_icub_platform(platform(s_, toys_))),
        rng_(static_cast<std::uint64_t>(s_.seed)) {
    if (s_.platform_toys == "away") clear_platform_toys(*body_);
    for (const auto& t : toys_) out_.toys.push_back(t.name);
  }

  bool run() {
    const SimTimeKeeper time(out_.sim_seconds, *body_);
    core::Progress progress("grasping", static_cast<int>(toys_.size()) * s_.grasps_per_toy,
                            ctx_.show_progress);
    int done = 0;
    for (int t = 0; t < static_cast<int>(toys_.size()); ++t) {
      for (int g = 0; g < s_.grasps_per_toy; ++g) {
        if (ctx_.stop_requested) return false;
        grasp(t, g);
        progress.update(++done, toys_[static_cast<std::size_t>(t)].name);
      }
      park(t);
    }
    progress.finish("done");
    return true;
  }

 private:
  // One grasp of toy `t`: the hand opened, the toy held against the palm, the reflex.
  void grasp(int t, int g) {
    settle(t);
    open_hand();
    const Hold hold = draw_hold();
    hold_against_palm(t, hold);
    bool felt = false;
    for (double waited = 0.0; waited < kReflexWait && !felt; waited += body_->control_period()) {
      body_->advance(body_->control_period());
      felt = learning::grasping::hand_touched(*body_, hand_, s_.grasp.touch_threshold);
    }
    grasping::GraspRecord r{.toy = t, .grasp = g};
    r.offset_x = hold.offset_x, r.offset_z = hold.offset_z, r.turn_deg = hold.turn_deg;
    r.reflex = felt;
    if (felt) {
      const auto result = learning::grasping::power_grasp(*body_, hand_, s_.grasp,
                                                          ctx_.stop_requested.as_callback());
      r.closure_percent = result.closure_percent;
      r.held = result.object_held;
      r.timed_out = result.timed_out;
      r.seconds = result.seconds;
      for (Eigen::Index k = 0; k < result.encoders.size(); ++k) {
        r.joints_deg.push_back(result.encoders[k] / kDeg);
      }
      for (std::size_t k = 0; k < result.digit_touched.size(); ++k) {
        r.digits_touched += result.digit_touched[k] ? 1 : 0;
        r.stalled += result.stalled[k] ? 1 : 0;
      }
    } else {
      r.closure_percent = std::nan("");  // no reflex: nothing to measure
    }
    out_.grasps.push_back(r);
  }

  // The toy taken away and the hand opened while the arm, pushed by the last squeeze, returns.
  void settle(int t) {
    if (s_.settle_seconds <= 0.0) return;
    park(t);
    open_hand();
    body_->advance(s_.settle_seconds);
  }

  void open_hand() {
    const auto& group = body_->joint_group(hand_.group);
    body_->world().set_joint_positions(hand_.group, group.lower);
  }

  Hold draw_hold() {
    std::uniform_real_distribution<double> offset(-s_.position_jitter, s_.position_jitter);
    std::uniform_real_distribution<double> turn(-s_.rotation_jitter_deg, s_.rotation_jitter_deg);
    Hold h;
    h.offset_x = offset(rng_);
    h.offset_z = offset(rng_);
    h.turn_deg = turn(rng_);
    return h;
  }

  // The toy's graspable part centred on the palm, across it (its x along the hand's x, the
  // fingers' joint axes, turned half a turn about the palm normal so that a hammer's head lies
  // on the little finger's side, away from the thumb; a handle turned handle_angle_deg more, its
  // thumb-side end towards the fingers), its surface pressed `press` into the palm.
  void hold_against_palm(int t, const Hold& hold) {
    const sim::ObjectModel& toy = toys_[static_cast<std::size_t>(t)];
    const char* site = right_ ? n::kRightPalmSite : n::kLeftPalmSite;
    const Eigen::Matrix3d R_WH = body_->world().site_rotation(site);
    const Eigen::Vector3d normal_H(0.0, right_ ? 1.0 : -1.0, 0.0);  // palm normal, hand frame
    // The hands are mirror images: the same turn of the handle is the opposite one about the
    // normal.
    const double oblique_deg = toy.has_handle() ? (right_ ? 1 : -1) * s_.handle_angle_deg : 0.0;
    const Eigen::Matrix3d R_HT =
        Eigen::AngleAxisd(std::numbers::pi + (hold.turn_deg + oblique_deg) * kDeg, normal_H)
            .toRotationMatrix();
    const Eigen::Matrix3d R_WT = R_WH * R_HT;
    const Eigen::Vector3d centre_T = 0.5 * (toy.handle_lo + toy.handle_hi);
    const double half_across =
        0.5 * (R_HT * (toy.handle_hi - toy.handle_lo)).cwiseAbs().dot(normal_H.cwiseAbs());
    const Eigen::Vector3d target_W =
        body_->world().site_position(site) +
        R_WH * (normal_H * (half_across - s_.press) +
                Eigen::Vector3d(hold.offset_x, 0.0, hold.offset_z - s_.along_fingers));
    Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
    X_WT.linear() = R_WT;
    X_WT.translation() = target_W - R_WT * centre_T;
    body_->world().set_mocap_pose(toy.name, X_WT);
  }

  void park(int t) { park_toy(*body_, toys_, t); }

  const RunContext& ctx_;
  GraspingResults& out_;
  const GraspingSettings& s_;
  std::vector<sim::ObjectModel> toys_;
  bool right_;
  HandLayout hand_;
  std::unique_ptr<sim::MujocoBody> body_;
  std::mt19937_64 rng_;
};

}  // namespace

core::ConfigSchema GraspingExperiment::schema() const {
  return core::declare_keys<GraspingSettings>();
}

void GraspingExperiment::validate(const core::Config& c) const {
  const GraspingSettings s = core::read_keys<GraspingSettings>(c);
  core::require_valid(s.robot, "robot.");
  core::require_valid(s.grasp, "grasp.");
  const std::vector<sim::ObjectModel> toys = load_icub_toys(s.objects_dir);
  require_model_builds([&] { sim::make_icub_platform(platform(s, toys)); });
}

std::unique_ptr<Results> GraspingExperiment::make_results(const core::Config& c) const {
  return std::make_unique<GraspingResults>(core::read_keys<GraspingSettings>(c));
}

bool GraspingExperiment::run(const RunContext& ctx, Results& results) const {
  auto& out = results_as<GraspingResults>(results);
  Protocol protocol(ctx, out, load_icub_toys(out.settings.objects_dir));
  return protocol.run();
}

}  // namespace ontogeny::experiments
