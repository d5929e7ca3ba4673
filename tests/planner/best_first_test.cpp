// The best-first variant: near-optimal play on Taxi at its default limits, and its limits.
#include "planner/best_first.hpp"

#include <gtest/gtest.h>

#include "planner/domains/taxi.hpp"
#include "planner/episode.hpp"
#include "planner/value_iteration.hpp"

namespace {

using planner::Action;
using planner::BestFirst;
using planner::SplitMix64Source;
using planner::taxi::Taxi;

static_assert(planner::PlannerFor<BestFirst<Taxi>, Taxi>);

TEST(BestFirstTaxi, EveryDecisionIsOptimalAtTheDefaultLimits) {
  const Taxi taxi;
  const auto values = planner::solve_values(taxi);
  SplitMix64Source rng(11), env(12);
  BestFirst<Taxi> agent(taxi, {}, rng);
  std::int64_t decisions = 0, misses = 0;
  for (int e = 0; e < 2000; ++e)
    planner::run_episode(taxi, agent, taxi.sample_start(env), env, taxi.max_steps(),
                         [&](const auto& s, Action a, const auto&) {
                           ++decisions;
                           misses += !values.is_optimal(taxi.state_index(s), a);
                         });
  EXPECT_GT(decisions, 20000);
  EXPECT_EQ(misses, 0);
}

}  // namespace
