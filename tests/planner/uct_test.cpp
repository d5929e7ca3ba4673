#include "planner/uct.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "planner/domains/taxi.hpp"
#include "planner/episode.hpp"

namespace {

using planner::Action;
using planner::Outcome;
using planner::SplitMix64Source;
using planner::Uct;
using planner::UctOptions;

/// States 0 .. n: action 0 moves s → s+1 with reward rewards[s]; n is terminal. With two
/// actions, action 1 ends the episode at once with reward `quit`. With `loop`, the chain
/// never ends: every action stays in state 0 with reward −1.
struct Chain {
  using State = int;
  std::vector<double> rewards;
  int actions = 1;
  double quit = 0.0;
  bool loop = false;
  int n() const { return static_cast<int>(rewards.size()); }
  int num_actions() const { return actions; }
  bool is_terminal(int s) const { return !loop && s >= n(); }
  double reward(int s, Action a) const { return loop ? -1.0 : (a == 1 ? quit : rewards[static_cast<std::size_t>(s)]); }
  void successors(int s, Action a, std::vector<Outcome<int>>& out) const { out.push_back(sample_det(s, a)); }
  Outcome<int> sample(int s, Action a, planner::RandomSource&) const { return sample_det(s, a); }
  Outcome<int> sample_det(int s, Action a) const {
    if (loop) return {0, 1.0, -1.0};
    return {a == 1 ? n() : s + 1, 1.0, reward(s, a)};
  }
  std::uint64_t state_key(int s) const { return static_cast<std::uint64_t>(s); }
};
static_assert(planner::FlatDomain<Chain>);
static_assert(planner::PlannerFor<Uct<Chain>, Chain>);

UctOptions with_simulations(UctOptions o, int n) {
  o.simulations = n;
  return o;
}

TEST(Uct, ReferenceSettingsAreTheSpecs) {
  const UctOptions o = UctOptions::reference();
  EXPECT_EQ(o.simulations, 1024);
  EXPECT_EQ(o.gamma, 0.95);
  EXPECT_EQ(o.depth_limit, 20);
  EXPECT_EQ(o.exploration, 10.0);
  EXPECT_EQ(o.unvisited_bonus, 1e6);
  EXPECT_EQ(o.tables, UctOptions::Tables::kForever);
  EXPECT_TRUE(o.reset_root_count);
  EXPECT_FALSE(o.discounted_rollout);
  EXPECT_FALSE(o.key_by_depth);
  const UctOptions c = UctOptions::corrected();  // differs only in c
  EXPECT_EQ(c.exploration, 100.0);
  EXPECT_FALSE(c.discounted_rollout);
  EXPECT_TRUE(c.reset_root_count);
  EXPECT_FALSE(c.key_by_depth);
  EXPECT_EQ(c.simulations, 1024);
  EXPECT_EQ(c.gamma, 0.95);
  EXPECT_EQ(c.depth_limit, 20);
  EXPECT_EQ(c.tables, UctOptions::Tables::kForever);
}

TEST(Uct, BackupIsRewardPlusDiscountedChildValue) {
  // s0 --(−1)--> s1 --(+10)--> end. Simulation 1: s1 is new, its rollout returns 10, so
  // Q(s0) = −1 + 0.95·10 = 8.5. Simulation 2 expands s1: Q(s1) = 10, Q(s0) stays 8.5.
  const Chain chain{{-1.0, 10.0}};
  SplitMix64Source rng(1);
  Uct<Chain> uct(chain, with_simulations(UctOptions::reference(), 1), rng);
  EXPECT_EQ(uct.decide(0), 0);
  EXPECT_DOUBLE_EQ(uct.q(0, 0), -1.0 + 0.95 * 10.0);
  EXPECT_EQ(uct.visits(0, 0), 1);
  EXPECT_EQ(uct.state_visits(0), 2);  // reset to 1, then one simulation
  EXPECT_EQ(uct.visits(1, 0), 0);     // s1 was added by the rollout, not yet expanded
  uct.decide(0);
  EXPECT_DOUBLE_EQ(uct.q(1, 0), 10.0);
  EXPECT_DOUBLE_EQ(uct.q(0, 0), 8.5);
  EXPECT_EQ(uct.visits(0, 0), 2);
}

TEST(Uct, TheReferenceRolloutIgnoresTheDiscount) {
  // s0 −1 → s1 −1 → s2 +10 → end; one simulation: s1's rollout is −1 then +10.
  const Chain chain{{-1.0, -1.0, 10.0}};
  SplitMix64Source rng(1);
  Uct<Chain> ref(chain, with_simulations(UctOptions::reference(), 1), rng);
  ref.decide(0);
  EXPECT_DOUBLE_EQ(ref.q(0, 0), -1.0 + 0.95 * (-1.0 + 10.0));  // 7.55: the undiscounted sum
  UctOptions o = with_simulations(UctOptions::reference(), 1);
  o.discounted_rollout = true;
  Uct<Chain> consistent(chain, o, rng);
  consistent.decide(0);
  EXPECT_DOUBLE_EQ(consistent.q(0, 0), -1.0 + 0.95 * (-1.0 + 0.95 * 10.0));  // 7.075
}

TEST(Uct, RolloutRunsToTheDepthLimit) {
  Chain loop{{0.0}};
  loop.loop = true;
  SplitMix64Source rng(1);
  Uct<Chain> ref(loop, UctOptions::reference(), rng);
  EXPECT_EQ(ref.rollout(0, 0), -21.0);  // depths 0 .. 20
  EXPECT_EQ(ref.rollout(0, 15), -6.0);
  EXPECT_EQ(ref.rollout(0, 21), 0.0);
  UctOptions o;
  o.discounted_rollout = true;
  Uct<Chain> disc(loop, o, rng);
  EXPECT_NEAR(disc.rollout(0, 0), -(1.0 - std::pow(0.95, 21)) / 0.05, 1e-12);
  o.rollout_steps = 3;
  Uct<Chain> short_rollout(loop, o, rng);
  EXPECT_NEAR(short_rollout.rollout(0, 0), -(1.0 + 0.95 + 0.95 * 0.95), 1e-12);
}

TEST(Uct, UnvisitedActionsComeFirstThenUcb) {
  // Two arms: action 0 → +1 and ends, action 1 → 0 and ends.
  const Chain bandit{{1.0}, 2, 0.0};
  SplitMix64Source rng(5);
  Uct<Chain> uct(bandit, with_simulations(UctOptions::reference(), 2), rng);
  EXPECT_EQ(uct.decide(0), 0);
  EXPECT_EQ(uct.visits(0, 0), 1);  // the 1e6 bonus: each arm once
  EXPECT_EQ(uct.visits(0, 1), 1);
  EXPECT_EQ(uct.q(0, 0), 1.0);
  EXPECT_EQ(uct.q(0, 1), 0.0);
  // Third simulation: N = 3, UCB(0) = 1 + 10·sqrt(2 ln 3) beats UCB(1) = 0 + 10·sqrt(2 ln 3).
  Uct<Chain> one(bandit, with_simulations(UctOptions::reference(), 3), rng);
  one.decide(0);
  EXPECT_EQ(one.visits(0, 0), 2);
  EXPECT_EQ(one.visits(0, 1), 1);
  // Fourth: UCB(0) = 1 + 10·sqrt(2 ln 4 / 2) = 12.8 < UCB(1) = 10·sqrt(2 ln 4) = 16.7 (c ≫ the gap).
  Uct<Chain> four(bandit, with_simulations(UctOptions::reference(), 4), rng);
  four.decide(0);
  EXPECT_EQ(four.visits(0, 1), 2);
}

TEST(Uct, RootCountIsResetEachDecisionWhileQAndCountsStay) {
  const Chain chain{{-1.0, 10.0}};
  SplitMix64Source rng(1);
  Uct<Chain> uct(chain, with_simulations(UctOptions::reference(), 10), rng);
  uct.decide(0);
  uct.decide(0);
  EXPECT_EQ(uct.state_visits(0), 11);
  EXPECT_EQ(uct.visits(0, 0), 20);
  UctOptions o = with_simulations(UctOptions::reference(), 10);
  o.reset_root_count = false;
  Uct<Chain> keep(chain, o, rng);
  keep.decide(0);
  keep.decide(0);
  EXPECT_EQ(keep.state_visits(0), 21);
}

TEST(Uct, TableLifetimes) {
  const Chain chain{{-1.0, -1.0, -1.0, 10.0}};
  SplitMix64Source rng(1);
  UctOptions o = with_simulations(UctOptions::reference(), 8);
  Uct<Chain> forever(chain, o, rng);
  forever.decide(0);
  const std::size_t n = forever.table_size();
  EXPECT_EQ(n, 4u);  // s0 .. s3, one new node per simulation; the terminal s4 is never stored
  forever.new_episode();
  EXPECT_EQ(forever.table_size(), n);
  o.tables = UctOptions::Tables::kEpisode;
  Uct<Chain> episode(chain, o, rng);
  episode.decide(0);
  episode.decide(1);
  EXPECT_GT(episode.table_size(), 0u);
  episode.new_episode();
  EXPECT_EQ(episode.table_size(), 0u);
  o.tables = UctOptions::Tables::kDecision;
  Uct<Chain> decision(chain, o, rng);
  decision.decide(0);
  decision.decide(2);
  EXPECT_EQ(decision.visits(0, 0), -1);  // s0 is gone: only the last decision's tree is left
  EXPECT_GE(decision.visits(2, 0), 1);
  decision.clear();
  EXPECT_EQ(decision.table_size(), 0u);
  EXPECT_EQ(decision.stats().decisions, 0);
}

TEST(Uct, KeyByDepthSeparatesTheSameStateAtDifferentDepths) {
  Chain loop{{0.0}};
  loop.loop = true;
  SplitMix64Source rng(1);
  UctOptions o = with_simulations(UctOptions::reference(), 5);
  Uct<Chain> flat(loop, o, rng);
  flat.decide(0);
  EXPECT_EQ(flat.table_size(), 1u);  // a transposition table: one state, one node
  o.key_by_depth = true;
  Uct<Chain> deep(loop, o, rng);
  deep.decide(0);
  EXPECT_EQ(deep.table_size(), 6u);  // the root, then one new depth per simulation
  EXPECT_EQ(deep.state_visits(0, 3), 3);
}

TEST(Uct, TiesAreBrokenFromThePlannersStream) {
  const Chain bandit{{0.0}, 2, 0.0};  // both arms worth 0
  int chose[2] = {0, 0};
  for (std::uint64_t seed = 0; seed < 64; ++seed) {
    SplitMix64Source rng(seed);
    Uct<Chain> uct(bandit, with_simulations(UctOptions::reference(), 2), rng);
    ++chose[uct.decide(0)];
  }
  EXPECT_GT(chose[0], 16);
  EXPECT_GT(chose[1], 16);
}

TEST(UctTaxi, TheReferenceNeverDelivers) {
  // spec §6.1 [measured]: 0/20 under the 128-step cap. Three seeded episodes here.
  using planner::taxi::Taxi;
  const Taxi taxi;
  SplitMix64Source starts(1), env(2), own(3);
  Uct<Taxi> uct(taxi, UctOptions::reference(), own);
  for (int e = 0; e < 3; ++e) {
    const auto r = planner::run_episode(taxi, uct, taxi.sample_start(starts), env, taxi.max_steps());
    EXPECT_FALSE(r.reached_terminal);
    EXPECT_LE(r.total_reward, -128.0);
  }
}

}  // namespace
