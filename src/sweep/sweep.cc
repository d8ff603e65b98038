#include "sweep/sweep.h"

#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <thread>

#include "core/config.h"
#include "experiments/registry.h"
#include "experiments/runner.h"
#include "sweep/process.h"

namespace ontogeny::sweep {
namespace {

std::int64_t parse_int(const std::string& text, const std::string& whole) {
  std::size_t used = 0;
  std::int64_t v = 0;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw std::invalid_argument(
        fmt::format("--seeds '{}': '{}' is not a whole number", whole, text));
  }
  return v;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(sep, start);
    out.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return out;
    start = end + 1;
  }
}

// The condition index -> its grid values, odometer order (the last axis fastest).
std::vector<std::vector<std::pair<std::string, std::string>>> conditions(
    const std::vector<GridAxis>& grid) {
  std::vector<std::vector<std::pair<std::string, std::string>>> out{{}};
  for (const GridAxis& axis : grid) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& c : out) {
      for (const std::string& v : axis.values) {
        auto with = c;
        with.emplace_back(axis.key, v);
        next.push_back(std::move(with));
      }
    }
    out = std::move(next);
  }
  return out;
}

}  // namespace

std::vector<std::string> run_arguments(const SweepPlan& plan, const SweepRun& run) {
  std::vector<std::string> args{
      "run",   plan.experiment,    "--quiet", "--seed", std::to_string(run.seed),
      "--out", run.folder.string()};
  for (const std::string& s : plan.sets) args.insert(args.end(), {"--set", s});
  for (const auto& [k, v] : run.values) args.insert(args.end(), {"--set", k + "=" + v});
  return args;
}

std::vector<std::int64_t> parse_seeds(const std::string& text) {
  std::vector<std::int64_t> out;
  std::set<std::int64_t> seen;
  for (const std::string& part : split(text, ',')) {
    const std::size_t dash = part.find('-', 1);
    const std::int64_t lo =
        parse_int(dash == std::string::npos ? part : part.substr(0, dash), text);
    const std::int64_t hi = dash == std::string::npos ? lo : parse_int(part.substr(dash + 1), text);
    if (hi < lo)
      throw std::invalid_argument(fmt::format("--seeds '{}': '{}' runs backwards", text, part));
    if (hi - lo > 100000) throw std::invalid_argument(fmt::format("--seeds '{}': too many", text));
    for (std::int64_t s = lo; s <= hi; ++s) {
      if (!seen.insert(s).second) {
        throw std::invalid_argument(fmt::format("--seeds '{}': seed {} is listed twice", text, s));
      }
      out.push_back(s);
    }
  }
  return out;
}

GridAxis parse_grid(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw std::invalid_argument(fmt::format("--grid '{}': expected key=value1,value2,...", text));
  }
  GridAxis axis{text.substr(0, eq), split(text.substr(eq + 1), ',')};
  for (const std::string& v : axis.values) {
    if (v.empty()) throw std::invalid_argument(fmt::format("--grid '{}': an empty value", text));
  }
  return axis;
}

std::vector<SweepRun> expand(const SweepPlan& plan) {
  std::set<std::string> keys;
  for (const std::string& s : plan.sets) {
    if (s.substr(0, s.find('=')) == "seed")
      throw std::invalid_argument("--set: the seeds are --seeds");
    keys.insert(s.substr(0, s.find('=')));
  }
  for (const GridAxis& a : plan.grid) {
    if (a.key == "seed") throw std::invalid_argument("--grid: the seeds are --seeds");
    if (!keys.insert(a.key).second) {
      throw std::invalid_argument(fmt::format("--grid: key '{}' is set twice", a.key));
    }
  }
  std::vector<SweepRun> out;
  const auto all = conditions(plan.grid);
  for (std::size_t c = 0; c < all.size(); ++c) {
    for (const std::int64_t seed : plan.seeds) {
      SweepRun r;
      r.condition = static_cast<int>(c);
      r.seed = seed;
      r.values = all[c];
      r.name = fmt::format("c{}-seed{}", c, seed);
      r.folder = plan.out / "runs" / r.name;
      out.push_back(std::move(r));
    }
  }
  return out;
}

