// An admissible bound on Taxi's optimal value for LRTDP: V*(s) ≤ H(Root, s) + 1.
// H(Root) (spec maxq-op.md §3.7) charges −1 for the Putdown step, which a legal Putdown
// does not cost, and Manhattan distances ignore walls and slips, so adding that one point
// back gives the deterministic shortest-path value: the taxi must make at least the
// Manhattan moves (−1 each), one legal Pickup (−1) when the passenger waits, and the
// Putdown earns +20. tests/planner/lrtdp_test.cpp checks it against value iteration.
#pragma once
#include "planner/domains/taxi.hpp"

namespace planner::taxi {

inline double taxi_upper_bound(const Taxi& taxi, TaxiState s) {
  return taxi.is_terminal(s) ? 0.0 : taxi.heuristic(taxi.root(), s) + 1.0;
}

}  // namespace planner::taxi
