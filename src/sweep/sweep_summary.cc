#include "sweep/sweep_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <set>

#include "core/check.h"
#include "core/run_folder.h"
#include "core/stats.h"
#include "experiments/headlines.h"
#include "report/report.h"

namespace ontogeny::sweep {
namespace {

// A null of a `null_means_never` key (headlines.h): it ranks after every number.
constexpr double kNever = std::numeric_limits<double>::infinity();

// The keys whose null is an event that never came, for the experiment.
std::set<std::string> never_keys(const std::string& experiment) {
  std::set<std::string> out;
  for (const experiments::Headline& h : experiments::headlines(experiment)) {
    if (h.null_means_never) out.insert(h.key);
  }
  return out;
}

std::optional<double> value_of(const nlohmann::json& v, const std::string& key,
                               const std::set<std::string>& never) {
  if (v.is_number()) return v.get<double>();
  if (v.is_null() && never.count(key) > 0) return kNever;
  return std::nullopt;
}

// The arms a run names (`arm_names`, as handeye does), or none.
std::vector<std::string> arm_names(const nlohmann::json& s) {
  std::vector<std::string> out;
  const auto names = s.find("arm_names");
  if (names == s.end() || !names->is_array()) return out;
  for (const auto& arm : *names) {
    if (arm.is_string()) out.push_back(arm.get<std::string>());
  }
  return out;
}

// Each key that every arm has as `<arm>_<key>`: the arms' values together, as `<key>[arms]`.
void pool_arms(const nlohmann::json& s, const std::vector<std::string>& arms,
               const std::set<std::string>& never, RunValues& out) {
  if (arms.empty()) return;
  for (const auto& [k, v] : s.items()) {
    if (k.rfind(arms.front() + "_", 0) != 0) continue;
    const std::string base = k.substr(arms.front().size() + 1);
    std::vector<double> values;
    bool every_arm = true;
    for (const std::string& arm : arms) {
      const auto it = s.find(arm + "_" + base);
      every_arm = every_arm && it != s.end();
      if (it == s.end()) continue;
      if (const auto x = value_of(*it, base, never)) values.push_back(*x);
    }
    if (every_arm && !values.empty()) out.pooled[base + "[arms]"] = values;
  }
}

// A complete run's values (wall-clock keys included: they are measured too), or nothing for an
// incomplete run.
std::optional<RunValues> run_values(const SweepRun& run, const std::set<std::string>& never) {
  std::ifstream in(run.folder / "summary.json");
  if (!in) return std::nullopt;
  nlohmann::json s;
  try {
    s = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
  if (!s.is_object() || !s.value("complete", false)) return std::nullopt;
  // An arm's own key (`<arm>_<key>`) reads a null as its key does.
  const std::vector<std::string> arms = arm_names(s);
  std::set<std::string> never_here = never;
  for (const std::string& arm : arms) {
    for (const std::string& k : never) never_here.insert(arm + "_" + k);
  }
  RunValues out;
  for (const auto& [k, v] : s.items()) {
    if (k == "seed") continue;
    if (const auto x = value_of(v, k, never_here)) out.columns[k] = *x;
    if (!v.is_array()) continue;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i].is_number()) out.columns[fmt::format("{}[{}]", k, i + 1)] = v[i].get<double>();
    }
  }
  pool_arms(s, arms, never, out);
  return out;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(double v) { return v == kNever ? "never" : fmt::format("{:.6g}", v); }

}  // namespace

std::pair<double, double> bootstrap_median_interval(const std::vector<double>& values,
                                                    int resamples, std::uint64_t seed) {
  ONTOGENY_CHECK(!values.empty() && resamples > 0, "bootstrap: {} values, {} resamples",
                 values.size(), resamples);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
  std::vector<double> medians, sample(values.size());
  for (int r = 0; r < resamples; ++r) {
    for (double& x : sample) x = values[pick(rng)];
    medians.push_back(*core::median(sample));
  }
  return {*core::quantile(medians, 0.025), *core::quantile(medians, 0.975)};
}

namespace {

using RunNumbers = std::vector<std::optional<RunValues>>;

RunNumbers read_numbers(const std::vector<SweepRun>& runs, const std::string& experiment) {
  const std::set<std::string> never = never_keys(experiment);
  RunNumbers out;
  for (const SweepRun& run : runs) out.push_back(run_values(run, never));
  return out;
}

// The summaries of `runs`, whose values (read_numbers) are `per_run`.
std::vector<ConditionSummary> summarise(const std::vector<SweepRun>& runs,
                                        const RunNumbers& per_run) {
  std::map<int, ConditionSummary> by;
  std::map<int, std::map<std::string, std::vector<double>, NaturalLess>> values;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SweepRun& run = runs[i];
    ConditionSummary& c = by[run.condition];
    c.condition = run.condition;
    c.label = condition_label(run);
    ++c.runs;
    const auto& n = per_run[i];
    if (!n) continue;
    ++c.complete;
    auto& into = values[run.condition];
    for (const auto& [k, v] : n->columns) into[k].push_back(v);
    for (const auto& [k, v] : n->pooled) into[k].insert(into[k].end(), v.begin(), v.end());
  }
  std::vector<ConditionSummary> out;
  for (auto& [index, c] : by) {
    for (const auto& [key, v] : values[index]) {
      MetricSummary m;
      m.key = key;
      m.n = static_cast<int>(v.size());
      m.median = *core::median(v);
      m.q1 = *core::quantile(v, 0.25);
      m.q3 = *core::quantile(v, 0.75);
      std::tie(m.ci_low, m.ci_high) = bootstrap_median_interval(v);
      c.metrics.push_back(m);
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

bool NaturalLess::operator()(const std::string& a, const std::string& b) const {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i])) != 0;
    const bool db = std::isdigit(static_cast<unsigned char>(b[j])) != 0;
    if (da && db) {  // whole digit runs compare as numbers: shorter (no leading zeros) is less
      std::size_t ei = i, ej = j;
      while (ei < a.size() && std::isdigit(static_cast<unsigned char>(a[ei])) != 0) ++ei;
      while (ej < b.size() && std::isdigit(static_cast<unsigned char>(b[ej])) != 0) ++ej;
      const std::string x = a.substr(i, ei - i), y = b.substr(j, ej - j);
      if (x.size() != y.size()) return x.size() < y.size();
      if (x != y) return x < y;
      i = ei, j = ej;
      continue;
    }
    if (a[i] != b[j]) return a[i] < b[j];
    ++i, ++j;
  }
  return a.size() - i < b.size() - j;
}

