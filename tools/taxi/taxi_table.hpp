// The Taxi table of the MAXQ-OP paper (spec maxq-op.md §5): every planner plays the same
// seeded episodes on the same Taxi, and each row reports its return and its online time.
//
// Streams (sim::Rng, one per purpose, seeded from (seed, id)): the start states are drawn
// once from kStartStream and replayed to every planner; each planner's environment draws
// come from a fresh kEnvironmentStream (the same sequence for every planner, so two
// planners taking the same actions see the same outcomes); each planner draws its own
// coins from kPlannerStream + its kind. Time is measured with the steady clock around
// decide() (and the process CPU clock around each episode): reported, never used.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "planner/domains/taxi.hpp"

namespace pitch {

enum class TaxiPlanner { kMaxqOp, kBestFirst, kUct, kLrtdp, kOptimal };

/// "maxq-op", "best-first", "uct", "lrtdp", "optimal".
std::string taxi_planner_name(TaxiPlanner p);
/// The inverse; throws std::invalid_argument naming the value for anything else.
TaxiPlanner parse_taxi_planner(const std::string& name);
std::vector<TaxiPlanner> all_taxi_planners();

struct TaxiTableConfig {
  std::vector<TaxiPlanner> planners = all_taxi_planners();
  int episodes = 1000;
  std::uint64_t seed = 1;
  planner::taxi::TaxiWalls walls = planner::taxi::TaxiWalls::Standard;  ///< Reference2015 also takes its 1024 cap
  bool persistent = true;          ///< one agent for all episodes (the paper); false: clear() before each
  bool uct_reference = false;      ///< UCT with the release's settings instead of the corrected ones
  double uct_exploration = -1.0;   ///< when ≥ 0, replaces UCT's c (either setting)
  int lrtdp_trials = 1000;         ///< LRTDP trials per decision
};

/// Stream ids of the table (offsets into sim::Rng's stream space, clear of the match's).
inline constexpr std::uint64_t kStartStream = 0x7A01, kEnvironmentStream = 0x7A02, kPlannerStream = 0x7A10;

struct TaxiRow {
  std::string planner;
  int episodes = 0;
  double reward_mean = 0.0, reward_sd = 0.0, reward_ci95 = 0.0;  ///< ci95 = 1.96·sd/√N (population sd)
  double ms_per_decision_mean = 0.0, ms_per_decision_sd = 0.0;
  double ms_per_episode_mean = 0.0, ms_per_episode_sd = 0.0;     ///< wall time of the whole episode
  double cpu_ms_per_episode_mean = 0.0;
  double cpu_ms_per_decision_mean = 0.0;  ///< process CPU time of all episodes / decisions (a loaded machine inflates wall time, not this)
  double first_decision_ms = 0.0;       ///< the run's first decide() (empty cache)
  double episode_first_decision_ms = 0.0;  ///< mean over episodes of their first decide()
  std::int64_t decisions = 0;
  int delivered = 0;
  double evaluations_per_decision = 0.0;  ///< PlannerStats::evaluations (the planner's own unit)
  std::vector<double> returns;            ///< per episode, in episode order
  std::vector<int> steps;                 ///< per episode
};

struct TaxiTable {
  TaxiTableConfig config;
  int max_steps = 0;
  double optimal_value = 0.0;  ///< E[V*(s0)] over the 300 start states, by value iteration
  std::vector<planner::taxi::TaxiState> starts;  ///< the episodes' start states
  std::vector<TaxiRow> rows;
};

/// The start states of the table's episodes (from kStartStream).
std::vector<planner::taxi::TaxiState> taxi_start_states(const planner::taxi::Taxi& taxi, std::uint64_t seed,
                                                        int episodes);

/// Plays every configured planner. Throws std::invalid_argument for a bad config.
TaxiTable run_taxi_table(const TaxiTableConfig& config);
/// The human table.
std::string format_taxi_table(const TaxiTable& table);
/// An array of one object per planner (planner, episodes, reward_mean, reward_ci95,
/// ms_per_decision_mean, ms_per_decision_sd, ms_per_episode_mean, first_decision_ms, ...,
/// and the run's optimal_value, walls, cache and seed in each).
nlohmann::json taxi_table_json(const TaxiTable& table);

}  // namespace pitch
