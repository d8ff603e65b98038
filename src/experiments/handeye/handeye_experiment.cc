#include "experiments/handeye/handeye_experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

#include "body/motion.h"
#include "core/progress.h"
#include "experiments/handeye/handeye_results.h"
#include "learning/handeye/hand_eye_learner.h"
#include "learning/handeye/visual_system.h"
#include "perception/image_io.h"
#include "sim/handeye_platform.h"

namespace ontogeny::experiments {

using learning::handeye::HandEyeLearner;
using learning::handeye::HandEyeOptions;
using learning::handeye::MovementKind;
using learning::handeye::Stimulus;
using learning::handeye::VisualSystem;
using learning::handeye::VisualSystemOptions;
namespace names = sim::handeye_names;

using handeye::HandEyeSettings;

core::ConfigSchema HandEyeExperiment::schema() const {
  return core::declare_keys<HandEyeSettings>();
}

void HandEyeExperiment::validate(const core::Config& c) const {
  const HandEyeSettings settings = core::read_keys<HandEyeSettings>(c);
  core::require_valid(settings.robot);
  require_model_builds([&] { sim::make_handeye_platform(settings.robot); });
}

std::unique_ptr<Results> HandEyeExperiment::make_results(const core::Config& c) const {
  return std::make_unique<handeye::HandEyeResults>(core::read_keys<HandEyeSettings>(c));
}

namespace {

using handeye::ArmResult;
using handeye::HandEyeResults;
using handeye::MovementRow;
using handeye::ReachTest;
using handeye::ReachTrial;

struct ArmNames {
  std::string side, group, touch, fingertip;
};
ArmNames arm_names(const std::string& side) {
  if (side == "left")
    return {"left", names::kLeftArm, names::kLeftTouch, names::kLeftFingertipSite};
  return {"right", names::kRightArm, names::kRightTouch, names::kRightFingertipSite};
}

// The experimenter's world: parks arms, places and removes toys. Scripted, never a learner.
class World {
 public:
  explicit World(sim::MujocoBody& body, double object_height)
      : body_(body), object_z_(object_height / 2.0) {}

  // Arms rest turned outward, straight: out of the other arm's way, still in view.
  Eigen::VectorXd park_pose(const std::string& group) const {
    const auto& g = body_.joint_group(group);
    return Eigen::Vector2d(g.lower[0], g.lower[1]);
  }
  void park(const std::string& group) {
    body::MoveOptions move;
    move.timeout = 3.0;
    body::move_joints(body_, group, park_pose(group), move);
  }
  void place(int object, const Eigen::Vector2d& xy) {
    body_.world().set_mocap_position(names::kObjectBodies[object],
                                     Eigen::Vector3d(xy.x(), xy.y(), object_z_));
  }
  void remove(int object) {
    body_.world().set_mocap_position(names::kObjectBodies[object],
                                     Eigen::Vector3d(5.0 + object, 0.0, object_z_));
  }
  void remove_all() {
    for (int i = 0; i < names::kObjectCount; ++i) remove(i);
  }
  Eigen::Vector2d fingertip(const std::string& site) const {
    return body_.world().site_position(site).head<2>();
  }

