#include "planner/domains/corridor.hpp"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

#include "planner/value_iteration.hpp"

namespace {

using planner::Corridor;
using planner::Outcome;
using planner::SplitMix64Source;
using planner::TaskRef;
using planner::Weighted;
using State = Corridor::State;

static_assert(planner::EnumerableDomain<Corridor>);
static_assert(planner::HierarchicalDomain<Corridor>);

TEST(Corridor, StateIndexRoundTripsEveryState) {
  const Corridor c;
  EXPECT_EQ(c.num_states(), 7 * 4 * 3);
  for (int i = 0; i < c.num_states(); ++i) {
    EXPECT_EQ(c.state_index(c.state_at(i)), i);
    EXPECT_EQ(c.state_key(c.state_at(i)), static_cast<std::uint64_t>(i));
  }
}

TEST(Corridor, MovesStallOrSlipBackwardsAndStopAtTheEnds) {
  const Corridor c;
  std::vector<Outcome<State>> out;
  c.successors({3, 0, 1}, Corridor::kActRight, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].next.pos, 4);
  EXPECT_DOUBLE_EQ(out[0].probability, 0.7);
  EXPECT_EQ(out[1].next.pos, 3);
  EXPECT_DOUBLE_EQ(out[1].probability, 0.2);
  EXPECT_EQ(out[2].next.pos, 2);
  EXPECT_NEAR(out[2].probability, 0.1, 1e-15);
  for (const auto& o : out) EXPECT_EQ(o.reward, -1.0);
  out.clear();
  c.successors({0, 0, 1}, Corridor::kActLeft, out);  // the wall: intended stays, the slip moves right
  EXPECT_EQ(out[0].next.pos, 0);
  EXPECT_EQ(out[2].next.pos, 1);
}

TEST(Corridor, GrabAndDropRewardsAndEffects) {
  const Corridor c;  // sites 0, 3, 6
  const int held = c.held();
  EXPECT_EQ(c.reward({3, 1, 2}, Corridor::kActGrab), -1.0);  // on the item's site
  EXPECT_EQ(c.reward({2, 1, 2}, Corridor::kActGrab), -5.0);
  EXPECT_EQ(c.reward({6, held, 2}, Corridor::kActDrop), 10.0);
  EXPECT_EQ(c.reward({3, held, 2}, Corridor::kActDrop), -5.0);  // a wrong site
  EXPECT_EQ(c.reward({6, 1, 2}, Corridor::kActDrop), -5.0);     // not carried
  std::vector<Outcome<State>> out;
  c.successors({3, 1, 2}, Corridor::kActGrab, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].next, (State{3, held, 2}));
  out.clear();
  c.successors({6, held, 2}, Corridor::kActDrop, out);
  EXPECT_EQ(out[0].next, (State{6, 2, 2}));
  EXPECT_TRUE(c.is_terminal(out[0].next));
  out.clear();
  c.successors({5, held, 2}, Corridor::kActDrop, out);
  EXPECT_EQ(out[0].next, (State{5, held, 2}));
}

TEST(Corridor, SamplesFollowTheMoveModel) {
  const Corridor c;
  SplitMix64Source rng(7);
  std::map<int, int> counts;
  const int n = 100000;
  for (int i = 0; i < n; ++i) ++counts[c.sample({3, 0, 1}, Corridor::kActLeft, rng).next.pos];
  EXPECT_NEAR(counts[2] / double(n), 0.7, 0.005);
  EXPECT_NEAR(counts[3] / double(n), 0.2, 0.005);
  EXPECT_NEAR(counts[4] / double(n), 0.1, 0.005);
}

TEST(Corridor, TaskGraphPredicatesAndChildren) {
  const Corridor c;
  const int held = c.held();
  EXPECT_EQ(c.num_tasks(), 10);
  const TaskRef fetch{Corridor::kFetch, 0}, deliver{Corridor::kDeliver, 0}, go2{Corridor::kGo, 2};
  EXPECT_TRUE(c.is_active(fetch, {0, 1, 2}));
  EXPECT_FALSE(c.is_active(deliver, {0, 1, 2}));
  EXPECT_FALSE(c.is_task_terminal(deliver, {0, 1, 2}));  // neither: inapplicable
  EXPECT_TRUE(c.is_task_terminal(fetch, {0, held, 2}));
  EXPECT_TRUE(c.is_task_terminal(go2, {6, 0, 1}));
  std::vector<TaskRef> ch;
  c.children(fetch, {0, 1, 2}, ch);
  ASSERT_EQ(ch.size(), 4u);
  EXPECT_EQ(ch[3], (TaskRef{Corridor::kGrab, 0}));
  std::vector<int> indices;
  for (int k = Corridor::kRoot; k <= Corridor::kDrop; ++k)
    if (k == Corridor::kGo)
      for (int t = 0; t < 3; ++t) indices.push_back(c.task_index({k, t}));
    else
      indices.push_back(c.task_index({k, 0}));
  for (int i = 0; i < 10; ++i) EXPECT_EQ(indices[static_cast<std::size_t>(i)], i);
  EXPECT_EQ(c.primitive_action({Corridor::kDrop, 0}), Corridor::kActDrop);
}

