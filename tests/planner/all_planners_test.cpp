// Every planner on every domain, through one generic harness (typed tests): MAXQ-OP,
// best-first, UCT, LRTDP and the value-iteration policy on Taxi and on the Corridor, so
// that no planner leans on Taxi by accident.
#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>
#include <vector>

#include "planner/best_first.hpp"
#include "planner/domains/corridor.hpp"
#include "planner/domains/taxi.hpp"
#include "planner/domains/taxi_bound.hpp"
#include "planner/episode.hpp"
#include "planner/lrtdp.hpp"
#include "planner/maxq_op.hpp"
#include "planner/uct.hpp"
#include "planner/value_iteration.hpp"

namespace {

using planner::Action;
using planner::BestFirst;
using planner::Corridor;
using planner::Lrtdp;
using planner::MaxqOp;
using planner::OptimalPolicy;
using planner::SplitMix64Source;
using planner::Uct;
using planner::taxi::Taxi;

// --- what differs per planner: its options, and whether it is expected to play optimally ---

template <class D>
typename MaxqOp<D>::Options options_for(std::type_identity<MaxqOp<D>>, const D&) {
  return {};
}
template <class D>
typename BestFirst<D>::Options options_for(std::type_identity<BestFirst<D>>, const D&) {
  return {};
}
template <class D>
planner::UctOptions options_for(std::type_identity<Uct<D>>, const D&) {
  return planner::UctOptions::corrected();
}
template <class D>
typename OptimalPolicy<D>::Options options_for(std::type_identity<OptimalPolicy<D>>, const D&) {
  return {};
}
// LRTDP: the Corridor offers upper_bound(s) itself; Taxi's bound comes from taxi_bound.hpp.
inline Lrtdp<Corridor>::Options options_for(std::type_identity<Lrtdp<Corridor>>, const Corridor&) { return {}; }
inline Lrtdp<Taxi>::Options options_for(std::type_identity<Lrtdp<Taxi>>, const Taxi& taxi) {
  Lrtdp<Taxi>::Options o;
  o.heuristic = [&taxi](planner::taxi::TaxiState s) { return planner::taxi::taxi_upper_bound(taxi, s); };
  return o;
}

template <class P>
constexpr bool kPlaysOptimally = true;
template <class D>
constexpr bool kPlaysOptimally<Uct<D>> = false;

template <class P, class D>
struct Case {
  using Planner = P;
  using Domain = D;
};

template <class C>
class AllPlanners : public ::testing::Test {
 protected:
  using P = typename C::Planner;
  using D = typename C::Domain;
  using State = typename D::State;
  static_assert(planner::PlannerFor<P, D>);
  static_assert(planner::EnumerableDomain<D> && planner::HierarchicalDomain<D>);

  struct Step {
    Action action;
    double reward;
    friend bool operator==(const Step&, const Step&) = default;
  };
  struct Run {
    std::vector<double> returns;
    std::vector<Step> steps;
    int delivered = 0;
    int decisions = 0;
    int suboptimal = 0;  ///< decisions whose action has Q*(s, a) < V*(s)
  };

  D domain{};
  planner::OptimalValues values = planner::solve_values(domain);

  int episodes() const {
    if constexpr (!kPlaysOptimally<P>) return 30;
    return std::is_same_v<D, Taxi> ? 200 : 400;
  }

  /// Plays `n` seeded episodes with one planner kept across them.
  Run play(int n, std::uint64_t seed) {
    SplitMix64Source starts(seed), env(seed + 1), own(seed + 2);
    P agent(domain, options_for(std::type_identity<P>{}, domain), own);
    Run run;
    for (int e = 0; e < n; ++e) {
      const auto r = planner::run_episode(domain, agent, domain.sample_start(starts), env, domain.max_steps(),
                                          [&](const State& s, Action a, const auto& outcome) {
                                            run.steps.push_back({a, outcome.reward});
                                            ++run.decisions;
                                            run.suboptimal += !values.is_optimal(domain.state_index(s), a);
                                          });
      run.returns.push_back(r.total_reward);
      run.delivered += r.reached_terminal ? 1 : 0;
    }
    EXPECT_EQ(agent.stats().decisions, run.decisions);
    return run;
  }

  double optimum() const {
    double sum = 0.0;
    const auto starts = domain.start_states();
    for (const auto& s : starts) sum += values.value(domain.state_index(s));
    return sum / static_cast<double>(starts.size());
  }
};

using Cases = ::testing::Types<Case<MaxqOp<Taxi>, Taxi>, Case<BestFirst<Taxi>, Taxi>, Case<Uct<Taxi>, Taxi>,
                               Case<Lrtdp<Taxi>, Taxi>, Case<OptimalPolicy<Taxi>, Taxi>,
                               Case<MaxqOp<Corridor>, Corridor>, Case<BestFirst<Corridor>, Corridor>,
                               Case<Uct<Corridor>, Corridor>, Case<Lrtdp<Corridor>, Corridor>,
                               Case<OptimalPolicy<Corridor>, Corridor>>;
TYPED_TEST_SUITE(AllPlanners, Cases);

TYPED_TEST(AllPlanners, TheSameSeedGivesTheSameActionsAndRewards) {
  const auto a = this->play(3, 17);
  const auto b = this->play(3, 17);
  ASSERT_FALSE(a.steps.empty());
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.returns, b.returns);
}

TYPED_TEST(AllPlanners, ReturnsAgainstTheValueIterationOptimum) {
  const int n = this->episodes();
  const auto run = this->play(n, 5);
  double mean = 0.0, sq = 0.0;
  for (double r : run.returns) mean += r;
  mean /= n;
  for (double r : run.returns) sq += (r - mean) * (r - mean);
  const double se = std::sqrt(sq / n) / std::sqrt(static_cast<double>(n));
  const double optimum = this->optimum();
  // No planner beats the optimum beyond 3 standard errors.
  EXPECT_LE(mean, optimum + 3.0 * se + 1e-9) << "optimum " << optimum;
  if constexpr (kPlaysOptimally<typename TestFixture::P>) {
    // The exact planners take an optimal action at every decision (ties count), so their
    // mean is the optimum's up to sampling noise.
    EXPECT_EQ(run.suboptimal, 0) << "of " << run.decisions;
    EXPECT_GE(mean, optimum - 3.0 * se) << "optimum " << optimum;
    EXPECT_EQ(run.delivered, n);
  } else {
    // UCT (corrected) delivers — the reference settings deliver nothing (uct_test) — but
    // far below the optimum (the paper's order). Its tables learn across episodes: over
    // Taxi's first 30 episodes it delivers about one in six, later most (README).
    EXPECT_GE(run.delivered, n / 10);
    EXPECT_LT(mean, optimum - 1.0);
  }
}

TYPED_TEST(AllPlanners, ClearForgetsStatsAndNewEpisodeDoesNot) {
  using Tested = typename TestFixture::P;  // not P: that would shadow the fixture's own
  SplitMix64Source own(1), starts(2);
  Tested agent(this->domain, options_for(std::type_identity<Tested>{}, this->domain), own);
  const auto s = this->domain.sample_start(starts);
  agent.decide(s);
  agent.new_episode();
  EXPECT_EQ(agent.stats().decisions, 1);
  agent.clear();
  EXPECT_EQ(agent.stats().decisions, 0);
  EXPECT_EQ(agent.stats().evaluations, 0);
}

}  // namespace
