// The planner's own checks of a HierarchicalDomain, on any set of states: what every domain
// must satisfy for MAXQ-OP and best-first to mean what they compute (spec maxq-op.md §2–§3).
// Taxi and Corridor (tests/planner) and the soccer domain (tests/agents) are all held to them.
//
//   - every child a task lists is a task of the domain (index in range; a primitive maps to
//     an action in range); a listed child may be inapplicable (the planners value it −∞);
//   - every completion's weights are in [0, 1] and sum to 1;
//   - the heuristic is finite and within the reward bound the caller gives;
//   - every task reached from the root is inapplicable, terminal or has a child that is
//     valued (active), so a search never ends on a task with nothing to do.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "planner/domain.hpp"

namespace planner {

/// The violations found (empty: none) walking the hierarchy from the root in each state,
/// `depth` completion steps deep. `heuristic_bound`: |H(t, s)| must not exceed it.
template <class D>
  requires HierarchicalDomain<D>
std::vector<std::string> check_domain(const D& d, const std::vector<typename D::State>& states, double heuristic_bound,
                                      int depth = 1) {
  using State = typename D::State;
  std::vector<std::string> errors;
  auto fail = [&](const std::string& what, TaskRef t) {
    if (errors.size() < 50)
      errors.push_back(what + " (task kind " + std::to_string(t.kind) + " arg " + std::to_string(t.arg) + ")");
  };
  RandomSource* none = nullptr;
  CompletionRequest request;
  request.rng = none;
  struct Item {
    TaskRef task;
    State state;
    int depth;
  };
  std::vector<Item> work;
  for (const State& s : states) work.push_back({d.root(), s, depth});
  while (!work.empty()) {
    Item it = work.back();
    work.pop_back();
    const TaskRef t = it.task;
    const State& s = it.state;
    const int ti = d.task_index(t);
    if (ti < 0 || ti >= d.num_tasks()) {
      fail("task index out of range", t);
      continue;
    }
    if (d.is_primitive(t)) {
      const Action a = d.primitive_action(t);
      if (a < 0 || a >= d.num_actions()) fail("primitive action out of range", t);
      else if (!std::isfinite(d.reward(s, a))) fail("reward not finite", t);
      continue;
    }
    if (d.is_task_terminal(t, s) || !d.is_active(t, s)) continue;
    const double h = d.heuristic(t, s);
    if (!std::isfinite(h) || std::fabs(h) > heuristic_bound) fail("heuristic " + std::to_string(h) + " beyond the bound", t);
    std::vector<TaskRef> children;
    d.children(t, s, children);
    bool valued = false;
    for (const TaskRef c : children) {
      const int ci = d.task_index(c);
      if (ci < 0 || ci >= d.num_tasks()) {
        fail("child index out of range", c);
        continue;
      }
      const bool primitive = d.is_primitive(c);
      if (primitive || (d.is_active(c, s) && !d.is_task_terminal(c, s))) valued = true;
      if (!primitive && (d.is_task_terminal(c, s) || !d.is_active(c, s))) continue;
      std::vector<Weighted<State>> ends;
      d.completion(t, s, c, request, ends);
      double sum = 0.0;
      for (const auto& e : ends) {
        if (!(e.weight >= 0.0 && e.weight <= 1.0)) fail("completion weight " + std::to_string(e.weight) + " outside [0, 1]", c);
        sum += e.weight;
      }
      if (ends.empty() || std::fabs(sum - 1.0) > 1e-9) fail("completion weights sum to " + std::to_string(sum), c);
      work.push_back({c, s, it.depth});
      if (it.depth > 0)
        for (const auto& e : ends) work.push_back({t, e.state, it.depth - 1});
    }
    if (!valued) fail("an applicable task with no child to value", t);
  }
  return errors;
}

}  // namespace planner