 private:
  sim::MujocoBody& body_;
  double object_z_;
};

// Positions the arm can reach, found by the experimenter moving the arm there (the scripted
// world may use the simulator's ground truth; the learner never does).
std::vector<Eigen::Vector2d> reachable_positions(sim::MujocoBody& body, World& world,
                                                 const ArmNames& arm, int count, double clearance,
                                                 std::mt19937_64& rng) {
  const auto& g = body.joint_group(arm.group);
  std::vector<Eigen::Vector2d> out;
  const Eigen::Vector2d park_tip = [&] {
    world.park(arm.group);
    return world.fingertip(arm.fingertip);
  }();
  int attempts = 0;
  while (static_cast<int>(out.size()) < count && attempts++ < 50 * count) {
    Eigen::VectorXd q(g.size());
    for (int j = 0; j < g.size(); ++j) {
      const double span = g.upper[j] - g.lower[j];
      // Keep away from the joint limits, where the workspace thins to a line.
      q[j] = std::uniform_real_distribution<double>(g.lower[j] + 0.1 * span,
                                                    g.upper[j] - 0.1 * span)(rng);
    }
    body::MoveOptions move;
    move.timeout = 3.0;
    body::move_joints(body, arm.group, q, move);
    const Eigen::Vector2d p = world.fingertip(arm.fingertip);
    const bool clear_of_park = (p - park_tip).norm() > clearance;
    const bool apart = std::all_of(out.begin(), out.end(),
                                   [&](const auto& o) { return (o - p).norm() > clearance; });
    if (clear_of_park && apart) out.push_back(p);
  }
  world.park(arm.group);
  return out;
}

ReachTest reach_test(World& world, VisualSystem& vision, HandEyeLearner& learner,
                     const ArmNames& arm, const std::vector<Eigen::Vector2d>& positions,
                     int movement, const StopRequest& stop) {
  ReachTest test;
  test.movement = movement;
  test.planned = static_cast<int>(positions.size());
  vision.set_online_learning(false);  // measure the VM, do not teach it
  for (const Eigen::Vector2d& p : positions) {
    if (stop) break;
    world.park(arm.group);
    vision.rest();
    const std::vector<Stimulus> before = vision.look();
    world.place(0, p);
    const auto outcome = learner.reach(before);
    ReachTrial t;
    t.object_x = p.x();
    t.object_y = p.y();
    t.seen = outcome.seen;
    t.linked = outcome.linked;
    t.touched = outcome.touched;
    world.remove(0);
    if (outcome.linked) {
      // Contact stops the reach at the object's rim; the error is where the merged motor value
      // puts the fingertip with the object gone.
      learner.move_arm(outcome.joint_target);
      t.error_mm = 1000.0 * (world.fingertip(arm.fingertip) - p).norm();
    }
    test.trials.push_back(t);
  }
  world.park(arm.group);
  vision.set_online_learning(true);
  return test;
}

// One saccade to toys at random places, from the resting eye: the error it leaves (px), and
// whether a full fixation needs at most two saccades.
void evaluate_saccades(sim::MujocoBody& body, World& world, VisualSystem& vision, int trials,
                       std::mt19937_64& rng, const StopRequest& stop, handeye::VmResult& out) {
  std::uniform_real_distribution<double> ux(-0.6, 0.6), uy(0.05, 0.5);
  int fixated = 0, tried = 0;
  vision.set_online_learning(false);
  for (int t = 0; t < trials && !stop; ++t) {
    vision.rest();
    const auto before = vision.look();
    world.place(0, {ux(rng), uy(rng)});
    const auto fresh = vision.changes(before, vision.look());
    if (fresh.empty()) {
      world.remove(0);
      continue;
    }
    ++tried;
    const Eigen::Vector2d x = fresh.front().retina;
    const auto motor = vision.saccade_motor(x);
    double error = x.norm();
    if (motor) {
      body::MoveOptions move;
      move.tolerance = vision.options().eye_tolerance;
      move.timeout = 1.0;
      body::move_joints(body, vision.options().eye_group, vision.eye_posture() + *motor, move);
      for (const auto& s : vision.look()) error = std::min(error, s.retina.norm());
      vision.rest();
      const auto fix = vision.fixate(x);
      if (fix.fixated && fix.saccades <= 2) ++fixated;
    }
    out.one_saccade_error_px.push_back(error);
    world.remove(0);
  }
  out.fixation_rate = tried ? static_cast<double>(fixated) / tried : 0.0;
  vision.set_online_learning(true);
}

// Runs one arm's development: random movements with learning, and the periodic reaching tests.
void develop_arm(sim::MujocoBody& body, World& world, VisualSystem& vision,
                 const HandEyeSettings& settings, const ArmNames& arm, std::mt19937_64& rng,
                 const RunContext& ctx, core::Progress& progress, int progress_offset,
                 ArmResult& out) {
  HandEyeOptions options = settings.learner_options();
  options.arm_group = arm.group;
  options.touch_sensor = arm.touch;
  HandEyeLearner learner(body, vision, options);

  const int movements = settings.movements;
  const int test_every = settings.test_every;
  const double clearance = 2.0 * settings.robot.object_radius + 0.03;
  const std::vector<Eigen::Vector2d> positions =
      reachable_positions(body, world, arm, settings.test_positions, clearance, rng);

  auto snapshot = [&] {
    out.repeated = learner.repeated();
    out.ignored = learner.ignored();
    out.unseen = learner.unseen();
    out.links_new = learner.links().new_count();
    out.links_multiple = learner.links().multiple_count();
    out.vmm = learner.vmm();
    out.hsm = learner.hsm();
    out.links = learner.link_records();
  };
  // The baseline test, before any movement: nothing is linked yet.
  out.tests.push_back(reach_test(world, vision, learner, arm, positions, 0, ctx.stop_requested));
  out.rows.push_back({0, 2, 0, 0, 0, 0, 0, body.time()});
  for (int m = 1; m <= movements && !ctx.stop_requested; ++m) {
    const auto outcome = learner.learn_movement(rng, m);
    if (outcome.kind == MovementKind::kRepeated) out.last_repeated_movement = m;
    const int kind = outcome.kind == MovementKind::kRepeated  ? 0
                     : outcome.kind == MovementKind::kIgnored ? 1
                                                              : 2;
    MovementRow row{m,
                    kind,
                    learner.repeated(),
                    learner.ignored(),
                    learner.unseen(),
                    learner.links().new_count(),
                    learner.links().multiple_count(),
                    body.time()};
    row.link_kind = !outcome.link_made ? 0 : outcome.link_kind == core::LinkKind::kNew ? 1 : 2;
    row.links_made = outcome.links_made;
    row.fixated = outcome.fixated;
    row.confirmed = outcome.confirmed;
    row.shoulder = outcome.joints.size() > 0 ? outcome.joints[0] : NAN;
    row.elbow = outcome.joints.size() > 1 ? outcome.joints[1] : NAN;
    out.rows.push_back(row);
    if (m % test_every == 0 || m == movements) {
      out.tests.push_back(
          reach_test(world, vision, learner, arm, positions, m, ctx.stop_requested));
    }
    snapshot();
    const ReachTest& last = out.tests.back();
    progress.update(
        progress_offset + m,
        fmt::format("{} arm: repeated {} ignored {} links {}+{} reach {:.0f}%", arm.side,
                    learner.repeated(), learner.ignored(), learner.links().new_count(),
                    learner.links().multiple_count(), 100.0 * last.success_rate()));
  }
  snapshot();
  world.park(arm.group);
}

// Stage 0: saccade babbling learns the VM with toys scattered on the table, well apart from each
// other and from the parked fingertips, so that no two stimuli can be taken for one another.
void learn_vm(sim::MujocoBody& body, World& world, VisualSystem& vision,
              const HandEyeSettings& settings, std::mt19937_64& rng, const RunContext& ctx,
              handeye::VmResult& out) {
  std::uniform_real_distribution<double> ux(-0.6, 0.6), uy(0.05, 0.5);
  std::vector<Eigen::Vector2d> taken{world.fingertip(names::kLeftFingertipSite),
                                     world.fingertip(names::kRightFingertipSite)};
  for (int i = 0, tries = 0; i < settings.toys && tries < 1000; ++tries) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    if (std::any_of(taken.begin(), taken.end(),
                    [&](const auto& t) { return (t - p).norm() < 0.25; })) {
      continue;
    }
    taken.push_back(p);
    world.place(i++, p);
  }
  const auto babble = vision.learn_by_babbling(settings.babble_movements, settings.refinements,
                                               rng, [&] { return ctx.stop_requested.load(); });
  world.remove_all();
  out.babble_movements = babble.movements;
  out.samples = babble.samples;
  out.fields_learned = babble.fields_learned;
  out.vm = vision.vm();
  evaluate_saccades(body, world, vision, 20, rng, ctx.stop_requested, out);
}

}  // namespace

