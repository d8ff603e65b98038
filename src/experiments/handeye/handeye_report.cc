// report.html of the `handeye` experiment: our counterparts of paper 001's figures.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/stats.h"
#include "experiments/handeye/handeye_results.h"
#include "report/report.h"

namespace ontogeny::experiments::handeye {
namespace {

using report::Axis;
using report::Circle;
using report::Segment;
using report::Series;

std::string fmt_opt(std::optional<double> v, const char* spec = "{:.2f}") {
  return v && std::isfinite(*v) ? fmt::format(fmt::runtime(spec), *v) : "n/a";
}

// Density colours as in the paper's Fig. 14-15: blue for one link, yellow, then brown for more.
std::string density_colour(int links) {
  if (links <= 1) return "rgba(70,110,220,0.55)";
  if (links == 2) return "rgba(240,200,40,0.65)";
  return "rgba(150,80,30,0.7)";
}

// Fig. 9, 10, 13 and 16: the arm's movements, links and reaching success over its development.
void development_figures(report::Report& r, const ArmResult& a) {
  const std::string who = a.arm + " arm";
  std::vector<double> m, rep, ign, pct, nl, ml;
  for (const auto& row : a.rows) {
    m.push_back(row.movement);
    rep.push_back(row.repeated_total);
    ign.push_back(row.ignored_total);
    pct.push_back(row.movement > 0 ? 100.0 * row.repeated_total / row.movement : NAN);
    nl.push_back(row.links_new);
    ml.push_back(row.links_multiple);
  }
  r.add_heading("Development of the " + who);
  r.begin_row();
  r.add_line_chart(
      "Fig. 9: accumulated movements (" + who + ")", {.label = "movement"},
      {.label = "movements", .min = 0.0},
      {{.label = "repeated", .x = m, .y = rep}, {.label = "ignored", .x = m, .y = ign}},
      fmt::format("Paper: repeated movements virtually stop at about movement 110. "
                  "Ours: the last repeated movement is movement {}; mature (at most {} "
                  "link-making repeat in every {} movements) {}.",
                  a.last_repeated_movement, kMaturityAllowed, kMaturityWindow,
                  a.maturity_movement() ? fmt::format("after movement {}", *a.maturity_movement())
                                        : std::string("not within the run")));
  r.add_line_chart("Fig. 10: repeated movements, % of all (" + who + ")", {.label = "movement"},
                   {.label = "%", .min = 0.0, .max = 100.0},
                   {{.label = "repeated %", .x = m, .y = pct}},
                   "Paper: above 90% until about movement 80, then falling; flat from about 120.");
  r.end_row();
  r.begin_row();
  r.add_line_chart(
      "Fig. 13: links (" + who + ")", {.label = "movement"}, {.label = "links", .min = 0.0},
      {{.label = "new links", .x = m, .y = nl},
       {.label = "multiple links", .x = m, .y = ml},
       {.label = "paper: 77 new", .x = {0, 200}, .y = {77, 77}, .dashed = true},
       {.label = "paper: 14 multiple", .x = {0, 200}, .y = {14, 14}, .dashed = true}},
      fmt::format("Ours: {} new and {} multiple links.", a.links_new, a.links_multiple));
  std::vector<double> tm, ts, te;
  for (const auto& t : a.tests) {
    tm.push_back(t.movement);
    ts.push_back(100.0 * t.success_rate());
    const auto e = t.median_error_mm();
    te.push_back(e ? *e : NAN);
  }
  r.add_line_chart("Fig. 16: reaching success (" + who + ")", {.label = "movement"},
                   {.label = "success %", .min = 0.0, .max = 100.0},
                   {{.label = "ours", .x = tm, .y = ts},
                    {.label = "paper (text): rare before 20, ~70% after 80",
                     .x = {20, 80},
                     .y = {0, 70},
                     .dashed = true}},
                   "One object at the same 10 positions in each test; contact of the fingertip "
                   "probe with the object is a success.");
  r.end_row();
  r.add_line_chart("Reach error (" + who + ")", {.label = "movement"},
                   {.label = "median error, mm", .min = 0.0},
                   {{.label = "fingertip to object centre", .x = tm, .y = te}},
                   "Over the reaches made (fields with links); not in the paper.");
}

// Fig. 11, 12, 14, 15 and the links themselves: the linked VMM and HSM fields, in map units
// (cells) so that fields are circles.
void field_figures(report::Report& r, const ArmResult& a) {
  if (!a.vmm || !a.hsm) return;
  const std::string who = a.arm + " arm";
  std::vector<Circle> vmm_c, hsm_c;
  std::map<int, std::vector<int>> vmm_labels, hsm_labels;
  std::map<int, int> vmm_count, hsm_count;
  for (std::size_t i = 0; i < a.links.size(); ++i) {
    vmm_labels[a.links[i].vmm_field].push_back(static_cast<int>(i + 1));
    hsm_labels[a.links[i].hsm_field].push_back(static_cast<int>(i + 1));
    ++vmm_count[a.links[i].vmm_field];
    ++hsm_count[a.links[i].hsm_field];
  }
  auto label_of = [](const std::vector<int>& ids) {
    std::string s;
    for (std::size_t k = 0; k < ids.size() && k < 3; ++k) {
      if (k) s += ',';
      s += std::to_string(ids[k]);
    }
    if (ids.size() > 3) s += "..";
    return s;
  };
  std::vector<Circle> vmm_d, hsm_d;
  for (const auto& [f, ids] : vmm_labels) {
    const auto& c = a.vmm->field(f).centre;
    vmm_c.push_back(
        {.x = c[0], .y = c[1], .radius = a.vmm->field(f).radius, .label = label_of(ids)});
    vmm_d.push_back({.x = c[0],
                     .y = c[1],
                     .radius = 0.5,
                     .label = std::to_string(vmm_count[f]),
                     .fill = density_colour(vmm_count[f])});
  }
  for (const auto& [f, ids] : hsm_labels) {
    const auto& c = a.hsm->field(f).centre;
    hsm_c.push_back(
        {.x = c[0], .y = c[1], .radius = a.hsm->field(f).radius, .label = label_of(ids)});
    hsm_d.push_back({.x = c[0],
                     .y = c[1],
                     .radius = 0.5,
                     .label = std::to_string(hsm_count[f]),
                     .fill = density_colour(hsm_count[f])});
  }
  const double vn = std::sqrt(static_cast<double>(a.vmm->capacity()));
  const double hn = std::sqrt(static_cast<double>(a.hsm->capacity()));
  r.begin_row();
  r.add_field_map("Fig. 11: linked VMM fields (" + who + ")",
                  {.label = "eye pan, VMM cell", .min = -1.0, .max = vn},
                  {.label = "eye tilt, VMM cell", .min = -1.0, .max = vn}, vmm_c, {},
                  "Each circle is a VMM field with links; the numbers are the links (in the order "
                  "made), matched by number in the HSM figure.");
  r.add_field_map(
      "Fig. 12: linked HSM fields (" + who + ")",
      {.label = "shoulder, HSM cell", .min = -1.0, .max = hn},
      {.label = "elbow, HSM cell", .min = -1.0, .max = hn}, hsm_c, {},
      "HSM fields the links point to; a field with several numbers receives several links.");
  r.end_row();
  r.begin_row();
  r.add_field_map("Fig. 14: link density of the VMM (" + who + ")",
                  {.label = "eye pan, VMM cell", .min = -1.0, .max = vn},
                  {.label = "eye tilt, VMM cell", .min = -1.0, .max = vn}, vmm_d, {},
                  "Links per VMM field: blue 1, yellow 2, brown 3 or more.");
  r.add_field_map("Fig. 15: link density of the HSM (" + who + ")",
                  {.label = "shoulder, HSM cell", .min = -1.0, .max = hn},
                  {.label = "elbow, HSM cell", .min = -1.0, .max = hn}, hsm_d, {},
                  "Links per HSM field: blue 1, yellow 2, brown 3 or more.");
  r.end_row();
  // The links themselves: where in eye space each link was confirmed, joined to its field.
  std::vector<Circle> points;
  std::vector<Segment> segs;
  for (const auto& l : a.links) {
    const Eigen::VectorXd p = a.vmm->to_map_units(l.vmm_position);
    const auto& c = a.vmm->field(l.vmm_field).centre;
    points.push_back({.x = p[0], .y = p[1], .radius = 0.12, .fill = "rgba(20,140,20,0.9)"});
    segs.push_back({.x0 = p[0], .y0 = p[1], .x1 = c[0], .y1 = c[1], .color = "rgba(0,0,0,0.35)"});
  }
  r.add_field_map("Where the links were confirmed (" + who + ")",
                  {.label = "eye pan, VMM cell", .min = -1.0, .max = vn},
                  {.label = "eye tilt, VMM cell", .min = -1.0, .max = vn}, points, segs,
                  "Green: the eye posture fixating the hand at repeat-movement step 1; the line "
                  "joins it to the centre of the VMM field that holds the link.");
}

void arm_figures(report::Report& r, const ArmResult& a) {
  development_figures(r, a);
  field_figures(r, a);
}

}  // namespace

std::string HandEyeResults::report_title() const {
  return "Ontogeny: hand-eye coordination (paper 001)";
}

void HandEyeResults::draw_report(report::Report& r, const RunStatus& status) const {
  const HandEyeResults& res = *this;
  r.add_paragraph(fmt::format(
      "Seed {}; {} movements per arm; reaching test every {} movements at {} positions. {}",
      settings.seed, settings.movements, settings.test_every, settings.test_positions,
      status.complete ? "The run completed."
                      : "The run did NOT complete: these are partial results."));

  std::vector<std::vector<std::string>> rows;
  for (const ArmResult& a : res.arms) {
    const auto maturity = a.maturity_movement();
    rows.push_back(
        {a.arm, maturity ? std::to_string(*maturity) : "not mature",
         std::to_string(a.last_repeated_movement), std::to_string(a.links_new),
         std::to_string(a.links_multiple), fmt_opt(a.success_at(80)),
         fmt_opt(a.tests.empty() ? std::nullopt : std::optional(a.tests.back().success_rate())),
         fmt_opt(a.tests.empty() ? std::nullopt : a.tests.back().median_error_mm(), "{:.0f}")});
  }
  rows.push_back({"paper", "110-125", "110-125", "77", "14", "~0.70", "n/a", "n/a"});
  r.add_table(
      {"arm", "maturity (windowed)", "last repeated movement", "new links", "multiple links",
       "reach success @80", "reach success final", "reach error final (mm)"},
      rows, "Ours beside the paper's reported values.");

  r.add_heading("The eye and its saccades");
  r.begin_row();
  if (!res.camera_png.empty()) {
    r.add_image(
        "The eye's view at rest", res.camera_png, "image/png",
        "Two arms with green fingertips over the white table, seen from the pan/tilt camera.");
  }
  if (res.vm.vm) {
    std::vector<Circle> fields;
    for (const auto& f : res.vm.vm->fields()) {
      if (f.learned) fields.push_back({.x = f.centre[0], .y = -f.centre[1], .radius = f.radius});
    }
    r.add_field_map(
        fmt::format("Fig. 4: the learned VM, {} fields", res.vm.fields_learned),
        {.label = "retina x, px"}, {.label = "retina y (up), px"}, fields, {},
        fmt::format("Polar 20x20 retina map learned by {} babbling saccades. Paper: 94 "
                    "fields. Median error after one saccade: {} px; fixated within two "
                    "saccades: {:.0f}%.",
                    res.vm.babble_movements,
                    res.vm.one_saccade_error_px.empty()
                        ? std::string("n/a")
                        : fmt::format("{:.1f}", *core::median(res.vm.one_saccade_error_px)),
                    100.0 * res.vm.fixation_rate));
  }
  r.end_row();
  for (const ArmResult& a : res.arms) arm_figures(r, a);
}

}  // namespace ontogeny::experiments::handeye