TEST(Corridor, CompletionModels) {
  const Corridor c;
  const int held = c.held();
  const planner::CompletionRequest req;
  std::vector<Weighted<State>> out;
  c.completion(c.root(), {5, 0, 1}, {Corridor::kFetch, 0}, req, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].state, (State{0, held, 1}));
  out.clear();
  c.completion({Corridor::kFetch, 0}, {5, 0, 1}, {Corridor::kGo, 1}, req, out);
  EXPECT_EQ(out[0].state, (State{3, 0, 1}));
  out.clear();
  c.completion({Corridor::kGo, 1}, {5, 0, 1}, {Corridor::kLeft, 0}, req, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].state.pos, 4);
  EXPECT_DOUBLE_EQ(out[0].weight + out[1].weight + out[2].weight, 1.0);

  Corridor::Config cfg;
  cfg.sample_moves = true;
  const Corridor sampled(cfg);
  SplitMix64Source rng(3);
  planner::CompletionRequest sreq;
  sreq.samples = 4;
  sreq.rng = &rng;
  out.clear();
  sampled.completion({Corridor::kGo, 1}, {5, 0, 1}, {Corridor::kLeft, 0}, sreq, out);
  ASSERT_EQ(out.size(), 4u);
  for (const auto& w : out) {
    EXPECT_EQ(w.weight, 0.25);
    EXPECT_TRUE(w.state.pos == 4 || w.state.pos == 5 || w.state.pos == 6);
  }
}

TEST(Corridor, HandSolvedValueOfATwoCellCorridor) {
  // Carrying, one cell left of the goal: Right reaches it w.p. 0.7, else stays (the
  // slip runs into the wall). V = −1 + 0.7·10 + 0.3·V, so V = 60/7.
  Corridor::Config cfg;
  cfg.length = 2;
  cfg.sites = {0, 1};
  const Corridor c(cfg);
  const auto v = planner::solve_values(c);
  const State s{0, c.held(), 1};
  EXPECT_NEAR(v.value(c.state_index(s)), 60.0 / 7.0, 1e-6);
  EXPECT_EQ(v.best_action(c.state_index(s)), Corridor::kActRight);
}

TEST(Corridor, RootHeuristicBoundsTheOptimalValue) {
  const Corridor c;
  const auto v = planner::solve_values(c);
  int tight = 0;
  for (int i = 0; i < c.num_states(); ++i) {
    const State s = c.state_at(i);
    if (c.is_terminal(s)) continue;
    EXPECT_GE(c.upper_bound(s), v.value(i) - 1e-9) << i;
    tight += c.upper_bound(s) - v.value(i) < 1e-9;
  }
  EXPECT_GT(tight, 0);  // on a site holding what it needs, Drop/Grab are exact
}

TEST(Corridor, StartStatesAreUniform) {
  const Corridor c;
  EXPECT_EQ(c.start_states().size(), 7u * 3 * 2);
  SplitMix64Source rng(11);
  std::map<int, int> counts;
  for (int i = 0; i < 42000; ++i) {
    const State s = c.sample_start(rng);
    ASSERT_NE(s.item, s.goal);
    ASSERT_NE(s.item, c.held());
    ++counts[c.state_index(s)];
  }
  EXPECT_EQ(counts.size(), 42u);
  for (const auto& [k, n] : counts) EXPECT_NEAR(n, 1000, 150) << k;
}

TEST(Corridor, BadConfigurationsAreRejectedByName) {
  Corridor::Config cfg;
  cfg.sites = {0, 9};
  try {
    Corridor c(cfg);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sites[1]"), std::string::npos) << e.what();
  }
  cfg = {};
  cfg.p_intended = 0.9;
  cfg.p_stay = 0.2;
  EXPECT_THROW(Corridor{cfg}, std::invalid_argument);
  cfg = {};
  cfg.sites = {3, 3};
  EXPECT_THROW(Corridor{cfg}, std::invalid_argument);
}

}  // namespace
