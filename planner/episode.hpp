// One episode of a planner in a flat domain: decide, sample the successor from the
// environment's own stream, accumulate the undiscounted return, stop at a terminal state
// or at the step cap (an episode that hits the cap is a failure to deliver).
#pragma once
#include "planner/domain.hpp"
#include "planner/random_source.hpp"

namespace planner {

struct EpisodeResult {
  double total_reward = 0.0;  ///< undiscounted return
  int steps = 0;              ///< primitive actions taken
  bool reached_terminal = false;
};

/// Runs from s until terminal or max_steps actions; on_step(state, action, outcome) sees
/// every step before it is applied. The planner's new_episode() is called first.
template <class D, class P, class OnStep>
EpisodeResult run_episode(const D& domain, P& planner, typename D::State s, RandomSource& environment, int max_steps,
                          OnStep&& on_step) {
  static_assert(FlatDomain<D>, "run_episode needs a FlatDomain");
  planner.new_episode();
  EpisodeResult r;
  while (!domain.is_terminal(s) && r.steps < max_steps) {
    const Action a = planner.decide(s);
    const auto outcome = domain.sample(s, a, environment);
    on_step(s, a, outcome);
    r.total_reward += outcome.reward;
    ++r.steps;
    s = outcome.next;
  }
  r.reached_terminal = domain.is_terminal(s);
  return r;
}

template <class D, class P>
EpisodeResult run_episode(const D& domain, P& planner, typename D::State s, RandomSource& environment, int max_steps) {
  return run_episode(domain, planner, s, environment, max_steps, [](const auto&, Action, const auto&) {});
}

}  // namespace planner
