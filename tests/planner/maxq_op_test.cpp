// MAXQ-OP (spec maxq-op.md §2–§3): optimal play on Taxi, reproducibility, and one case per
// rule of EvaluateState that fails if the rule is broken.
#include "planner/maxq_op.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/domains/taxi.hpp"
#include "planner/episode.hpp"
#include "planner/value_iteration.hpp"
#include "script_domain.hpp"

namespace {

using planner::Action;
using planner::MaxqOp;
using planner::SplitMix64Source;
using planner::TaskRef;
using planner::taxi::Taxi;
using planner::taxi::TaxiOptions;
using planner::testing::CountingSource;
using planner::testing::FixedUniforms;
using planner::testing::ScriptDomain;
using Script = MaxqOp<ScriptDomain>;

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

TEST(MaxqOpTaxi, AFreshAgentDecidesOptimallyFromEveryStartState) {
  const Taxi taxi;
  const auto values = planner::solve_values(taxi);
  for (const auto& s : taxi.start_states()) {
    SplitMix64Source rng(s.code);
    MaxqOp<Taxi> agent(taxi, {}, rng);
    EXPECT_TRUE(values.is_optimal(taxi.state_index(s), agent.decide(s))) << Taxi::state_name(s);
  }
}

// The evaluation counts of spec §3.8: every EvaluateState entry counts. Cold decisions
// average ~314k with the 10 % coin (about half cache hits) and ~19.4k without; warm
// decisions ~24 and ~1.5.
TEST(MaxqOpTaxi, EvaluationCountsMatchTheReference) {
  const Taxi taxi;
  for (double refresh : {0.1, 0.0}) {
    SplitMix64Source env(99);
    double cold = 0.0, hits = 0.0;
    const int n = 40;
    for (int i = 0; i < n; ++i) {
      SplitMix64Source rng(1000 + i);
      MaxqOp<Taxi>::Options o;
      o.refresh_probability = refresh;
      MaxqOp<Taxi> agent(taxi, o, rng);
      agent.decide(taxi.sample_start(env));
      EXPECT_EQ(agent.last_evaluations(), agent.stats().evaluations);
      cold += static_cast<double>(agent.stats().evaluations);
      hits += static_cast<double>(agent.stats().cache_hits);
    }
    cold /= n;
    if (refresh > 0) {
      EXPECT_GT(cold, 280000) << "cold evaluations with the coin";
      EXPECT_LT(cold, 345000) << "cold evaluations with the coin";
      EXPECT_GT(hits / (cold * n), 0.45);
      EXPECT_LT(hits / (cold * n), 0.60);
    } else {
      EXPECT_GT(cold, 18000) << "cold evaluations without the coin";
      EXPECT_LT(cold, 21500) << "cold evaluations without the coin";
    }
    // Warm: one persistent agent over 1000 episodes, decisions 2 .. end.
    SplitMix64Source rng(5), env2(6);
    MaxqOp<Taxi>::Options o;
    o.refresh_probability = refresh;
    MaxqOp<Taxi> agent(taxi, o, rng);
    std::int64_t decisions = 0, after_first = 0;
    for (int e = 0; e < 1000; ++e)
      planner::run_episode(taxi, agent, taxi.sample_start(env2), env2, taxi.max_steps(),
                           [&](const auto&, Action, const auto&) {
                             if (decisions++ == 0) after_first = agent.stats().evaluations;
                           });
    const double warm = static_cast<double>(agent.stats().evaluations - after_first) / static_cast<double>(decisions - 1);
    if (refresh > 0) {
      EXPECT_GT(warm, 15.0);
      EXPECT_LT(warm, 40.0);
    } else {
      EXPECT_GT(warm, 1.0);
      EXPECT_LT(warm, 3.0);
    }
  }
}

struct Trace {
  std::vector<int> actions;
  std::vector<double> rewards;
  std::int64_t evaluations = 0;
};
Trace trace(const Taxi& taxi, std::uint64_t planner_seed, std::uint64_t env_seed, int episodes) {
  SplitMix64Source rng(planner_seed), env(env_seed);
  MaxqOp<Taxi> agent(taxi, {}, rng);
  Trace t;
  for (int e = 0; e < episodes; ++e)
    planner::run_episode(taxi, agent, taxi.sample_start(env), env, taxi.max_steps(),
                         [&](const auto&, Action a, const auto& o) {
                           t.actions.push_back(a);
                           t.rewards.push_back(o.reward);
                         });
  t.evaluations = agent.stats().evaluations;
  return t;
}

TEST(MaxqOpTaxi, SameSeedSameActionsAndRewards) {
  const Taxi taxi;
  const Trace a = trace(taxi, 1, 2, 300), b = trace(taxi, 1, 2, 300);
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_EQ(a.rewards, b.rewards);
  EXPECT_EQ(a.evaluations, b.evaluations);
  // Another planner seed flips other refresh coins: other work, (here) the same play.
  const Trace c = trace(taxi, 3, 2, 300);
  EXPECT_NE(a.evaluations, c.evaluations);
}

TEST(MaxqOpTaxi, TheCoinIsDrawnOnEveryProbeAndNeverWhenOff) {
  const Taxi taxi;
  const auto s = Taxi::make_state(2, 2, 1, 3);
  CountingSource off(1);
  MaxqOp<Taxi>::Options o;
  o.refresh_probability = 0.0;
  MaxqOp<Taxi> deterministic(taxi, o, off);
  deterministic.decide(s);
  EXPECT_EQ(off.draws, 0);
  CountingSource on(1);
  MaxqOp<Taxi> coin(taxi, {}, on);
  coin.decide(s);
  EXPECT_GT(on.draws, coin.stats().cache_hits);  // hits and misses both draw
  EXPECT_LT(on.draws, coin.stats().evaluations);  // leaves, H returns and terminals do not
}

TEST(MaxqOpTaxi, ClearForgetsTheCacheAndTheStats) {
  const Taxi taxi;
  SplitMix64Source rng(1);
  MaxqOp<Taxi>::Options o;
  o.refresh_probability = 0.0;
  MaxqOp<Taxi> agent(taxi, o, rng);
  const auto s = Taxi::make_state(0, 0, 2, 1);
  agent.decide(s);
  const auto cold = agent.stats().evaluations;
  agent.decide(s);
  EXPECT_EQ(agent.last_evaluations(), 1);  // the root's own entry
  agent.clear();
  EXPECT_EQ(agent.stats().evaluations, 0);
  agent.decide(s);
  EXPECT_EQ(agent.stats().evaluations, cold);
}

TEST(MaxqOpTaxi, AnEvaluationBudgetBoundsEveryDecision) {
  const Taxi taxi;
  const auto values = planner::solve_values(taxi);
  SplitMix64Source rng(4), env(5);
  MaxqOp<Taxi>::Options o;
  o.max_evaluations = 2000;
  MaxqOp<Taxi> agent(taxi, o, rng);
  std::int64_t most = 0, decisions = 0, optimal = 0;
  for (int e = 0; e < 50; ++e)
    planner::run_episode(taxi, agent, taxi.sample_start(env), env, taxi.max_steps(),
                         [&](const auto& s, Action a, const auto&) {
                           most = std::max(most, agent.last_evaluations());
                           ++decisions;
                           optimal += values.is_optimal(taxi.state_index(s), a);
                         });
  // Past the budget the nodes already open finish with heuristic completions: a bounded
  // overshoot (a few hundred evaluations on Taxi).
  EXPECT_LE(most, 2000 + 1000);
  EXPECT_GT(most, 2000);
  EXPECT_GT(optimal, decisions * 8 / 10);
  // A budget that never binds changes nothing.
  o.max_evaluations = 1'000'000'000;
  SplitMix64Source r1(9), r2(9);
  MaxqOp<Taxi> bounded(taxi, o, r1), unbounded(taxi, {}, r2);
  const auto s = Taxi::make_state(4, 0, 0, 3);
  EXPECT_EQ(bounded.decide(s), unbounded.decide(s));
  EXPECT_EQ(bounded.stats().evaluations, unbounded.stats().evaluations);
}

TEST(MaxqOp, BadOptionsAreRefused) {
  const Taxi taxi;
  SplitMix64Source rng(1);
  MaxqOp<Taxi>::Options o;
  o.refresh_probability = 1.5;
  EXPECT_THROW((MaxqOp<Taxi>(taxi, o, rng)), std::invalid_argument);
  o = {};
  o.completion_samples = 0;
  EXPECT_THROW((MaxqOp<Taxi>(taxi, o, rng)), std::invalid_argument);
  o = {};
  o.max_evaluations = -1;
  EXPECT_THROW((MaxqOp<Taxi>(taxi, o, rng)), std::invalid_argument);
}

// ---- The rules of EvaluateState, each on the smallest hierarchy where it matters.

Script::Options deterministic() {
  Script::Options o;
  o.refresh_probability = 0.0;
  return o;
}

// Check 1: a primitive returns R(s, a) at once, whatever its predicates say.
TEST(MaxqOpRules, PrimitiveFirst) {
  ScriptDomain d;
  const int p = d.add_primitive(0);
  d.tasks[p].active = [](int) { return false; };
  d.tasks[p].terminal = [](int) { return false; };  // "inapplicable", yet a primitive
  d.reward_of = [](int s, Action) { return 3.0 + s; };
  SplitMix64Source rng(1);
  Script m(d, deterministic(), rng);
  const auto e = m.evaluate({p, 0}, 4);
  EXPECT_EQ(e.value, 7.0);
  EXPECT_EQ(e.action, 0);
  EXPECT_EQ(m.stats().evaluations, 1);
}

// Checks 2 and 3: neither active nor terminal → −∞ (−1e6); terminal → 0 even when not
// active, and before the depth limit.
TEST(MaxqOpRules, InapplicableThenTerminalThenDepth) {
  ScriptDomain d;
  ScriptDomain::Task a;
  a.active = [](int s) { return s != 1 && s != 2; };
  a.terminal = [](int s) { return s == 2; };
  a.heuristic = [](int) { return 7.0; };
  a.depth = 0;
  const int ai = d.add(a);
  SplitMix64Source rng(1);
  Script m(d, deterministic(), rng);
  EXPECT_EQ(m.evaluate({ai, 0}, 1).value, -1e6);   // inapplicable
  EXPECT_EQ(m.evaluate({ai, 0}, 1).action, Script::kNoAction);
  EXPECT_EQ(m.evaluate({ai, 0}, 2).value, 0.0);    // terminal though not active
  EXPECT_EQ(m.evaluate({ai, 0}, 3).value, 7.0);    // D = 0: the heuristic, no expansion
  EXPECT_EQ(m.stats().evaluations, 4);
  EXPECT_EQ(m.cache_size(ai), 0u);  // nothing reached the cache
  Script::Options o = deterministic();
  o.infinity = 50.0;
  Script m50(d, o, rng);
  EXPECT_EQ(m50.evaluate({ai, 0}, 1).value, -50.0);
}

// Checks 4 before 5: at the depth limit the heuristic wins over a valid cache entry.
// Up: child Inc (R = 1), completion s → s + 1, D = 1, H(s) = 100 + s.
TEST(MaxqOpRules, DepthLimitBeforeTheCacheProbe) {
  ScriptDomain d;
  ScriptDomain::Task up;
  up.depth = 1;
  up.heuristic = [](int s) { return 100.0 + s; };
  const int ui = d.add(up);
  const int inc = d.add_primitive(0);
  d.tasks[ui].children = {inc};
  d.reward_of = [](int, Action) { return 1.0; };
  d.completion_of = [](int, int s, int) { return std::vector<planner::Weighted<int>>{{s + 1, 1.0}}; };
  SplitMix64Source rng(1);
  Script m(d, deterministic(), rng);
  EXPECT_EQ(m.evaluate({ui, 0}, 1).value, 1.0 + 102.0);  // Up(1) stored at depth 0
  EXPECT_EQ(m.cache_entry({ui, 0}, 1).depth, 0);
  // Up(0) reaches Up(1) at d = 1 = D: H(1) = 101, not the entry's 103.
  EXPECT_EQ(m.evaluate({ui, 0}, 0).value, 1.0 + 101.0);
}

// Check 6 skips composite children already terminal in s, never primitive ones.
TEST(MaxqOpRules, TerminatedCompositeChildrenAreSkipped) {
  ScriptDomain d;
  ScriptDomain::Task root;
  root.depth = 1;
  root.heuristic = [](int s) { return s == 100 ? 50.0 : 10.0; };
  const int ri = d.add(root);
  ScriptDomain::Task done;  // terminal in 0: worth 0 + H(100) = 50 if it were offered
  done.terminal = [](int s) { return s == 0; };
  const int bi = d.add(done);
  ScriptDomain::Task skill;  // child c (R −1), terminal after it
  skill.terminal = [](int s) { return s == 7; };
  const int ci = d.add(skill);
  const int c = d.add_primitive(2);
  d.tasks[ri].children = {bi, ci};
  d.tasks[ci].children = {c};
  d.reward_of = [](int, Action) { return -1.0; };
  d.completion_of = [=](int parent, int, int child) {
    if (parent == ri) return std::vector<planner::Weighted<int>>{{child == bi ? 100 : 200, 1.0}};
    return std::vector<planner::Weighted<int>>{{7, 1.0}};
  };
  SplitMix64Source rng(1);
  Script m(d, deterministic(), rng);
  const auto e = m.evaluate({ri, 0}, 0);
  EXPECT_EQ(e.action, 2);
  EXPECT_EQ(e.value, -1.0 + 10.0);
}

// Ties go to the first child in the domain's order; a strictly greater later child wins;
// the max starts at −∞, so a child worth −∞ is never chosen.
TEST(MaxqOpRules, StrictGreaterTieBreaking) {
  auto make = [](std::vector<double> rewards) {
    ScriptDomain d;
    ScriptDomain::Task root;
    root.depth = 1;
    const int ri = d.add(root);
    for (int a = 0; a < static_cast<int>(rewards.size()); ++a) {
      const int p = d.add_primitive(a);
      d.tasks[ri].children.push_back(p);
    }
    d.actions = static_cast<int>(rewards.size());
    d.reward_of = [rewards](int, Action a) { return rewards[a]; };
    d.completion_of = [](int, int, int) { return std::vector<planner::Weighted<int>>{{1, 1.0}}; };
    return d;
  };
  SplitMix64Source rng(1);
  {
    const auto d = make({-2.0, -2.0, -2.0});
    Script m(d, deterministic(), rng);
    EXPECT_EQ(m.decide(0), 0);
  }
  {
    const auto d = make({-2.0, -2.0 + 1e-12, -2.0 + 1e-12});
    Script m(d, deterministic(), rng);
    EXPECT_EQ(m.decide(0), 1);
  }
  {
    const auto d = make({-1e6, -1e6});  // nothing beats the starting −∞: no action
    Script m(d, deterministic(), rng);
    EXPECT_THROW(m.decide(0), std::logic_error);
  }
}

// The depth array: one counter per task, raised only around the task's own completions.
// Root (D 2): child Up, completion s → s + 10, H = 1000 + s. Up (D 3): child Inc (R 1),
// completion s → s + 1, H = 100 + s.
//   V(Root,0) = V(Up,0) + V(Root,10 | d[Root]=1) = (3 + H_Up(3)) + (3 + H_Up(13)) + H_Root(20)
//             = 106 + 116 + 1020 = 1242
// A shared counter, or a child using up its parent's budget, gives another value.
ScriptDomain ladder() {
  ScriptDomain d;
  ScriptDomain::Task root, up;
  root.depth = 2;
  root.heuristic = [](int s) { return 1000.0 + s; };
  up.depth = 3;
  up.heuristic = [](int s) { return 100.0 + s; };
  const int ri = d.add(root);
  const int ui = d.add(up);
  const int inc = d.add_primitive(0);
  d.tasks[ri].children = {ui};
  d.tasks[ui].children = {inc};
  d.reward_of = [](int, Action) { return 1.0; };
  d.completion_of = [=](int parent, int s, int) {
    return std::vector<planner::Weighted<int>>{{parent == ri ? s + 10 : s + 1, 1.0}};
  };
  return d;
}

TEST(MaxqOpRules, DepthArrayIsPerTask) {
  const ScriptDomain d = ladder();
  SplitMix64Source rng(1);
  Script m(d, deterministic(), rng);
  const auto e = m.evaluate(d.root(), 0);
  EXPECT_EQ(e.value, 1242.0);
  EXPECT_EQ(e.action, 0);
  // Root 0, Up 0..3 with three Incs, Root 10, Up 10..13 with three Incs, Root 20 (H).
  EXPECT_EQ(m.stats().evaluations, 17);
  EXPECT_EQ(m.stats().cache_hits, 0);
  // The array is restored: the next search starts at d = 0 again and hits the root entry.
  EXPECT_EQ(m.evaluate(d.root(), 0).value, 1242.0);
  EXPECT_EQ(m.last_evaluations(), 1);
  m.clear();
  EXPECT_EQ(m.evaluate(d.root(), 0).value, 1242.0);
  EXPECT_EQ(m.stats().evaluations, 17);
}

// Reuse only an entry computed with at least the remaining budget (stored depth ≤ d[i]);
// replace only with a result computed with at least as much (d[i] ≤ stored depth).
TEST(MaxqOpRules, CacheReuseAndReplaceByDepth) {
  const ScriptDomain d = ladder();
  const TaskRef up{1, 0};
  SplitMix64Source rng(1);
  Script m(d, deterministic(), rng);
  EXPECT_EQ(m.evaluate(up, 0).value, 3.0 + 103.0);
  EXPECT_EQ(m.cache_entry(up, 1).depth, 1);
  EXPECT_EQ(m.cache_entry(up, 2).depth, 2);
  EXPECT_EQ(m.cache_entry(up, 2).value, 1.0 + 103.0);
  // Up(2) at d = 0: the entry (depth 2) had less budget, so recompute: 3 + H(5).
  EXPECT_EQ(m.evaluate(up, 2).value, 3.0 + 105.0);
  EXPECT_EQ(m.cache_entry(up, 2).depth, 0);
  EXPECT_EQ(m.cache_entry(up, 2).value, 108.0);
  // Up(0) again, every probe recomputing (refresh 1): the depth-2 result of Up(2) must
  // not replace the depth-0 entry; Up(1) at its own depth 1 replaces itself.
  Script::Options always = deterministic();
  always.refresh_probability = 1.0;
  Script r(d, always, rng);
  r.evaluate(up, 2);  // Up(2) @0 = 108
  EXPECT_EQ(r.evaluate(up, 0).value, 106.0);
  EXPECT_EQ(r.stats().cache_hits, 0);
  EXPECT_EQ(r.cache_entry(up, 2).depth, 0);
  EXPECT_EQ(r.cache_entry(up, 2).value, 108.0);
  EXPECT_EQ(r.cache_entry(up, 1).depth, 1);
  EXPECT_EQ(r.cache_entry(up, 1).value, 105.0);
  // A valid entry is reused: one evaluation, one hit.
  const auto before = m.stats();
  EXPECT_EQ(m.evaluate(up, 0).value, 106.0);
  EXPECT_EQ(m.stats().evaluations - before.evaluations, 1);
  EXPECT_EQ(m.stats().cache_hits - before.cache_hits, 1);
}

// The refresh coin: reuse when u < 1 − refresh_probability, drawn on every probe.
TEST(MaxqOpRules, RefreshCoin) {
  const ScriptDomain d = ladder();
  const TaskRef up{1, 0};
  FixedUniforms u;
  Script m(d, {}, u);  // refresh 0.1
  u.values = {0.5, 0.5, 0.5};  // cold: three probes (Up 0, 1, 2), all misses
  m.evaluate(up, 0);
  EXPECT_EQ(u.next_index, 3u);
  EXPECT_EQ(m.stats().cache_hits, 0);
  // u = 0.9 is not below 0.9: recompute Up(0); then u just below 0.9 reuses Up(1).
  u.values.push_back(0.9);
  u.values.push_back(std::nextafter(0.9, 0.0));
  const auto before = m.stats().evaluations;
  EXPECT_EQ(m.evaluate(up, 0).value, 106.0);
  EXPECT_EQ(m.stats().evaluations - before, 3);  // Up(0), Inc, Up(1) hit
  EXPECT_EQ(m.stats().cache_hits, 1);
  EXPECT_EQ(u.next_index, 5u);
  // A miss draws too: Up(20) is new.
  u.values.push_back(0.1);
  u.values.push_back(0.1);
  u.values.push_back(0.1);
  m.evaluate(up, 20);
  EXPECT_EQ(u.next_index, 8u);
}

}  // namespace
