#include "planner/lrtdp.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/domains/corridor.hpp"
#include "planner/domains/taxi.hpp"
#include "planner/domains/taxi_bound.hpp"
#include "planner/episode.hpp"
#include "planner/value_iteration.hpp"

namespace {

using planner::Corridor;
using planner::Lrtdp;
using planner::SplitMix64Source;
using planner::taxi::Taxi;

static_assert(planner::PlannerFor<Lrtdp<Corridor>, Corridor>);
static_assert(planner::HasUpperBound<Corridor>);
static_assert(!planner::HasUpperBound<Taxi>);

Corridor two_cells() {
  Corridor::Config cfg;
  cfg.length = 2;
  cfg.sites = {0, 1};
  return Corridor(cfg);
}

TEST(Lrtdp, SolvesAHandCheckedState) {
  // Carrying, one cell from the goal: V* = 60/7 (see corridor_test); h = 9 is the bound.
  const Corridor c = two_cells();
  SplitMix64Source rng(1);
  Lrtdp<Corridor>::Options o;
  o.epsilon = 1e-9;
  Lrtdp<Corridor> lrtdp(c, o, rng);
  const Corridor::State s{0, c.held(), 1};
  EXPECT_EQ(lrtdp.h(s), 9.0);
  EXPECT_EQ(lrtdp.decide(s), Corridor::kActRight);
  EXPECT_TRUE(lrtdp.solved(s));
  EXPECT_TRUE(lrtdp.last_decision_solved());
  EXPECT_NEAR(lrtdp.value(s), 60.0 / 7.0, 1e-8);
}

TEST(Lrtdp, GreedyTiesGoToTheLowestAction) {
  // With a constant heuristic of 0 both moves of a two-cell corridor score −1 in every
  // state where Grab/Drop are illegal: the first greedy choice is Left (id 0).
  const Corridor c = two_cells();
  SplitMix64Source rng(1);
  Lrtdp<Corridor>::Options o;
  o.heuristic = [](const Corridor::State&) { return 0.0; };
  Lrtdp<Corridor> lrtdp(c, o, rng);
  const auto g = lrtdp.greedy({1, 0, 1});
  EXPECT_EQ(g.action, Corridor::kActLeft);
  EXPECT_EQ(g.q, -1.0);
}

TEST(Lrtdp, LabelledStatesCarryOptimalValues) {
  const Corridor c;
  const auto vi = planner::solve_values(c);
  SplitMix64Source rng(2);
  Lrtdp<Corridor>::Options o;
  o.epsilon = 1e-7;
  o.trials = 100000;
  Lrtdp<Corridor> lrtdp(c, o, rng);
  int solved = 0;
  for (const auto& s : c.start_states()) {
    lrtdp.decide(s);
    ASSERT_TRUE(lrtdp.solved(s));
  }
  for (int i = 0; i < c.num_states(); ++i) {
    const auto s = c.state_at(i);
    if (c.is_terminal(s) || !lrtdp.solved(s)) continue;
    ++solved;
    EXPECT_NEAR(lrtdp.value(s), vi.value(i), 1e-4) << i;  // ε residuals, contraction ≥ 0.1 per step
    EXPECT_TRUE(vi.is_optimal(i, lrtdp.greedy(s).action)) << i;
  }
  EXPECT_GE(solved, 42);
}

TEST(Lrtdp, TrialBudgetAndMemory) {
  const Corridor c;
  SplitMix64Source rng(3);
  Lrtdp<Corridor>::Options o;
  o.trials = 1;
  Lrtdp<Corridor> one(c, o, rng);
  const Corridor::State s{0, 2, 0};  // the item at the far end, wanted at this end
  one.decide(s);
  EXPECT_EQ(one.stats().simulations, 1);
  EXPECT_FALSE(one.last_decision_solved());
  o.trials = 100000;
  Lrtdp<Corridor> forever(c, o, rng);
  forever.decide(s);
  const auto trials = forever.stats().simulations;
  forever.new_episode();
  forever.decide(s);  // already solved: no trial at all
  EXPECT_EQ(forever.stats().simulations, trials);
  o.memory = Lrtdp<Corridor>::Memory::kEpisode;
  Lrtdp<Corridor> episode(c, o, rng);
  episode.decide(s);
  EXPECT_GT(episode.table_size(), 0u);
  episode.new_episode();
  EXPECT_EQ(episode.table_size(), 0u);
  EXPECT_FALSE(episode.solved(s));
  o.memory = Lrtdp<Corridor>::Memory::kDecision;
  Lrtdp<Corridor> decision(c, o, rng);
  decision.decide(s);
  const auto first = decision.stats().simulations;
  decision.decide(s);  // solved again from scratch
  EXPECT_GT(decision.stats().simulations, first);
}

TEST(LrtdpTaxi, TheBoundIsAdmissibleAndTheRootHeuristicAloneIsNot) {
  for (const auto& options : {planner::taxi::TaxiOptions{}, planner::taxi::TaxiOptions::reference2015()}) {
    const Taxi taxi(options);
    const auto vi = planner::solve_values(taxi);
    int below = 0;
    for (int i = 0; i < taxi.num_states(); ++i) {
      const auto s = taxi.state_at(i);
      if (taxi.is_terminal(s)) continue;
      EXPECT_GE(planner::taxi::taxi_upper_bound(taxi, s), vi.value(i) - 1e-9) << Taxi::state_name(s);
      below += taxi.heuristic(taxi.root(), s) < vi.value(i) - 1e-9;
    }
    EXPECT_GT(below, 0);  // e.g. on the destination with the passenger: H = 19, V* = 20
  }
}

TEST(LrtdpTaxi, SolvedDecisionsAreOptimal) {
  const Taxi taxi;
  const auto vi = planner::solve_values(taxi);
  SplitMix64Source starts(4), env(5), own(6);
  Lrtdp<Taxi>::Options o;
  o.heuristic = [&taxi](planner::taxi::TaxiState s) { return planner::taxi::taxi_upper_bound(taxi, s); };
  Lrtdp<Taxi> lrtdp(taxi, o, own);
  int decisions = 0, wrong = 0;
  for (int e = 0; e < 200; ++e) {
    const auto r = planner::run_episode(taxi, lrtdp, taxi.sample_start(starts), env, taxi.max_steps(),
                                        [&](planner::taxi::TaxiState s, planner::Action a, const auto&) {
                                          ++decisions;
                                          EXPECT_TRUE(lrtdp.last_decision_solved());
                                          wrong += !vi.is_optimal(taxi.state_index(s), a);
                                        });
    EXPECT_TRUE(r.reached_terminal);
  }
  EXPECT_GT(decisions, 2000);
  EXPECT_EQ(wrong, 0);
}

}  // namespace
