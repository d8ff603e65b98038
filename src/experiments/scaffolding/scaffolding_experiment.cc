#include "experiments/scaffolding/scaffolding_experiment.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "core/progress.h"
#include "learning/scaffolding/gravity_compensation.h"
#include "perception/image_io.h"
#include "perception/range_image.h"
#include "report/report.h"
#include "sim/object_file.h"
#include "sim/range_camera.h"
#include "sim/scaffolding_platform.h"

namespace ontogeny::experiments {

namespace n = sim::scaffolding_names;
namespace gc = learning::scaffolding;

core::ConfigSchema ScaffoldingExperiment::schema() const {
  core::ConfigSchema s = common_schema();
  s.add_double("gravity.step_deg", 10.0, 1.0, 60.0,
               "grid step of the scan over q5, q6 (+-60 deg) and q7 (+-180 deg) (paper: 10)")
      .add_double("gravity.settle_seconds", 0.02, 0.002, 1.0,
                  "time the arm rests at each scan posture before the reading, s")
      .add_double("gravity.force_noise", 0.05, 0.0, 5.0,
                  "standard deviation of the noise added to each force reading, N (ours: a "
                  "Nitta sensor's resolution is of this order)")
      .add_double("gravity.moment_noise", 0.005, 0.0, 0.5,
                  "standard deviation of the noise added to each moment reading, N m")
      .add_int("gravity.repeats", 500, 1, 5000,
               "random halvings of the two-fold cross-validation (paper: 500)")
      .add_bool("gravity.offset", false,
                "fit a constant sensor offset too (a tenth input fixed at 1); eq. 1 has none")
      .add_string_list("objects.training", {"mug_small", "mug_medium", "mug_large"},
                       "training mugs: object files in models/objects, by name")
      .add_string_list("objects.novel", {"jug", "pan", "bucket", "box", "ball"},
                       "novel objects: object files in models/objects, by name")
      .add_string("objects.extra_dir", "", {},
                  "a folder whose *.xml object files join the novel objects")
      .add_double("objects.x", sim::kDefaultObjectPosition.x(), -2.0, 2.0,
                  "where each object stands for perception, robot frame x, m")
      .add_double("objects.y", sim::kDefaultObjectPosition.y(), -2.0, 2.0,
                  "where each object stands for perception, robot frame y, m")
      .add_double("objects.yaw_deg", 30.0, -180.0, 180.0,
                  "each object's turn about the vertical, degrees")
      .add_double("perception.min_confidence", 0.5, 0.0, 1.0,
                  "range pixels below this confidence are dropped (paper: empirical)");
  return s;
}

namespace {

struct NamedObject {
  sim::ObjectModel model;
  bool training = false;
};

// Every object the run uses, training mugs first. Throws sim::ModelError naming the file.
std::vector<NamedObject> load_objects(const core::Config& c) {
  std::vector<NamedObject> out;
  for (const std::string& name : c.get_string_list("objects.training")) {
    out.push_back({sim::load_object_file(sim::objects_dir() / (name + ".xml")), true});
  }
  for (const std::string& name : c.get_string_list("objects.novel")) {
    out.push_back({sim::load_object_file(sim::objects_dir() / (name + ".xml")), false});
  }
  if (const std::string& dir = c.get_string("objects.extra_dir"); !dir.empty()) {
    for (const auto& file : sim::list_object_files(dir)) {
      out.push_back({sim::load_object_file(file), false});
    }
  }
  return out;
}

// The camera's optical frame C (x right, y down, z forward) in the robot (world) frame, from the
// platform's camera placement (the paper calibrated it against the hand's kinematics).
Eigen::Isometry3d camera_pose(const sim::ScaffoldingPlatformParams& p) {
  const Eigen::Vector3d forward = (p.camera_target - p.camera_position).normalized();
  const Eigen::Vector3d x = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y_up = x.cross(forward);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = -y_up;
  X.linear().col(2) = forward;
  X.translation() = p.camera_position;
  return X;
}

// The volume over the table (Sec. II-C's region of interest).
perception::RangeSegmentationOptions segmentation_options(const core::Config& c) {
  perception::RangeSegmentationOptions o;
  o.min_confidence = static_cast<float>(c.get_double("perception.min_confidence"));
  o.region_of_interest = Eigen::AlignedBox3d(
      Eigen::Vector3d(sim::kTableMinX, -sim::kTableHalfWidth, sim::kTableTop + 0.005),
      Eigen::Vector3d(sim::kTableMaxX, sim::kTableHalfWidth, sim::kTableTop + 0.4));
  return o;
}

// The range image as grey levels by depth (near bright), object pixels red (Fig. 3, top row).
body::ImageRGB draw_range(const body::RangeFrame& frame, const perception::RangeSegmentation& seg) {
  const int w = frame.depth.width, h = frame.depth.height;
  body::ImageRGB img(w, h);
  float lo = 1e9f, hi = 0.0f;
  for (float d : frame.depth.metres) {
    if (d > 0.0f && std::isfinite(d)) lo = std::min(lo, d), hi = std::max(hi, d);
  }
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const float d = frame.depth.metres[i];
      std::uint8_t* px = img.at(u, v);
      if (seg.labels[i] >= 0) {
        px[0] = 220, px[1] = 30, px[2] = 30;
        continue;
      }
      const double g = d > 0.0f && hi > lo ? 230.0 * (hi - d) / (hi - lo) + 20.0 : 0.0;
      px[0] = px[1] = px[2] = static_cast<std::uint8_t>(std::clamp(g, 0.0, 255.0));
    }
  }
  return img;
}

