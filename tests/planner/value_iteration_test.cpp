// Value iteration: hand-checked values on a small corridor, the two Taxi optima of spec
// maxq-op.md §4.9, and the optimal policy as a planner.
#include "planner/value_iteration.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/domains/taxi.hpp"

namespace {

using planner::Action;
using planner::Outcome;

// A corridor of cells 0 .. n-1 with the goal at 0. Left (action 0) moves one cell left
// with probability p, else stays; Stay (1) stays; Jump (2) reaches the goal at once for
// jump_cost. Every move costs 1.
//   V(k) = max(−k/p, −jump_cost) for k ≥ 1 (hand-checked below).
struct Corridor {
  using State = int;
  int n = 4;
  double p = 0.5;
  double jump_cost = 3.0;
  int num_actions() const { return 3; }
  bool is_terminal(int s) const { return s == 0; }
  double reward(int, Action a) const { return a == 2 ? -jump_cost : -1.0; }
  void successors(int s, Action a, std::vector<Outcome<int>>& out) const {
    if (a == 0) {
      out.push_back({s - 1, p, -1.0});
      out.push_back({s, 1.0 - p, -1.0});
    } else if (a == 1) {
      out.push_back({s, 1.0, -1.0});
    } else {
      out.push_back({0, 1.0, -jump_cost});
    }
  }
  Outcome<int> sample(int s, Action a, planner::RandomSource& rng) const {
    std::vector<Outcome<int>> out;
    successors(s, a, out);
    return (out.size() > 1 && rng.uniform01() >= out[0].probability) ? out[1] : out[0];
  }
  std::uint64_t state_key(int s) const { return static_cast<std::uint64_t>(s); }
  int num_states() const { return n; }
  int state_index(int s) const { return s; }
  int state_at(int i) const { return i; }
};
static_assert(planner::EnumerableDomain<Corridor>);
static_assert(planner::PlannerFor<planner::OptimalPolicy<Corridor>, Corridor>);

TEST(ValueIteration, HandCheckedCorridor) {
  const Corridor c;  // p = 0.5: walking costs 2 a cell, the jump 3
  const auto v = planner::solve_values(c);
  EXPECT_EQ(v.value(0), 0.0);
  EXPECT_NEAR(v.value(1), -2.0, 1e-11);
  EXPECT_NEAR(v.value(2), -3.0, 1e-11);
  EXPECT_NEAR(v.value(3), -3.0, 1e-11);
  // Q(2, Left) = −1 + 0.5 V(1) + 0.5 V(2) = −3.5; Q(2, Stay) = −1 + V(2) = −4.
  EXPECT_NEAR(v.q(2, 0), -3.5, 1e-11);
  EXPECT_NEAR(v.q(2, 1), -4.0, 1e-11);
  EXPECT_NEAR(v.q(2, 2), -3.0, 1e-11);
  EXPECT_EQ(v.optimal_actions(2), std::vector<Action>{2});
  EXPECT_EQ(v.optimal_actions(1), std::vector<Action>{0});
  EXPECT_TRUE(v.terminal(0));
  EXPECT_LT(v.residual(), 1e-12);
}

TEST(ValueIteration, TiesAreAllOptimalAndThePolicyTakesTheLowestId) {
  Corridor c;
  c.jump_cost = 2.0;  // in cell 1: Left −2 and Jump −2 tie
  const auto v = planner::solve_values(c);
  EXPECT_NEAR(v.value(1), -2.0, 1e-11);
  EXPECT_EQ(v.optimal_actions(1), (std::vector<Action>{0, 2}));
  EXPECT_EQ(v.best_action(1), 0);
  planner::SplitMix64Source rng(1);
  planner::OptimalPolicy<Corridor> policy(c, {}, rng);
  EXPECT_EQ(policy.decide(1), 0);
  EXPECT_EQ(policy.decide(3), 2);
  EXPECT_EQ(policy.stats().decisions, 2);
  policy.clear();
  EXPECT_EQ(policy.stats().decisions, 0);
}

TEST(ValueIteration, SlowWalkerValues) {
  Corridor c;
  c.n = 6;
  c.p = 0.25;         // −4 a cell
  c.jump_cost = 100;  // never worth it
  const auto v = planner::solve_values(c);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(v.value(k), -4.0 * k, 1e-10) << k;
}

// A domain without a proper policy: every action loops with reward +1.
struct Pump {
  using State = int;
  int num_actions() const { return 1; }
  bool is_terminal(int) const { return false; }
  double reward(int, Action) const { return 1.0; }
  void successors(int s, Action, std::vector<Outcome<int>>& out) const { out.push_back({s, 1.0, 1.0}); }
  Outcome<int> sample(int s, Action, planner::RandomSource&) const { return {s, 1.0, 1.0}; }
  std::uint64_t state_key(int s) const { return static_cast<std::uint64_t>(s); }
  int num_states() const { return 1; }
  int state_index(int s) const { return s; }
  int state_at(int i) const { return i; }
};

TEST(ValueIteration, DivergenceIsAnError) {
  planner::ValueIterationOptions o;
  o.max_sweeps = 1000;
  EXPECT_THROW(planner::solve_values(Pump{}, o), std::runtime_error);
}

double mean_start_value(const planner::taxi::Taxi& t, const planner::OptimalValues& v) {
  double sum = 0.0;
  const auto starts = t.start_states();
  for (const auto& s : starts) sum += v.value(t.state_index(s));
  return sum / static_cast<double>(starts.size());
}

TEST(ValueIteration, TaxiOptimaOfBothWallLayouts) {
  using planner::taxi::Taxi;
  using planner::taxi::TaxiOptions;
  const Taxi standard;
  const auto vs = planner::solve_values(standard);
  EXPECT_NEAR(mean_start_value(standard, vs), 3.9546, 5e-5);
  const Taxi v2015(TaxiOptions::reference2015());
  const auto v15 = planner::solve_values(v2015);
  EXPECT_NEAR(mean_start_value(v2015, v15), 3.9275, 5e-5);
  // Hand-checked Taxi values: on the destination with the passenger aboard, Putdown
  // earns 20 at once; on the passenger's landmark, Pickup costs 1 before that value.
  const auto on_g = Taxi::make_state(4, 4, 4, 3);
  EXPECT_NEAR(vs.value(standard.state_index(on_g)), 20.0, 1e-12);
  EXPECT_EQ(vs.optimal_actions(standard.state_index(on_g)), std::vector<Action>{planner::taxi::kPutdown});
  const auto at_g = Taxi::make_state(4, 4, 3, 0);
  EXPECT_NEAR(vs.value(standard.state_index(at_g)),
              -1.0 + vs.value(standard.state_index(Taxi::make_state(4, 4, 4, 0))), 1e-12);
  // Bellman consistency everywhere: V = max_a Q.
  for (int i = 0; i < standard.num_states(); ++i) {
    if (vs.terminal(i)) continue;
    double best = -1e300;
    for (Action a = 0; a < 6; ++a) best = std::max(best, vs.q(i, a));
    EXPECT_NEAR(vs.value(i), best, 1e-10);
  }
  // The walls matter: from (2,0) the v2015 taxi cannot go West to Y.
  EXPECT_NE(vs.value(standard.state_index(Taxi::make_state(2, 0, 4, 0))),
            v15.value(v2015.state_index(Taxi::make_state(2, 0, 4, 0))));
}

TEST(OptimalPolicy, PlaysTheLowestOptimalActionInTaxi) {
  using planner::taxi::Taxi;
  static_assert(planner::PlannerFor<planner::OptimalPolicy<Taxi>, Taxi>);
  const Taxi t;
  planner::SplitMix64Source rng(3);
  planner::OptimalPolicy<Taxi> policy(t, {}, rng);
  for (int i = 0; i < t.num_states(); ++i) {
    if (t.is_terminal(t.state_at(i))) continue;
    const Action a = policy.decide(t.state_at(i));
    EXPECT_TRUE(policy.values().is_optimal(i, a));
    for (Action b = 0; b < a; ++b) EXPECT_FALSE(policy.values().is_optimal(i, b));
  }
}

}  // namespace
