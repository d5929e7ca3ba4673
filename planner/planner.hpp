// What every planner offers its caller, whatever its search: MAXQ-OP, best-first,
// UCT, LRTDP, the value-iteration policy. A caller (the Taxi table, the tests that
// run every planner on every domain) needs only these members, so a planner can be
// swapped without touching it.
#pragma once
#include <concepts>
#include <cstdint>

#include "planner/domain.hpp"

namespace planner {

/// Work counts of a planner since construction or the last clear(): the budgets are
/// counted in these units, never in time.
struct PlannerStats {
  std::int64_t decisions = 0;    ///< decide() calls
  std::int64_t evaluations = 0;  ///< node evaluations (MAXQ-OP: EvaluateState entries, every kind counted)
  std::int64_t cache_hits = 0;   ///< evaluations answered from a cache / transposition table
  std::int64_t simulations = 0;  ///< sampled trials or rollouts (UCT, LRTDP)
};

/// A planner P for domain D: constructed from the domain, its options and its own random
/// stream, it picks one primitive action per decision.
template <class P, class D>
concept PlannerFor = FlatDomain<D> && requires(P& p, const P& cp, const typename D::State& s) {
  /// The action to take in s (s is not terminal). Deterministic given the planner's
  /// history and its random stream.
  { p.decide(s) } -> std::convertible_to<Action>;
  /// An episode begins: memory that the planner keeps across episodes (caches,
  /// transposition tables) survives; per-episode state is reset.
  p.new_episode();
  /// Forget everything learnt so far (a fresh agent), stats included.
  p.clear();
  { cp.stats() } -> std::same_as<PlannerStats>;
};

}  // namespace planner