std::string pct(double fraction) { return fmt::format("{:.1f}", 100.0 * fraction); }

}  // namespace

void ScaffoldingExperiment::validate(const core::Config& c) const {
  try {
    if (load_objects(c).empty()) throw core::ConfigError("objects: no objects to perceive");
  } catch (const sim::ModelError& e) {
    throw core::ConfigError(e.what());
  }
  gc::GravityScanOptions scan;
  scan.step_deg = c.get_double("gravity.step_deg");
  if (const std::string problem = scan.validate(); !problem.empty()) {
    throw core::ConfigError("gravity." + problem);
  }
}

bool ScaffoldingExperiment::run(const RunContext& ctx) {
  const core::Config& c = ctx.config;
  const RunClock clock;
  require_plotting_library();
  ctx.folder.remove_stale({"summary.json", "series.csv", "objects.csv", "report.html"});
  std::mt19937_64 rng(static_cast<std::uint64_t>(c.get_int("seed")));
  const std::vector<NamedObject> objects = load_objects(c);
  double sim_seconds = 0.0;

  // 1. The gravity scan (Sec. II-B.2): the arm rests at each posture of the grid and the sensor's
  // reading, plus noise, is stored with the sensor's orientation from the kinematics.
  gc::GravityScanOptions scan;
  scan.step_deg = c.get_double("gravity.step_deg");
  const std::vector<Eigen::VectorXd> poses = gc::gravity_scan_poses(scan);
  const double settle = c.get_double("gravity.settle_seconds");
  std::normal_distribution<double> force_noise(0.0, c.get_double("gravity.force_noise"));
  std::normal_distribution<double> moment_noise(0.0, c.get_double("gravity.moment_noise"));
  std::vector<gc::GravitySample> samples;
  samples.reserve(poses.size());
  {
    auto body = sim::make_scaffolding_platform({});
    core::Progress progress("scaffolding: gravity scan", static_cast<int>(poses.size()),
                            ctx.show_progress);
    for (std::size_t i = 0; i < poses.size() && !ctx.stop_requested; ++i) {
      body->set_joint_positions(n::kArm, poses[i]);
      body->advance(settle);
      const body::ForceTorqueReading r = body->force_torque(n::kWristForceTorque);
      gc::GravitySample s;
      s.R_WS = r.R_BS;
      for (int k = 0; k < 3; ++k) {
        s.force[k] = r.force[k] + force_noise(rng);
        s.moment[k] = r.moment[k] + moment_noise(rng);
      }
      samples.push_back(s);
      if (i % 50 == 0) progress.update(static_cast<int>(i));
    }
    progress.finish();
    sim_seconds += body->time();
  }
  bool complete = !ctx.stop_requested;

  // Table I and Fig. 2: two-fold cross-validation of eq. 1.
  gc::CrossValidationOptions cv;
  cv.repeats = static_cast<int>(c.get_int("gravity.repeats"));
  cv.seed = static_cast<std::uint64_t>(c.get_int("seed"));
  cv.fit.offset = c.get_bool("gravity.offset");
  std::optional<gc::GravityCrossValidation> table_one;
  if (samples.size() >= 2) table_one = gc::cross_validate_gravity(samples, cv);

  // 2. Range perception of every object on the table (Sec. II-C).
  sim::ScaffoldingPlatformParams base;
  const Eigen::Isometry3d X_RC = camera_pose(base);
  const auto seg_options = segmentation_options(c);
  const Eigen::Vector3d at(c.get_double("objects.x"), c.get_double("objects.y"), sim::kTableTop);
  core::SeriesTable object_table({"object", "training", "has_handle", "seen", "points",
                                  "centroid_x", "centroid_y", "centroid_z"});
  nlohmann::json per_object = nlohmann::json::array();
  nlohmann::json skipped = nlohmann::json::array();
  struct View {
    std::string name;
    std::vector<std::uint8_t> png;
    int points = 0;
  };
  std::vector<View> views;
  for (std::size_t k = 0; k < objects.size() && !ctx.stop_requested; ++k) {
    const NamedObject& o = objects[k];
    sim::ScaffoldingPlatformParams p = base;
    p.objects = {{o.model, at, c.get_double("objects.yaw_deg")}};
    auto body = sim::make_scaffolding_platform(p);
    body->advance(0.3);  // the object settles on the table
    const body::RangeFrame frame = sim::capture_range(*body, n::kRangeCamera, p.range, rng);
    const auto seg = perception::segment_range_image(
        frame, body->camera_intrinsics(n::kRangeCamera), X_RC, seg_options);
    sim_seconds += body->time();
    const bool seen = !seg.objects.empty();
    const int points = seen ? seg.objects.front().size() : 0;
    const Eigen::Vector3d centroid =
        seen ? seg.objects.front().centroid_R : Eigen::Vector3d::Constant(std::nan(""));
    object_table.add_row({static_cast<double>(k), o.training ? 1.0 : 0.0,
                          o.model.has_handle() ? 1.0 : 0.0, seen ? 1.0 : 0.0,
                          static_cast<double>(points), centroid.x(), centroid.y(), centroid.z()});
    if (!seen) {
      fmt::print(stderr,
                 "scaffolding: warning: object '{}' at ({}, {}) is outside the range "
                 "camera's view; skipped\n",
                 o.model.name, at.x(), at.y());
      skipped.push_back(o.model.name);
      continue;
    }
    per_object.push_back({{"name", o.model.name},
                          {"training", o.training},
                          {"has_handle", o.model.has_handle()},
                          {"points", points},
                          {"precision", nullptr},
                          {"recall", nullptr}});
    views.push_back({o.model.name, perception::encode_png(draw_range(frame, seg)), points});
  }
  complete = complete && !ctx.stop_requested;

  // summary.json: what this run measures; the keys of the phases not yet implemented are null.
  nlohmann::json out =
      clock.summary_header("scaffolding", c.get_int("seed"), complete, sim_seconds);
  out["gravity_samples"] = samples.size();
  out["gravity_force_rel_error"] = table_one ? nlohmann::json(table_one->force_mean) : nullptr;
  out["gravity_moment_rel_error"] = table_one ? nlohmann::json(table_one->moment_mean) : nullptr;
  for (const char* key : {"guided_trials", "guided_lift_success_rate", "unguided_lift_success_rate",
                          "first_touch_on_handle_fraction", "handle_precision_train",
                          "handle_recall_train", "handle_precision_novel", "handle_recall_novel",
                          "false_handle_fraction_no_handle", "autonomous_lift_success"}) {
    out[key] = nullptr;
    out["not_implemented"].push_back(key);
  }
  out["objects"] = per_object;
  out["objects_skipped"] = skipped;
  ctx.folder.write_json("summary.json", out);
  core::SeriesTable series({"sample", "R00", "R01", "R02", "R10", "R11", "R12", "R20", "R21", "R22",
                            "fx", "fy", "fz", "mx", "my", "mz"});
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    series.add_row({static_cast<double>(i), s.R_WS(0, 0), s.R_WS(0, 1), s.R_WS(0, 2), s.R_WS(1, 0),
                    s.R_WS(1, 1), s.R_WS(1, 2), s.R_WS(2, 0), s.R_WS(2, 1), s.R_WS(2, 2),
                    s.force.x(), s.force.y(), s.force.z(), s.moment.x(), s.moment.y(),
                    s.moment.z()});
  }
  ctx.folder.write_text("series.csv", series.to_csv());
  ctx.folder.write_text("objects.csv", object_table.to_csv());

  // report.html: Table I, Fig. 2, Fig. 3 (top row) counterparts.
  report::Report r("Ontogeny: learning to grasp with parental scaffolding (paper 003)");
  r.add_paragraph(fmt::format(
      "Seed {}. Gravity scan: {} postures, noise {} N / {} N m; eq. 1 fitted by two-fold "
      "cross-validation with {} repeats. Guided grasping, first-touch regions, the handle "
      "classifier and the autonomous lifts are not implemented yet (summary keys null).",
      c.get_int("seed"), samples.size(), c.get_double("gravity.force_noise"),
      c.get_double("gravity.moment_noise"), cv.repeats));
  if (table_one) {
    r.add_heading("Table I: relative errors on the test folds, percent (mean / std)");
    std::vector<std::vector<std::string>> rows;
    const char* axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      rows.push_back({axes[a], pct(table_one->force[a].mean), pct(table_one->force[a].stddev),
                      pct(table_one->moment[a].mean), pct(table_one->moment[a].stddev)});
    }
    r.add_table({"axis", "force mean", "force std", "moment mean", "moment std"}, rows,
                "Paper: a few percent for force, somewhat more for moment (Table I).");
    auto histogram_series = [](const gc::ErrorHistogram& h, const char* label) {
      report::Series s{.label = label};
      for (std::size_t i = 0; i < h.fraction.size(); ++i) {
        s.x.push_back(100.0 * (i + 0.5) * h.bin_width());
        s.y.push_back(h.fraction[i]);
      }
      return s;
    };
    r.begin_row();
    r.add_line_chart("Fig. 2 (left): E^F, axis-averaged force error",
                     {.label = "relative error, %"}, {.label = "fraction", .min = 0.0},
                     {histogram_series(table_one->force_histogram, "E^F")});
    r.add_line_chart("Fig. 2 (right): E^M, axis-averaged moment error",
                     {.label = "relative error, %"}, {.label = "fraction", .min = 0.0},
                     {histogram_series(table_one->moment_histogram, "E^M")});
    r.end_row();
  }
  r.add_heading("Fig. 3 (top row): range images, segmented objects in red");
  r.begin_row();
  for (const View& v : views) {
    r.add_image(v.name, v.png, "image/png", fmt::format("{} object points", v.points));
  }
  r.end_row();
  r.write(ctx.folder.file("report.html"));
  return complete;
}

}  // namespace ontogeny::experiments