std::vector<ConditionSummary> summarise(const std::vector<SweepRun>& runs,
                                        const std::string& experiment) {
  return summarise(runs, read_numbers(runs, experiment));
}

void write_sweep_outputs(const SweepPlan& plan, const std::vector<SweepRun>& runs) {
  const core::RunFolder folder = core::RunFolder::open(plan.out);
  // sweep.csv: the union of the runs' numeric keys, sorted.
  const RunNumbers per_run = read_numbers(runs, plan.experiment);  // each summary.json once
  std::set<std::string, NaturalLess> keys;
  for (const auto& n : per_run) {
    if (n) {
      for (const auto& [k, v] : n->columns) keys.insert(k);
    }
  }
  std::string csv = "run,condition,seed,complete";
  // (appended piecewise: GCC 12 warns falsely on "," + std::string)
  for (const GridAxis& a : plan.grid) csv.append(",").append(csv_field(a.key));
  for (const std::string& k : keys) csv.append(",").append(csv_field(k));
  csv += "\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SweepRun& r = runs[i];
    csv += fmt::format("{},{},{},{}", r.name, r.condition, r.seed, per_run[i] ? 1 : 0);
    for (const auto& [k, v] : r.values) csv.append(",").append(csv_field(v));
    for (const std::string& k : keys) {
      csv += ",";
      if (per_run[i] && per_run[i]->columns.count(k)) csv += number(per_run[i]->columns.at(k));
    }
    csv += "\n";
  }
  folder.write_text("sweep.csv", csv);

  const std::vector<ConditionSummary> summary = summarise(runs, per_run);
  // The experiment's headline keys first, in their order, each with the paper's value.
  const std::vector<experiments::Headline> headlines = experiments::headlines(plan.experiment);
  // A headline's pooled arms (`key[arms]`) rank with it: per arm is how paper 001 reports it.
  auto headline_rank = [&](const std::string& key) {
    const std::string arms = "[arms]";
    const bool pooled = key.size() > arms.size() && key.ends_with(arms);
    const std::string base = pooled ? key.substr(0, key.size() - arms.size()) : key;
    const auto it = std::find_if(headlines.begin(), headlines.end(),
                                 [&](const experiments::Headline& h) { return h.key == base; });
    return static_cast<std::size_t>(it - headlines.begin());  // headlines.size(): not one
  };
  std::string table =
      "condition,label,runs,complete,key,n,median,q1,q3,ci_low,ci_high,headline,paper\n";
  report::Report html(fmt::format("Ontogeny sweep: {}", plan.experiment));
  html.add_paragraph(fmt::format(
      "{} runs: {} seed(s) x {} condition(s). Per condition and key: the median over the complete "
      "runs, the quartiles, and a bootstrap 95 % interval of the median (2000 resamples); the "
      "experiment's headline metrics first, the paper's value beside each (blank where the paper "
      "gives none).",
      runs.size(), plan.seeds.size(), summary.size()));
  for (const ConditionSummary& c : summary) {
    std::vector<const MetricSummary*> ordered;
    for (const MetricSummary& m : c.metrics) ordered.push_back(&m);
    std::stable_sort(ordered.begin(), ordered.end(), [&](const auto* a, const auto* b) {
      return headline_rank(a->key) < headline_rank(b->key);
    });
    std::vector<std::vector<std::string>> head_rows, rows;
    for (const MetricSummary* m : ordered) {
      const std::size_t rank = headline_rank(m->key);
      const bool headline = rank < headlines.size();
      const std::string paper = headline ? headlines[rank].paper : "";
      table += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", c.condition,
                           csv_field(c.label), c.runs, c.complete, csv_field(m->key), m->n,
                           number(m->median), number(m->q1), number(m->q3), number(m->ci_low),
                           number(m->ci_high), headline ? 1 : 0, csv_field(paper));
      std::vector<std::string> row{
          m->key, number(m->median), fmt::format("{} - {}", number(m->q1), number(m->q3)),
          fmt::format("{} - {}", number(m->ci_low), number(m->ci_high)), std::to_string(m->n)};
      if (headline) row.insert(row.begin() + 1, paper);
      (headline ? head_rows : rows).push_back(std::move(row));
    }
    html.add_heading(fmt::format("Condition {}: {}", c.condition, c.label));
    const std::string complete = fmt::format("{} of {} runs complete.", c.complete, c.runs);
    if (!head_rows.empty()) {
      html.add_table(
          {"headline key", "paper", "median", "quartiles", "95 % interval of the median", "runs"},
          head_rows, "The headline metrics. " + complete);
    }
    html.add_table({"key", "median", "quartiles", "95 % interval of the median", "runs"}, rows,
                   head_rows.empty() ? complete : "The other keys.");
  }
  folder.write_text("summary.csv", table);
  folder.write_text("report.html", html.html());
}

}  // namespace ontogeny::sweep
