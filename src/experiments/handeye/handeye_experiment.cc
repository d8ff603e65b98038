#include "experiments/handeye/handeye_experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

#include "body/motion.h"
#include "core/progress.h"
#include "experiments/handeye/handeye_report.h"
#include "experiments/handeye/handeye_results.h"
#include "learning/handeye/hand_eye_learner.h"
#include "learning/handeye/visual_system.h"
#include "perception/image_io.h"
#include "report/report.h"
#include "sim/handeye_platform.h"

namespace ontogeny::experiments {

using learning::handeye::HandEyeLearner;
using learning::handeye::HandEyeOptions;
using learning::handeye::MovementKind;
using learning::handeye::Stimulus;
using learning::handeye::VisualSystem;
using learning::handeye::VisualSystemOptions;
namespace names = sim::handeye_names;

core::ConfigSchema HandEyeExperiment::schema() const {
  const sim::HandEyePlatformParams robot;
  const HandEyeOptions options;
  core::ConfigSchema s = common_schema();
  s.add_double("robot.upper_arm_length", robot.upper_arm_length, 0.1, 0.6, "upper arm, metres")
      .add_double("robot.forearm_length", robot.forearm_length, 0.1, 0.6, "forearm, metres")
      .add_double("robot.arm_separation", robot.arm_separation, 0.2, 1.2,
                  "distance between the shoulders, metres")
      .add_double("robot.camera_height", robot.camera_height, 0.6, 3.0,
                  "camera above the table, metres")
      .add_double("robot.camera_fovy", robot.camera_fovy, 20.0, 100.0,
                  "camera vertical field of view, degrees")
      .add_int("robot.image_width", robot.image_width, 64, 1280, "camera image width, pixels")
      .add_int("robot.image_height", robot.image_height, 48, 960, "camera image height, pixels")
      .add_double("world.object_radius", robot.object_radius, 0.01, 0.06,
                  "radius of the green objects, metres")
      .add_string("handeye.arms", "both", {"left", "right", "both"},
                  "which arms learn (each learns separately)")
      .add_int("handeye.movements", 200, 1, 5000, "random hand movements per arm")
      .add_int("handeye.test_every", 20, 1, 5000, "a reaching test every N movements")
      .add_int("handeye.test_positions", 10, 1, 100, "object positions per reaching test")
      .add_int("vm.babble_movements", 300, 0, 20000, "random saccades that learn the VM")
      .add_int("vm.refinements", 150, 0, 20000, "directed saccades that correct the VM")
      .add_int("vm.toys", 3, 0, 3, "green toys on the table while the VM learns")
      .add_int("maps.vmm_size", 20, 2, 100, "VMM fields per side (paper: 20)")
      .add_int("maps.hsm_size", 10, 2, 100, "HSM fields per side (paper: 10)")
      .add_double("maps.vmm_radius", options.vmm_radius_cells, 0.3, 5.0,
                  "VMM field radius, in cells")
      .add_double("maps.hsm_radius", options.hsm_radius_cells, 0.3, 5.0,
                  "HSM field radius, in cells")
      .add_double("vision.fovea_radius_px", 3.0, 0.5, 50.0, "fovea radius, pixels")
      .add_double("learning.repeat_amplitude", options.repeat_amplitude, 0.02, 1.5,
                  "largest joint change of repeat-movement step 2, radians")
      .add_double("learning.target_margin", options.target_margin, 0.0, 0.4,
                  "fraction of each joint range kept clear by random movements, at both ends")
      .add_bool("learning.link_second_position", options.link_second_position,
                "also link repeat-movement position P2 once step 3 confirms the hand");
  return s;
}

namespace {

sim::HandEyePlatformParams platform_params(const core::Config& c) {
  sim::HandEyePlatformParams p;
  p.upper_arm_length = c.get_double("robot.upper_arm_length");
  p.forearm_length = c.get_double("robot.forearm_length");
  p.arm_separation = c.get_double("robot.arm_separation");
  p.camera_height = c.get_double("robot.camera_height");
  p.camera_fovy = c.get_double("robot.camera_fovy");
  p.image_width = static_cast<int>(c.get_int("robot.image_width"));
  p.image_height = static_cast<int>(c.get_int("robot.image_height"));
  p.object_radius = c.get_double("world.object_radius");
  return p;
}

}  // namespace

void HandEyeExperiment::validate(const core::Config& c) const {
  if (const std::string problem = platform_params(c).validate(); !problem.empty()) {
    throw core::ConfigError(problem);
  }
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
                     int movement, const std::atomic<bool>& stop) {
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
                       std::mt19937_64& rng, handeye::VmResult& out) {
  std::uniform_real_distribution<double> ux(-0.6, 0.6), uy(0.05, 0.5);
  int fixated = 0, tried = 0;
  vision.set_online_learning(false);
  for (int t = 0; t < trials; ++t) {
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

nlohmann::json number_or_null(std::optional<double> v) {
  if (!v || !std::isfinite(*v)) return nullptr;
  return *v;
}

nlohmann::json summarise(const HandEyeResults& r, const core::Config& c, const RunClock& clock,
                         double sim_seconds) {
  nlohmann::json j = clock.summary_header("handeye", c.get_int("seed"), r.complete, sim_seconds);
  if (!r.error.empty()) j["error"] = r.error;
  j["arms"] = static_cast<int>(r.arms.size());
  j["vm_fields_learned"] = r.vm.fields_learned;
  j["vm_babble_samples"] = r.vm.samples;
  j["saccade_error_px_median"] = number_or_null(handeye::median(r.vm.one_saccade_error_px));
  j["saccade_fixation_rate"] = r.vm.fixation_rate;
  // Headline metrics are the mean over the arms that learned (each learns separately, so each
  // is one run of the paper's protocol); maturity is the latest arm's. Per-arm values follow.
  // Mean over the arms of one per-arm value, skipping arms where it is null.
  auto mean_over_arms = [](const std::vector<nlohmann::json>& arms,
                           const char* key) -> nlohmann::json {
    double sum = 0;
    int n = 0;
    for (const nlohmann::json& arm : arms) {
      if (arm[key].is_null()) continue;
      sum += arm[key].get<double>();
      ++n;
    }
    if (n == 0) return nullptr;
    return sum / n;
  };
  const int movements = static_cast<int>(c.get_int("handeye.movements"));
  // Contact is possible while the fingertip is within object + probe radius of the centre.
  const double contact_mm =
      1000.0 * (c.get_double("world.object_radius") + sim::kHandEyeProbeRadius);
  auto per_arm = [&](const ArmResult& a) {
    const ReachTest* last = nullptr;
    for (const ReachTest& t : a.tests) {
      if (t.complete()) last = &t;
    }
    nlohmann::json m;
    m["movements_total"] = a.rows.empty() ? 0 : a.rows.back().movement;
    m["repeated_movements_total"] = a.repeated;
    m["ignored_movements_total"] = a.ignored;
    m["unseen_movements_total"] = a.unseen;
    const auto maturity = a.maturity_movement();
    m["maturity_movement"] = maturity ? nlohmann::json(*maturity) : nlohmann::json(nullptr);
    m["matured"] = maturity.has_value();
    m["last_repeated_movement"] = a.last_repeated_movement;
    m["links_new"] = a.links_new;
    m["links_multiple"] = a.links_multiple;
    m["links_from_p2"] =
        std::count_if(a.links.begin(), a.links.end(), [](const auto& l) { return l.step == 2; });
    // How often the eye still had to follow the hand at the end: Fig. 10's tail, a steadier view
    // of maturity than the single last repeated movement.
    const int tail = std::min<int>(50, static_cast<int>(a.rows.size()) - 1);
    int tail_repeats = 0;
    for (int k = 0; k < tail; ++k)
      tail_repeats += a.rows[a.rows.size() - 1 - static_cast<std::size_t>(k)].kind == 0;
    m["repeated_fraction_last_50"] = tail > 0 ? static_cast<double>(tail_repeats) / tail : 0.0;
    m["reach_success_at_80"] = number_or_null(a.success_at(80));
    m["reach_success_final"] =
        number_or_null(last ? std::optional(last->success_rate()) : std::nullopt);
    m["reach_error_mm_final"] = number_or_null(last ? last->median_error_mm() : std::nullopt);
    m["reach_linked_final"] = last ? last->linked() : 0;
    m["reach_hits_en_route_final"] = last ? last->hits_en_route(contact_mm) : 0;
    return m;
  };
  std::vector<nlohmann::json> arms;
  for (const ArmResult& a : r.arms) arms.push_back(per_arm(a));
  for (const char* key :
       {"movements_total", "repeated_movements_total", "ignored_movements_total",
        "unseen_movements_total", "links_new", "links_multiple", "reach_success_at_80",
        "reach_success_final", "reach_error_mm_final", "reach_linked_final",
        "reach_hits_en_route_final", "links_from_p2", "repeated_fraction_last_50"}) {
    j[key] = mean_over_arms(arms, key);
  }
  // Maturity of the run: the later arm's; not observed (null) if any arm did not mature.
  std::optional<int> maturity = r.arms.empty() ? std::nullopt : std::optional<int>(0);
  for (const ArmResult& a : r.arms) {
    const auto m = a.maturity_movement();
    maturity = maturity && m ? std::optional<int>(std::max(*maturity, *m)) : std::nullopt;
  }
  j["maturity_movement"] = maturity ? nlohmann::json(*maturity) : nlohmann::json(nullptr);
  j["matured"] = maturity.has_value();
  j["reach_contact_distance_mm"] = contact_mm;
  std::vector<std::string> arm_names;
  for (const ArmResult& a : r.arms) arm_names.push_back(a.arm);
  j["arm_names"] = arm_names;  // series.csv's arm column indexes this list
  j["headline_is_mean_over_arms"] = true;
  j["movements_per_arm"] = movements;
  for (std::size_t i = 0; i < r.arms.size(); ++i) {
    for (auto it = arms[i].begin(); it != arms[i].end(); ++it) {
      j[r.arms[i].arm + "_" + it.key()] = it.value();
    }
  }
  return j;
}

core::SeriesTable series(const HandEyeResults& r) {
  core::SeriesTable t({"arm", "movement", "kind", "repeated_total", "ignored_total", "unseen_total",
                       "repeated_percent", "links_new", "links_multiple", "sim_time",
                       "reach_success_rate", "reach_error_mm_median", "link_kind", "fixated",
                       "confirmed", "shoulder", "elbow"});
  for (std::size_t a = 0; a < r.arms.size(); ++a) {
    const ArmResult& arm = r.arms[a];
    for (const MovementRow& m : arm.rows) {
      const ReachTest* test = nullptr;
      for (const ReachTest& candidate : arm.tests) {
        if (candidate.movement == m.movement) test = &candidate;
      }
      const auto err = test ? test->median_error_mm() : std::nullopt;
      t.add_row({static_cast<double>(a), static_cast<double>(m.movement),
                 static_cast<double>(m.kind), static_cast<double>(m.repeated_total),
                 static_cast<double>(m.ignored_total), static_cast<double>(m.unseen_total),
                 m.movement > 0 ? 100.0 * m.repeated_total / m.movement : NAN,
                 static_cast<double>(m.links_new), static_cast<double>(m.links_multiple),
                 m.sim_time, test && test->complete() ? test->success_rate() : NAN,
                 err ? *err : NAN, static_cast<double>(m.link_kind), m.fixated ? 1.0 : 0.0,
                 m.confirmed ? 1.0 : 0.0, m.shoulder, m.elbow});
    }
  }
  return t;
}

// The learned memory: VM fields, and per arm the linked VMM and HSM fields and the links, so a
// later tool can load or inspect what the robot learned.
nlohmann::json memory(const HandEyeResults& r) {
  auto field_json = [](const core::FieldMap& map, int i) {
    const core::Field& f = map.field(i);
    nlohmann::json j;
    j["index"] = i;
    const Eigen::VectorXd centre = map.to_raw_units(f.centre);
    j["centre_raw"] = std::vector<double>(centre.data(), centre.data() + centre.size());
    j["radius_map_units"] = f.radius;
    if (f.learned)
      j["motor"] = std::vector<double>(f.motor.data(), f.motor.data() + f.motor.size());
    return j;
  };
  nlohmann::json j;
  if (r.vm.vm) {
    nlohmann::json vm = nlohmann::json::array();
    for (int i = 0; i < r.vm.vm->capacity(); ++i) {
      if (r.vm.vm->field(i).learned) vm.push_back(field_json(*r.vm.vm, i));
    }
    j["vm"] = {
        {"capacity", r.vm.vm->capacity()}, {"units", "retina px -> eye rad"}, {"fields", vm}};
  }
  for (const ArmResult& a : r.arms) {
    nlohmann::json links = nlohmann::json::array();
    for (const auto& l : a.links) {
      links.push_back(
          {{"vmm_field", l.vmm_field},
           {"hsm_field", l.hsm_field},
           {"vmm_position_rad", {l.vmm_position[0], l.vmm_position[1]}},
           {"joints_rad", std::vector<double>(l.joints.data(), l.joints.data() + l.joints.size())},
           {"movement", l.movement},
           {"step", l.step}});
    }
    j["arms"][a.arm] = {{"vmm_capacity", a.vmm ? a.vmm->capacity() : 0},
                        {"hsm_capacity", a.hsm ? a.hsm->capacity() : 0},
                        {"links", links}};
  }
  return j;
}

core::SeriesTable reach_trials(const HandEyeResults& r) {
  core::SeriesTable t(
      {"arm", "movement", "object_x", "object_y", "seen", "linked", "touched", "error_mm"});
  for (std::size_t a = 0; a < r.arms.size(); ++a) {
    for (const ReachTest& test : r.arms[a].tests) {
      for (const ReachTrial& trial : test.trials) {
        t.add_row({static_cast<double>(a), static_cast<double>(test.movement), trial.object_x,
                   trial.object_y, trial.seen ? 1.0 : 0.0, trial.linked ? 1.0 : 0.0,
                   trial.touched ? 1.0 : 0.0, trial.linked ? trial.error_mm : NAN});
      }
    }
  }
  return t;
}

// Runs one arm's development: random movements with learning, and the periodic reaching tests.
void develop_arm(sim::MujocoBody& body, World& world, VisualSystem& vision, const core::Config& c,
                 const ArmNames& arm, std::mt19937_64& rng, const RunContext& ctx,
                 core::Progress& progress, int progress_offset, ArmResult& out) {
  HandEyeOptions options;
  options.arm_group = arm.group;
  options.touch_sensor = arm.touch;
  options.vmm_size = static_cast<int>(c.get_int("maps.vmm_size"));
  options.hsm_size = static_cast<int>(c.get_int("maps.hsm_size"));
  options.vmm_radius_cells = c.get_double("maps.vmm_radius");
  options.hsm_radius_cells = c.get_double("maps.hsm_radius");
  options.repeat_amplitude = c.get_double("learning.repeat_amplitude");
  options.link_second_position = c.get_bool("learning.link_second_position");
  options.target_margin = c.get_double("learning.target_margin");
  HandEyeLearner learner(body, vision, options);

  const int movements = static_cast<int>(c.get_int("handeye.movements"));
  const int test_every = static_cast<int>(c.get_int("handeye.test_every"));
  const double clearance = 2.0 * c.get_double("world.object_radius") + 0.03;
  const std::vector<Eigen::Vector2d> positions = reachable_positions(
      body, world, arm, static_cast<int>(c.get_int("handeye.test_positions")), clearance, rng);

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

}  // namespace

bool HandEyeExperiment::run(const RunContext& ctx) {
  const core::Config& c = ctx.config;
  const RunClock clock;
  require_plotting_library();  // fail before simulating, not after
  ctx.folder.remove_stale(
      {"summary.json", "series.csv", "reach_trials.csv", "report.html", "memory.json"});
  HandEyeResults results;
  std::unique_ptr<sim::MujocoBody> body = sim::make_handeye_platform(platform_params(c));
  World world(*body, sim::kHandEyeObjectHeight);
  std::mt19937_64 rng(static_cast<std::uint64_t>(c.get_int("seed")));

  std::vector<std::string> sides;
  const std::string arms = c.get_string("handeye.arms");
  if (arms == "left" || arms == "both") sides.push_back("left");
  if (arms == "right" || arms == "both") sides.push_back("right");
  const int movements = static_cast<int>(c.get_int("handeye.movements"));
  core::Progress progress("handeye", movements * static_cast<int>(sides.size()), ctx.show_progress);

  auto write_outputs = [&] {
    ctx.folder.write_json("summary.json", summarise(results, c, clock, body->time()));
    ctx.folder.write_text("series.csv", series(results).to_csv());
    ctx.folder.write_text("reach_trials.csv", reach_trials(results).to_csv());
    ctx.folder.write_json("memory.json", memory(results));
    write_handeye_report(ctx.folder.file("report.html"), results, c);
  };

  try {
    VisualSystemOptions vision_options;
    vision_options.fovea_radius_px = c.get_double("vision.fovea_radius_px");
    VisualSystem vision(*body, vision_options);
    for (const std::string& side : {std::string("left"), std::string("right")}) {
      world.park(arm_names(side).group);
    }
    vision.rest();
    results.camera_png = perception::encode_png(body->capture_rgb(names::kEyeCamera));

    // Stage 0: saccade babbling with toys scattered on the table, well apart from each other and
    // from the parked fingertips, so that no two stimuli can be taken for one another.
    std::uniform_real_distribution<double> ux(-0.6, 0.6), uy(0.05, 0.5);
    const int toys = static_cast<int>(c.get_int("vm.toys"));
    std::vector<Eigen::Vector2d> taken{world.fingertip(names::kLeftFingertipSite),
                                       world.fingertip(names::kRightFingertipSite)};
    for (int i = 0, tries = 0; i < toys && tries < 1000; ++tries) {
      const Eigen::Vector2d p(ux(rng), uy(rng));
      if (std::any_of(taken.begin(), taken.end(),
                      [&](const auto& t) { return (t - p).norm() < 0.25; })) {
        continue;
      }
      taken.push_back(p);
      world.place(i++, p);
    }
    const auto babble = vision.learn_by_babbling(static_cast<int>(c.get_int("vm.babble_movements")),
                                                 static_cast<int>(c.get_int("vm.refinements")), rng,
                                                 [&] { return ctx.stop_requested.load(); });
    world.remove_all();
    results.vm.babble_movements = babble.movements;
    results.vm.samples = babble.samples;
    results.vm.fields_learned = babble.fields_learned;
    results.vm.vm = vision.vm();
    evaluate_saccades(*body, world, vision, 20, rng, results.vm);

    // Stage 1: each arm develops in turn.
    for (std::size_t i = 0; i < sides.size() && !ctx.stop_requested; ++i) {
      results.arms.emplace_back();
      results.arms.back().arm = sides[i];
      vision.rest();
      develop_arm(*body, world, vision, c, arm_names(sides[i]), rng, ctx, progress,
                  static_cast<int>(i) * movements, results.arms.back());
    }
    results.complete = !ctx.stop_requested;
    progress.finish(results.complete ? "done" : "stopped");
  } catch (const body::PhysicsError& e) {
    results.complete = false;
    results.error = e.what();
    write_outputs();
    throw;
  }
  write_outputs();
  return results.complete;
}

}  // namespace ontogeny::experiments
