#include "experiments/grasping/grasping_results.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "core/stats.h"
#include "report/report.h"

namespace ontogeny::experiments::grasping {
namespace {

std::optional<PaperClosure> paper(const std::string& toy) {
  for (const PaperClosure& p : kTableIV) {
    if (toy == p.toy) return p;
  }
  return std::nullopt;
}

// The toys' names by mean closure, largest first: "hammer > ball > cube".
std::string closure_order(const GraspingResults& r) {
  std::vector<std::pair<double, std::string>> by;
  for (int t = 0; t < static_cast<int>(r.toys.size()); ++t) {
    if (const auto m = core::mean(r.closures(t))) by.emplace_back(*m, r.toys[t]);
  }
  std::stable_sort(by.begin(), by.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string out;
  for (const auto& [m, name] : by) out += (out.empty() ? "" : " > ") + name;
  return out;
}

}  // namespace

std::vector<double> GraspingResults::closures(int t) const {
  std::vector<double> out;
  for (const GraspRecord& g : grasps) {
    if (g.toy == t && g.reflex) out.push_back(g.closure_percent);
  }
  return out;
}

nlohmann::json GraspingResults::summary() const {
  nlohmann::json j;
  j["grasps_per_toy"] = settings.grasps_per_toy;
  j["hand"] = settings.hand;
  j["toys"] = toys;
  for (int t = 0; t < static_cast<int>(toys.size()); ++t) {
    const std::vector<double> c = closures(t);
    int held = 0, missed = 0;
    for (const GraspRecord& g : grasps) {
      held += g.toy == t && g.reflex && g.held ? 1 : 0;
      missed += g.toy == t && !g.reflex ? 1 : 0;
    }
    j["reflex_missed_" + toys[t]] = missed;
    j["closure_percent_" + toys[t]] = number_or_null(core::mean(c));
    j["closure_sd_" + toys[t]] = number_or_null(core::sample_standard_deviation(c));
    j["held_fraction_" + toys[t]] =
        number_or_null(c.empty() ? std::nullopt : std::optional(double(held) / c.size()));
  }
  j["closure_order"] = closure_order(*this);
  j["grasps"] = grasps.size();
  return j;
}

std::vector<TableFile> GraspingResults::tables() const {
  std::vector<std::string> columns{"toy",     "grasp",          "reflex",   "closure_percent",
                                   "held",    "digits_touched", "stalled",  "timed_out",
                                   "seconds", "offset_x",       "offset_z", "turn_deg"};
  for (int k = 1; k <= kGraspJoints; ++k) columns.push_back(fmt::format("joint_{}_deg", k));
  core::SeriesTable t(columns);
  for (const GraspRecord& g : grasps) {
    std::vector<double> row{double(g.toy),
                            double(g.grasp),
                            g.reflex ? 1.0 : 0.0,
                            g.closure_percent,
                            g.held ? 1.0 : 0.0,
                            double(g.digits_touched),
                            double(g.stalled),
                            g.timed_out ? 1.0 : 0.0,
                            g.seconds,
                            g.offset_x,
                            g.offset_z,
                            g.turn_deg};
    for (int k = 0; k < kGraspJoints; ++k) {
      row.push_back(k < static_cast<int>(g.joints_deg.size()) ? g.joints_deg[k] : std::nan(""));
    }
    t.add_row(row);
  }
  return {{"grasps.csv", std::move(t)}};
}

std::string GraspingResults::report_title() const {
  return "Ontogeny: the reflexive power grasp (paper 000, Table IV)";
}

void GraspingResults::draw_report(report::Report& r, const RunStatus& /*status*/) const {
  r.add_paragraph(fmt::format(
      "Seed {}. The experimenter held each toy against the {} palm {} times; the hand closed by "
      "Alg. 2 until every joint had stopped on a touch, a surface or its limit. Closure: the "
      "mean share of the 8 grasp joints' ranges, %.",
      settings.seed, settings.hand, settings.grasps_per_toy));
  std::vector<double> ours, theirs;
  std::vector<std::vector<std::string>> rows;
  for (int t = 0; t < static_cast<int>(toys.size()); ++t) {
    const std::vector<double> c = closures(t);
    const auto m = core::mean(c), sd = core::sample_standard_deviation(c);
    const auto p = paper(toys[t]);
    ours.push_back(m.value_or(0.0));
    theirs.push_back(p ? p->mean : 0.0);
    rows.push_back({toys[t], m ? fmt::format("{:.1f}", *m) : "-",
                    sd ? fmt::format("{:.2f}", *sd) : "-", p ? fmt::format("{:.0f}", p->mean) : "-",
                    p ? fmt::format("{:.3f}", p->sd) : "-"});
  }
  r.add_bar_chart("Table IV: hand closure per toy", {.label = "toy"},
                  {.label = "hand closure, %", .min = 0.0, .max = 100.0}, toys,
                  {{.label = "ours (mean)", .y = ours}, {.label = "paper 000", .y = theirs}},
                  "A toy the paper did not use has no paper bar (0).");
  r.add_table(
      {"toy", "ours: mean %", "ours: sd", "paper: mean %", "paper: sigma"}, rows,
      "Order by mean closure: " + closure_order(*this) + ". Paper: hammer 97 > ball 78 > cube 55.");
}

std::string GraspingResults::caption() const {
  if (grasps.empty()) return "placing the first toy in the palm";
  const GraspRecord& g = grasps.back();
  const std::string toy = g.toy < static_cast<int>(toys.size()) ? toys[g.toy] : "?";
  return fmt::format("{} grasp {}: closure {:.0f} %{}", toy, g.grasp + 1, g.closure_percent,
                     g.held ? ", held" : "");
}

}  // namespace ontogeny::experiments::grasping