std::string condition_label(const SweepRun& run) {
  if (run.values.empty()) return "defaults";
  std::string out;
  for (const auto& [k, v] : run.values) out += (out.empty() ? "" : " ") + k + "=" + v;
  return out;
}

void validate_plan(const SweepPlan& plan) {
  const auto experiment = experiments::find_experiment(plan.experiment);
  if (!experiment) {
    throw std::invalid_argument(fmt::format("unknown experiment '{}'; experiments: {}",
                                            plan.experiment, experiments::experiment_names()));
  }
  if (plan.seeds.empty()) throw std::invalid_argument("--seeds: no seeds");
  if (plan.workers < 1) throw std::invalid_argument("--workers must be at least 1");
  std::set<int> checked;
  for (const SweepRun& run : expand(plan)) {
    if (!checked.insert(run.condition).second) continue;
    std::vector<std::string> sets = plan.sets;
    for (const auto& [k, v] : run.values) sets.push_back(k + "=" + v);
    sets.push_back(fmt::format("seed={}", run.seed));
    try {
      const core::Config config =
          core::Config::resolve(experiments::run_schema(*experiment), std::nullopt, sets);
      experiment->validate(config);
    } catch (const core::ConfigError& e) {
      throw std::invalid_argument(
          fmt::format("condition '{}': {}", condition_label(run), e.what()));
    }
  }
}

void record_plan(const SweepPlan& plan) {
  nlohmann::json grid = nlohmann::json::array();
  for (const GridAxis& a : plan.grid) grid.push_back({{"key", a.key}, {"values", a.values}});
  const nlohmann::json record{{"experiment", plan.experiment}, {"grid", grid}, {"sets", plan.sets}};
  const std::filesystem::path file = plan.out / "sweep.json";
  if (std::ifstream in(file); in) {
    nlohmann::json before;
    try {
      before = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
      before = nullptr;
    }
    if (before != record) {
      throw std::invalid_argument(fmt::format(
          "--out '{}' holds a sweep of another experiment, grid or --set (its sweep.json): its "
          "run folders are other conditions; choose another --out",
          plan.out.string()));
    }
    return;
  }
  std::filesystem::create_directories(plan.out);
  std::ofstream(file) << record.dump(2) << "\n";
}

bool run_complete(const SweepRun& run) {
  std::ifstream in(run.folder / "summary.json");
  if (!in) return false;
  try {
    const nlohmann::json s = nlohmann::json::parse(in);
    return s.value("complete", false);
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

SweepOutcome run_local(const SweepPlan& plan, const std::vector<SweepRun>& runs,
                       const std::filesystem::path& program, const std::atomic<bool>& stop) {
  SweepOutcome out;
  std::filesystem::create_directories(plan.out / "logs");
  std::map<pid_t, const SweepRun*> running;
  std::size_t next = 0;
  bool relayed = false;
  while (next < runs.size() || !running.empty()) {
    if (stop && !relayed) {  // tell the runs in flight to stop and write what they measured
      for (const auto& [pid, run] : running) ::kill(pid, SIGINT);
      relayed = true;
      out.stopped = true;
    }
    while (!stop && next < runs.size() && static_cast<int>(running.size()) < plan.workers) {
      const SweepRun& run = runs[next++];
      if (run_complete(run)) {
        ++out.kept;
        continue;
      }
      running[start_process(program, run_arguments(plan, run),
                            plan.out / "logs" / (run.name + ".log"))] = &run;
      ++out.ran;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t done = ::waitpid(-1, &status, WNOHANG);
    if (done <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    const auto it = running.find(done);
    if (it == running.end()) continue;
    if (!run_complete(*it->second)) ++out.failed;
    running.erase(it);
  }
  return out;
}

}  // namespace ontogeny::sweep
