// The best-first variant: near-optimal play on Taxi at its default limits, and its limits.
#include "planner/best_first.hpp"

#include <gtest/gtest.h>

#include "planner/domains/taxi.hpp"
#include "planner/episode.hpp"
#include "planner/value_iteration.hpp"
#include "script_domain.hpp"

namespace {

using planner::Action;
using planner::BestFirst;
using planner::SplitMix64Source;
using planner::TaskRef;
using planner::taxi::Taxi;
using planner::testing::ScriptDomain;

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

TEST(BestFirstTaxi, OptimalOnTheReference2015Walls) {
  const Taxi taxi(planner::taxi::TaxiOptions::reference2015());
  const auto values = planner::solve_values(taxi);
  SplitMix64Source rng(21), env(22);
  BestFirst<Taxi> agent(taxi, {}, rng);
  std::int64_t misses = 0, delivered = 0;
  for (int e = 0; e < 500; ++e)
    delivered += planner::run_episode(taxi, agent, taxi.sample_start(env), env, taxi.max_steps(),
                                      [&](const auto& s, Action a, const auto&) {
                                        misses += !values.is_optimal(taxi.state_index(s), a);
                                      })
                     .reached_terminal;
  EXPECT_EQ(misses, 0);
  EXPECT_EQ(delivered, 500);
}

// With every node of the small Root/Get/Put trees expanded, the best-first values are
// MAXQ-OP's up to the order in which the shared Nav cache was filled (an entry computed
// with more budget answers a later, shallower-budget probe), and both act optimally.
TEST(BestFirstTaxi, DefaultLimitsGiveMaxqOpValues) {
  const Taxi taxi;
  const auto values = planner::solve_values(taxi);
  for (const auto& s : taxi.start_states()) {
    SplitMix64Source r1(1), r2(1);
    BestFirst<Taxi> bf(taxi, {}, r1);
    planner::MaxqOp<Taxi>::Options o;
    o.refresh_probability = 0.0;
    planner::MaxqOp<Taxi> maxq(taxi, o, r2);
    const auto a = bf.evaluate(taxi.root(), s), b = maxq.evaluate(taxi.root(), s);
    EXPECT_NEAR(a.value, b.value, 0.05) << Taxi::state_name(s);  // measured gaps ≤ 0.014
    EXPECT_TRUE(values.is_optimal(taxi.state_index(s), a.action)) << Taxi::state_name(s);
  }
}

// MaxSearchNode = 1: only the search roots are expanded, so the Root's value is
// V(Get, s) plus the heuristic reward H(Root, ·) of the state Get leaves.
TEST(BestFirstTaxi, OneNodeKeepsTheHeuristicRewardOfEveryOutcome) {
  const Taxi taxi;
  SplitMix64Source rng(1);
  BestFirst<Taxi>::Options o;
  o.max_search_node = 1;
  BestFirst<Taxi> bf(taxi, o, rng);
  const auto s = Taxi::make_state(2, 2, 1, 3);  // passenger at R, to G
  const double get = bf.evaluate(Taxi::get_task(), s).value;
  const double root = bf.evaluate(taxi.root(), s).value;
  EXPECT_EQ(root, get + taxi.heuristic(taxi.root(), Taxi::make_state(0, 4, 4, 3)));
  const auto before = bf.expansions();
  bf.decide(s);
  EXPECT_EQ(bf.expansions() - before, 2);  // the Root search and the Get search, one node each
}

// MaxSearchStep = 1: the children's outcomes are leaves: Get's value is
// max_j V(j, s) + H(Get, outcome) (0 for the passenger picked up).
TEST(BestFirstTaxi, OneStepMakesEveryOutcomeALeaf) {
  const Taxi taxi;
  SplitMix64Source rng(1);
  BestFirst<Taxi>::Options o;
  o.max_search_step = 1;
  BestFirst<Taxi> bf(taxi, o, rng);
  const auto s = Taxi::make_state(2, 2, 1, 3);
  double best = -1e6;
  std::vector<TaskRef> kids;
  taxi.children(Taxi::get_task(), s, kids);
  for (const TaskRef& k : kids) {
    std::vector<planner::Weighted<planner::taxi::TaxiState>> out;
    taxi.completion(Taxi::get_task(), s, k, {}, out);
    const auto& next = out.at(0).state;
    const double h = taxi.is_task_terminal(Taxi::get_task(), next) ? 0.0 : taxi.heuristic(Taxi::get_task(), next);
    best = std::max(best, bf.evaluate(k, s).value + h);
  }
  EXPECT_EQ(bf.evaluate(Taxi::get_task(), s).value, best);
}

TEST(BestFirst, BadOptionsAreRefused) {
  const Taxi taxi;
  SplitMix64Source rng(1);
  BestFirst<Taxi>::Options o;
  o.max_search_node = 0;
  EXPECT_THROW((BestFirst<Taxi>(taxi, o, rng)), std::invalid_argument);
  o = {};
  o.max_search_step = -1;
  EXPECT_THROW((BestFirst<Taxi>(taxi, o, rng)), std::invalid_argument);
}

// The open list on a hand-built hierarchy. Root (a behaviour) chooses among skills A, B,
// C (each one primitive a, b, c, worth 0 except −100 in state 2). From state 0 they lead
// to states 1, 2, 3 with heuristic rewards 5, 10, 1; from there any skill ends the task.
// Expanded, state 1 is worth 0, state 2 −100, state 3 0. Best-first expands the open
// nodes by g + H: 2, then 1, then 3 (FIFO would take 1 first, LIFO 3).
ScriptDomain three_skills() {
  ScriptDomain d;
  ScriptDomain::Task root;
  root.depth = 2;
  root.terminal = [](int s) { return s >= 50; };
  root.heuristic = [](int s) { return s == 1 ? 5.0 : s == 2 ? 10.0 : s == 3 ? 1.0 : 0.0; };
  const int ri = d.add(root);
  for (int k = 0; k < 3; ++k) {
    ScriptDomain::Task skill;
    skill.terminal = [](int s) { return s >= 100; };
    d.add(skill);
  }
  for (int k = 0; k < 3; ++k) {
    const int p = d.add_primitive(k);
    d.tasks[1 + k].children = {p};
    d.tasks[ri].children.push_back(1 + k);
  }
  d.actions = 3;
  d.reward_of = [](int s, Action) { return s == 2 ? -100.0 : 0.0; };
  d.completion_of = [ri](int parent, int s, int child) {
    if (parent != ri) return std::vector<planner::Weighted<int>>{{100, 1.0}};
    return std::vector<planner::Weighted<int>>{{s == 0 ? child : 50 + s, 1.0}};
  };
  return d;
}

TEST(BestFirstRules, OpenListOrderAndHeuristicReplacement) {
  const ScriptDomain d = three_skills();
  struct Expect {
    int nodes;
    double value;
    Action action;
  };
  const Expect cases[] = {
      {1, 10.0, 1},  // nothing expanded but the root: B by its heuristic reward 10
      {2, 5.0, 0},   // state 2 (g + H = 10) expanded first: −100 replaces 10, A leads with 5
      {3, 1.0, 2},   // then state 1 (5): 0 replaces 5, C leads with 1
      {4, 0.0, 0},   // then state 3 (1): A and C tie at 0, the first child wins
      {50, 0.0, 0},  // the open list is empty: nothing more to expand
  };
  for (const auto& c : cases) {
    SplitMix64Source rng(1);
    BestFirst<ScriptDomain>::Options o;
    o.max_search_node = c.nodes;
    BestFirst<ScriptDomain> bf(d, o, rng);
    const auto e = bf.evaluate(d.root(), 0);
    EXPECT_EQ(e.value, c.value) << c.nodes << " nodes";
    EXPECT_EQ(e.action, c.action) << c.nodes << " nodes";
    EXPECT_EQ(bf.expansions(), std::min(c.nodes, 4)) << c.nodes << " nodes";
    EXPECT_EQ(bf.decide(0), c.action);
  }
  // MaxSearchStep = 1: states 1–3 are leaves however many nodes are allowed.
  SplitMix64Source rng(1);
  BestFirst<ScriptDomain>::Options o;
  o.max_search_step = 1;
  BestFirst<ScriptDomain> bf(d, o, rng);
  EXPECT_EQ(bf.evaluate(d.root(), 0).value, 10.0);
  EXPECT_EQ(bf.expansions(), 1);
}

}  // namespace
