#include "sweep/sweep_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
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

// The numeric keys of a complete run's summary (wall-clock keys included: they are measured
// too), or nothing for an incomplete run.
std::optional<std::map<std::string, double>> numbers(const SweepRun& run) {
  std::ifstream in(run.folder / "summary.json");
  if (!in) return std::nullopt;
  nlohmann::json s;
  try {
    s = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
  if (!s.value("complete", false)) return std::nullopt;
  std::map<std::string, double> out;
  for (const auto& [k, v] : s.items()) {
    if (v.is_number() && k != "seed") out[k] = v.get<double>();
  }
  return out;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(double v) { return fmt::format("{:.6g}", v); }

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

using RunNumbers = std::vector<std::optional<std::map<std::string, double>>>;

RunNumbers read_numbers(const std::vector<SweepRun>& runs) {
  RunNumbers out;
  for (const SweepRun& run : runs) out.push_back(numbers(run));
  return out;
}

// The summaries of `runs`, whose numbers (read_numbers) are `per_run`.
std::vector<ConditionSummary> summarise(const std::vector<SweepRun>& runs,
                                        const RunNumbers& per_run) {
  std::map<int, ConditionSummary> by;
  std::map<int, std::map<std::string, std::vector<double>>> values;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SweepRun& run = runs[i];
    ConditionSummary& c = by[run.condition];
    c.condition = run.condition;
    c.label = condition_label(run);
    ++c.runs;
    const auto& n = per_run[i];
    if (!n) continue;
    ++c.complete;
    for (const auto& [k, v] : *n) values[run.condition][k].push_back(v);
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

std::vector<ConditionSummary> summarise(const std::vector<SweepRun>& runs) {
  return summarise(runs, read_numbers(runs));
}

void write_sweep_outputs(const SweepPlan& plan, const std::vector<SweepRun>& runs) {
  const core::RunFolder folder = core::RunFolder::open(plan.out);
  // sweep.csv: the union of the runs' numeric keys, sorted.
  const RunNumbers per_run = read_numbers(runs);  // each summary.json read once
  std::set<std::string> keys;
  for (const auto& n : per_run) {
    if (n) {
      for (const auto& [k, v] : *n) keys.insert(k);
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
      if (per_run[i] && per_run[i]->count(k)) csv += number(per_run[i]->at(k));
    }
    csv += "\n";
  }
  folder.write_text("sweep.csv", csv);

  const std::vector<ConditionSummary> summary = summarise(runs, per_run);
  // The experiment's headline keys first, in their order, each with the paper's value.
  const std::vector<experiments::Headline> headlines = experiments::headlines(plan.experiment);
  auto headline_rank = [&](const std::string& key) {
    const auto it = std::find_if(headlines.begin(), headlines.end(),
                                 [&](const experiments::Headline& h) { return h.key == key; });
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
