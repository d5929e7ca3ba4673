#include "tools/taxi/taxi_table.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <stdexcept>

#include <fmt/format.h>

#include "planner/best_first.hpp"
#include "planner/domains/taxi_bound.hpp"
#include "planner/lrtdp.hpp"
#include "planner/maxq_op.hpp"
#include "planner/uct.hpp"
#include "planner/value_iteration.hpp"
#include "sim/rng.hpp"

namespace pitch {

namespace {

using planner::taxi::Taxi;
using planner::taxi::TaxiState;

/// A sim::Rng stream seen through the planner's RandomSource interface.
class RngSource final : public planner::RandomSource {
 public:
  RngSource(std::uint64_t seed, std::uint64_t stream) : rng_(seed, stream) {}
  std::uint64_t next() override { return rng_.next(); }

 private:
  sim::Rng rng_;
};

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}
/// Population standard deviation (the reference's convention, spec §5.1).
double sd_of(const std::vector<double>& v, double mean) {
  double s = 0.0;
  for (double x : v) s += (x - mean) * (x - mean);
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

double cpu_ms() { return 1000.0 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

/// Plays the table's episodes with one planner (cleared before each episode unless the
/// protocol is persistent) and summarises them.
template <class P>
TaxiRow play(const Taxi& taxi, P& agent, const TaxiTable& table, TaxiPlanner kind) {
  using clock = std::chrono::steady_clock;
  RngSource env(table.config.seed, kEnvironmentStream);
  TaxiRow row;
  row.planner = taxi_planner_name(kind);
  row.episodes = static_cast<int>(table.starts.size());
  std::vector<double> decision_ms, episode_ms, first_ms;
  double cpu_total = 0.0;
  std::int64_t evaluations = 0;
  for (const TaxiState start : table.starts) {
    if (!table.config.persistent) {
      evaluations += agent.stats().evaluations;
      agent.clear();
    }
    const double cpu0 = cpu_ms();
    const auto e0 = clock::now();
    agent.new_episode();
    TaxiState s = start;
    double ret = 0.0;
    int steps = 0;
    while (!taxi.is_terminal(s) && steps < table.max_steps) {
      const auto t0 = clock::now();
      const planner::Action a = agent.decide(s);
      const double ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
      if (steps == 0) first_ms.push_back(ms);
      decision_ms.push_back(ms);
      const auto o = taxi.sample(s, a, env);
      ret += o.reward;
      s = o.next;
      ++steps;
    }
    episode_ms.push_back(std::chrono::duration<double, std::milli>(clock::now() - e0).count());
    cpu_total += cpu_ms() - cpu0;
    row.returns.push_back(ret);
    row.steps.push_back(steps);
    row.delivered += taxi.is_terminal(s) ? 1 : 0;
  }
  evaluations += agent.stats().evaluations;
  const double n = static_cast<double>(row.returns.size());
  row.reward_mean = mean_of(row.returns);
  row.reward_sd = sd_of(row.returns, row.reward_mean);
  row.reward_ci95 = 1.96 * row.reward_sd / std::sqrt(n);
  row.decisions = static_cast<std::int64_t>(decision_ms.size());
  row.ms_per_decision_mean = mean_of(decision_ms);
  row.ms_per_decision_sd = sd_of(decision_ms, row.ms_per_decision_mean);
  row.ms_per_episode_mean = mean_of(episode_ms);
  row.ms_per_episode_sd = sd_of(episode_ms, row.ms_per_episode_mean);
  row.cpu_ms_per_episode_mean = cpu_total / n;
  row.cpu_ms_per_decision_mean = row.decisions > 0 ? cpu_total / static_cast<double>(row.decisions) : 0.0;
  row.first_decision_ms = first_ms.empty() ? 0.0 : first_ms.front();
  row.episode_first_decision_ms = mean_of(first_ms);
  row.evaluations_per_decision = row.decisions > 0 ? static_cast<double>(evaluations) / row.decisions : 0.0;
  return row;
}

TaxiRow run_planner(const Taxi& taxi, const TaxiTable& table, TaxiPlanner kind) {
  RngSource own(table.config.seed, kPlannerStream + static_cast<std::uint64_t>(kind));
  switch (kind) {
    case TaxiPlanner::kMaxqOp: {
      planner::MaxqOp<Taxi> p(taxi, {}, own);
      return play(taxi, p, table, kind);
    }
    case TaxiPlanner::kBestFirst: {
      planner::BestFirst<Taxi> p(taxi, {}, own);
      return play(taxi, p, table, kind);
    }
    case TaxiPlanner::kUct: {
      planner::UctOptions o =
          table.config.uct_reference ? planner::UctOptions::reference() : planner::UctOptions::corrected();
      if (table.config.uct_exploration >= 0.0) o.exploration = table.config.uct_exploration;
      planner::Uct<Taxi> p(taxi, o, own);
      return play(taxi, p, table, kind);
    }
    case TaxiPlanner::kLrtdp: {
      planner::Lrtdp<Taxi>::Options o;
      o.trials = table.config.lrtdp_trials;
      o.heuristic = [&taxi](TaxiState s) { return planner::taxi::taxi_upper_bound(taxi, s); };
      planner::Lrtdp<Taxi> p(taxi, o, own);
      return play(taxi, p, table, kind);
    }
    case TaxiPlanner::kOptimal: {
      // Value iteration runs offline here, before the clock starts.
      planner::OptimalPolicy<Taxi> p(taxi, {}, own);
      return play(taxi, p, table, kind);
    }
  }
  throw std::logic_error("taxi table: unknown planner");
}

}  // namespace

std::string taxi_planner_name(TaxiPlanner p) {
  switch (p) {
    case TaxiPlanner::kMaxqOp: return "maxq-op";
    case TaxiPlanner::kBestFirst: return "best-first";
    case TaxiPlanner::kUct: return "uct";
    case TaxiPlanner::kLrtdp: return "lrtdp";
    case TaxiPlanner::kOptimal: return "optimal";
  }
  return "?";
}

TaxiPlanner parse_taxi_planner(const std::string& name) {
  for (TaxiPlanner p : all_taxi_planners())
    if (taxi_planner_name(p) == name) return p;
  throw std::invalid_argument("unknown planner '" + name + "' (maxq-op, best-first, uct, lrtdp, optimal, all)");
}

std::vector<TaxiPlanner> all_taxi_planners() {
  return {TaxiPlanner::kMaxqOp, TaxiPlanner::kBestFirst, TaxiPlanner::kLrtdp, TaxiPlanner::kUct,
          TaxiPlanner::kOptimal};
}

std::vector<TaxiState> taxi_start_states(const Taxi& taxi, std::uint64_t seed, int episodes) {
  RngSource starts(seed, kStartStream);
  std::vector<TaxiState> out;
  out.reserve(static_cast<std::size_t>(episodes));
  for (int e = 0; e < episodes; ++e) out.push_back(taxi.sample_start(starts));
  return out;
}

TaxiTable run_taxi_table(const TaxiTableConfig& config) {
  if (config.episodes < 1) throw std::invalid_argument("taxi table: episodes must be at least 1");
  if (config.planners.empty()) throw std::invalid_argument("taxi table: no planner selected");
  if (config.lrtdp_trials < 1) throw std::invalid_argument("taxi table: lrtdp trials must be at least 1");
  const planner::taxi::TaxiOptions options = config.walls == planner::taxi::TaxiWalls::Reference2015
                                                 ? planner::taxi::TaxiOptions::reference2015()
                                                 : planner::taxi::TaxiOptions{};
  const Taxi taxi(options);
  TaxiTable table;
  table.config = config;
  table.max_steps = taxi.max_steps();
  const auto values = planner::solve_values(taxi);
  const auto all_starts = taxi.start_states();
  for (const TaxiState s : all_starts) table.optimal_value += values.value(taxi.state_index(s));
  table.optimal_value /= static_cast<double>(all_starts.size());
  table.starts = taxi_start_states(taxi, config.seed, config.episodes);
  for (TaxiPlanner p : config.planners) table.rows.push_back(run_planner(taxi, table, p));
  return table;
}

std::string format_taxi_table(const TaxiTable& t) {
  const bool standard = t.config.walls == planner::taxi::TaxiWalls::Standard;
  std::string out = fmt::format(
      "Taxi, {} walls (cap {} steps), {} episodes, seed {}, cache {}\n"
      "reward: mean ± 95% CI (1.96·SE, SE = population sd/√N); time: steady clock around decide(), ms\n",
      standard ? "standard" : "reference2015", t.max_steps, t.config.episodes, t.config.seed,
      t.config.persistent ? "persistent (one agent for every episode)" : "per-episode (clear() before each)");
  out += fmt::format("{:<11} {:>17} {:>19} {:>11} {:>11} {:>11} {:>10} {:>10} {:>9} {:>10}\n", "planner",
                     "reward", "ms/decision ± sd", "cpu ms/dec", "ms/episode", "cpu ms/ep", "first ms", "decisions",
                     "delivered", "evals/dec");
  for (const TaxiRow& r : t.rows)
    out += fmt::format("{:<11} {:>8.3f} ± {:<6.3f} {:>9.4f} ± {:<7.4f} {:>11.4f} {:>11.4f} {:>11.4f} {:>10.3f} {:>10} {:>9} {:>10.1f}\n",
                       r.planner + (r.planner == "uct" ? (t.config.uct_reference ? "(ref)" : "") : ""),
                       r.reward_mean, r.reward_ci95, r.ms_per_decision_mean, r.ms_per_decision_sd,
                       r.cpu_ms_per_decision_mean, r.ms_per_episode_mean, r.cpu_ms_per_episode_mean, r.first_decision_ms, r.decisions,
                       fmt::format("{}/{}", r.delivered, r.episodes), r.evaluations_per_decision);
  out += fmt::format("{:<11} {:>8.4f}   E[V*(s0)] over the 300 start states, by value iteration\n", "upper bound",
                     t.optimal_value);
  return out;
}

nlohmann::json taxi_table_json(const TaxiTable& t) {
  nlohmann::json rows = nlohmann::json::array();
  const std::string walls = t.config.walls == planner::taxi::TaxiWalls::Standard ? "standard" : "reference2015";
  for (const TaxiRow& r : t.rows) {
    rows.push_back({{"planner", r.planner},
                    {"episodes", r.episodes},
                    {"reward_mean", r.reward_mean},
                    {"reward_sd", r.reward_sd},
                    {"reward_ci95", r.reward_ci95},
                    {"ms_per_decision_mean", r.ms_per_decision_mean},
                    {"ms_per_decision_sd", r.ms_per_decision_sd},
                    {"ms_per_episode_mean", r.ms_per_episode_mean},
                    {"ms_per_episode_sd", r.ms_per_episode_sd},
                    {"cpu_ms_per_episode_mean", r.cpu_ms_per_episode_mean},
                    {"cpu_ms_per_decision_mean", r.cpu_ms_per_decision_mean},
                    {"first_decision_ms", r.first_decision_ms},
                    {"episode_first_decision_ms", r.episode_first_decision_ms},
                    {"decisions", r.decisions},
                    {"delivered", r.delivered},
                    {"evaluations_per_decision", r.evaluations_per_decision},
                    {"optimal_value", t.optimal_value},
                    {"walls", walls},
                    {"max_steps", t.max_steps},
                    {"cache", t.config.persistent ? "persistent" : "per-episode"},
                    {"seed", t.config.seed}});
    if (r.planner == "uct") {
      rows.back()["uct_settings"] = t.config.uct_reference ? "reference" : "corrected";
      if (t.config.uct_exploration >= 0.0) rows.back()["uct_exploration"] = t.config.uct_exploration;
    }
  }
  return rows;
}

}  // namespace pitch