bool HandEyeExperiment::run(const RunContext& ctx, Results& results) const {
  auto& out = results_as<handeye::HandEyeResults>(results);
  const HandEyeSettings& settings = out.settings;
  std::unique_ptr<sim::MujocoBody> body = sim::make_handeye_platform(settings.robot);
  const SimTimeKeeper time(out.sim_seconds, *body);
  World world(*body, sim::kHandEyeObjectHeight);
  std::mt19937_64 rng(static_cast<std::uint64_t>(settings.seed));
  const std::vector<std::string> sides = settings.sides();
  core::Progress progress("handeye", settings.movements * static_cast<int>(sides.size()),
                          ctx.show_progress);

  VisualSystem vision(*body, settings.vision);
  for (const std::string& side : {std::string("left"), std::string("right")}) {
    world.park(arm_names(side).group);
  }
  vision.rest();
  out.camera_png = perception::encode_png(body->capture_rgb(names::kEyeCamera));
  learn_vm(*body, world, vision, settings, rng, ctx, out.vm);

  // Stage 1: each arm develops in turn.
  for (std::size_t i = 0; i < sides.size() && !ctx.stop_requested; ++i) {
    out.arms.emplace_back();
    out.arms.back().arm = sides[i];
    vision.rest();
    develop_arm(*body, world, vision, settings, arm_names(sides[i]), rng, ctx, progress,
                static_cast<int>(i) * settings.movements, out.arms.back());
  }
  const bool finished = !ctx.stop_requested;
  progress.finish(finished ? "done" : "stopped");
  return finished;
}

}  // namespace ontogeny::experiments
