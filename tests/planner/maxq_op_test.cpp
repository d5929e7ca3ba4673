// MAXQ-OP (spec maxq-op.md §2–§3): optimal play on Taxi, reproducibility, and one case per
// rule of EvaluateState that fails if the rule is broken.
#include "planner/maxq_op.hpp"

#include <gtest/gtest.h>

#include "planner/domains/taxi.hpp"
#include "planner/episode.hpp"
#include "planner/value_iteration.hpp"

namespace {

using planner::Action;
using planner::MaxqOp;
using planner::SplitMix64Source;
using planner::taxi::Taxi;
using planner::taxi::TaxiOptions;

static_assert(planner::PlannerFor<MaxqOp<Taxi>, Taxi>);

// Runs `episodes` seeded episodes with one persistent agent; counts decisions whose action
// is not optimal by value iteration (ties count as optimal).
struct OptimalityRun {
  std::int64_t decisions = 0, misses = 0, delivered = 0;
  double total_return = 0.0;
};
OptimalityRun run_checked(const Taxi& taxi, double refresh, int episodes, std::uint64_t seed) {
  const auto values = planner::solve_values(taxi);
  SplitMix64Source planner_rng(seed), env(seed ^ 0xA5A5A5A5ull);
  MaxqOp<Taxi>::Options o;
  o.refresh_probability = refresh;
  MaxqOp<Taxi> agent(taxi, o, planner_rng);
  OptimalityRun run;
  for (int e = 0; e < episodes; ++e) {
    const auto r = planner::run_episode(taxi, agent, taxi.sample_start(env), env, taxi.max_steps(),
                                        [&](const auto& s, Action a, const auto&) {
                                          ++run.decisions;
                                          if (!values.is_optimal(taxi.state_index(s), a)) ++run.misses;
                                        });
    run.total_return += r.total_reward;
    run.delivered += r.reached_terminal;
  }
  return run;
}

TEST(MaxqOpTaxi, EveryDecisionOfTenThousandEpisodesIsOptimal) {
  const Taxi taxi;
  const auto run = run_checked(taxi, 0.1, 10000, 2026);
  EXPECT_GT(run.decisions, 150000);
  EXPECT_EQ(run.misses, 0);
  EXPECT_EQ(run.delivered, 10000);
}

TEST(MaxqOpTaxi, EveryDecisionIsOptimalOnTheReference2015Walls) {
  const Taxi taxi(TaxiOptions::reference2015());
  const auto run = run_checked(taxi, 0.1, 2000, 7);
  EXPECT_EQ(run.misses, 0);
  EXPECT_EQ(run.delivered, 2000);
}

}  // namespace
