#include "experiments/handeye/handeye_results.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/stats.h"
#include "sim/handeye_platform.h"

namespace ontogeny::experiments::handeye {

double ReachTest::success_rate() const {
  if (trials.empty()) return NAN;
  const auto hits =
      std::count_if(trials.begin(), trials.end(), [](const auto& t) { return t.touched; });
  return static_cast<double>(hits) / static_cast<double>(trials.size());
}

int ReachTest::linked() const {
  return static_cast<int>(
      std::count_if(trials.begin(), trials.end(), [](const auto& t) { return t.linked; }));
}

int ReachTest::hits_en_route(double contact_distance_mm) const {
  return static_cast<int>(std::count_if(trials.begin(), trials.end(), [&](const auto& t) {
    return t.touched && t.linked && t.error_mm > contact_distance_mm;
  }));
}

std::optional<double> ReachTest::median_error_mm() const {
  std::vector<double> e;
  for (const ReachTrial& t : trials) {
    if (t.linked) e.push_back(t.error_mm);
  }
  return core::median(e);
}

std::optional<double> ArmResult::success_at(int movement) const {
  std::optional<double> out;
  for (const ReachTest& t : tests) {
    if (t.movement <= movement && t.complete()) out = t.success_rate();
  }
  return out;
}

std::optional<int> windowed_maturity(const std::vector<int>& events, int last_movement, int window,
                                     int allowed) {
  if (events.empty()) return std::nullopt;
  // A window breaks the rule iff it holds events i..i+allowed, which fit in one window when
  // they lie less than `window` apart; the last such window may start at events[i] at latest,
  // so maturity is the largest such events[i] (0 if none).
  int maturity = 0;
  for (std::size_t i = 0; i + static_cast<std::size_t>(allowed) < events.size(); ++i) {
    if (events[i + static_cast<std::size_t>(allowed)] - events[i] < window) {
      maturity = std::max(maturity, events[i]);
    }
  }
  // At least one complete window must follow: one that starts at maturity + 1.
  if (maturity + window > last_movement) return std::nullopt;
  return maturity;
}

std::optional<int> ArmResult::maturity_movement() const {
  std::vector<int> link_making_repeats;
  for (const MovementRow& row : rows) {
    if (row.kind == 0 && row.links_made > 0) link_making_repeats.push_back(row.movement);
  }
  const int last_movement = rows.empty() ? 0 : rows.back().movement;
  return windowed_maturity(link_making_repeats, last_movement, kMaturityWindow, kMaturityAllowed);
}

std::optional<double> ArmResult::repeated_fraction_first(int count) const {
  int made = 0, repeats = 0;
  for (const MovementRow& row : rows) {
    if (row.movement < 1 || row.movement > count) continue;
    ++made;
    repeats += row.kind == 0;
  }
  if (made < count) return std::nullopt;
  return static_cast<double>(repeats) / count;
}

namespace {

nlohmann::json summarise(const HandEyeResults& r) {
  const HandEyeSettings& settings = r.settings;
  nlohmann::json j;
  j["arms"] = static_cast<int>(r.arms.size());
  j["vm_fields_learned"] = r.vm.fields_learned;
  j["vm_babble_samples"] = r.vm.samples;
  j["saccade_error_px_median"] = number_or_null(core::median(r.vm.one_saccade_error_px));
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
  const int movements = settings.movements;
  // Contact is possible while the fingertip is within object + probe radius of the centre.
  const double contact_mm = 1000.0 * (settings.robot.object_radius + sim::kHandEyeProbeRadius);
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
    m["repeated_fraction_first_60"] = number_or_null(a.repeated_fraction_first(60));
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
  for (const char* key : {"movements_total", "repeated_movements_total", "ignored_movements_total",
                          "unseen_movements_total", "links_new", "links_multiple",
                          "reach_success_at_80", "reach_success_final", "reach_error_mm_final",
                          "reach_linked_final", "reach_hits_en_route_final", "links_from_p2",
                          "repeated_fraction_last_50", "repeated_fraction_first_60"}) {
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
  int last_repeated = 0;  // the later arm's, as maturity
  for (const ArmResult& a : r.arms)
    last_repeated = std::max(last_repeated, a.last_repeated_movement);
  j["last_repeated_movement"] = last_repeated;
  j["maturity_window"] = kMaturityWindow;
  j["maturity_allowed_per_window"] = kMaturityAllowed;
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
                       "confirmed", "shoulder", "elbow", "links_made"});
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
                 m.confirmed ? 1.0 : 0.0, m.shoulder, m.elbow, static_cast<double>(m.links_made)});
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

}  // namespace

nlohmann::json HandEyeResults::summary() const { return summarise(*this); }

std::vector<TableFile> HandEyeResults::tables() const {
  return {{"series.csv", series(*this)}, {"reach_trials.csv", reach_trials(*this)}};
}

std::vector<JsonFile> HandEyeResults::documents() const { return {{"memory.json", memory(*this)}}; }

std::string HandEyeResults::caption() const {
  if (arms.empty()) {
    return fmt::format("eye babbling: {} samples, {} VM fields", vm.samples, vm.fields_learned);
  }
  const ArmResult& a = arms.back();
  std::string text = fmt::format("{} arm: movement {}, repeated {}, links {}", a.arm, a.rows.size(),
                                 a.repeated, a.links.size());
  if (const auto s = a.success_at(static_cast<int>(a.rows.size()))) {
    text += fmt::format("\nreach success {:.2f}", *s);
  }
  return text;
}

}  // namespace ontogeny::experiments::handeye
