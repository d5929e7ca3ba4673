// The contract between a planning domain and the planners. A domain is a plain class
// that satisfies the concepts below; planners are templates over it, so the hot calls
// inline (MAXQ-OP makes ~10^5 of them in a cold Taxi decision). Nothing here knows a
// domain: Taxi and Corridor (planner/domains) and the hand-written test domains
// (tests/planner) meet the planners only through these names. Planning budgets are
// counts (nodes, samples), never time.
//
//   FlatDomain          states, primitive actions, rewards, successors (UCT, LRTDP, VI)
//   EnumerableDomain    + the full state set (value iteration, exhaustive tests)
//   HierarchicalDomain  + the MAXQ task graph: tasks, predicates, children, completion
//                         models, heuristic, depth limits, abstraction keys (MAXQ-OP,
//                         best-first)
#pragma once
#include <concepts>
#include <cstdint>
#include <vector>

#include "planner/random_source.hpp"

namespace planner {

/// A primitive action: 0 .. num_actions()-1, in the domain's fixed order (ties go to
/// the lower id, so the order is part of the domain's definition).
using Action = int;

/// One task instance of the hierarchy: a task kind plus an integer argument whose
/// meaning the domain defines (the landmark of Taxi's Nav(t), the target cell of
/// Corridor's Go(t)).
/// Primitive actions are tasks too (the domain says which kinds are primitive).
struct TaskRef {
  int kind = 0;
  int arg = 0;
  friend bool operator==(const TaskRef&, const TaskRef&) = default;
};

/// One successor of (s, a): the next state, its probability and the reward received.
template <class State>
struct Outcome {
  State next;
  double probability = 1.0;
  double reward = 0.0;
};

/// One state of an approximate terminating distribution with its weight (the weights
/// of one completion sum to 1).
template <class State>
struct Weighted {
  State state;
  double weight = 1.0;
};

/// What a completion model may use: `samples` is the number of terminal states to draw
/// when the model cannot enumerate; `rng` is the planner's own stream.
struct CompletionRequest {
  int samples = 1;
  RandomSource* rng = nullptr;
};

/// A flat MDP: what UCT, LRTDP and value iteration need.
template <class D>
concept FlatDomain = requires(const D& d, const typename D::State& s, Action a, RandomSource& rng,
                              std::vector<Outcome<typename D::State>>& outcomes) {
  typename D::State;
  requires std::copyable<typename D::State>;
  /// Number of primitive actions (every action is applicable in every state; an action
  /// that does nothing useful is the domain's to penalise).
  { d.num_actions() } -> std::convertible_to<int>;
  /// The episode is over in s (the root task's goal).
  { d.is_terminal(s) } -> std::convertible_to<bool>;
  /// Expected immediate reward of a in s.
  { d.reward(s, a) } -> std::convertible_to<double>;
  /// Every successor of (s, a), appended to `outcomes` (cleared by the caller). Outcomes
  /// landing in the same state are not required to be merged.
  d.successors(s, a, outcomes);
  /// One sampled successor, drawn from `rng`.
  { d.sample(s, a, rng) } -> std::same_as<Outcome<typename D::State>>;
  /// A 64-bit key identifying s (exact for finite domains; transposition tables use it).
  { d.state_key(s) } -> std::convertible_to<std::uint64_t>;
};

/// A flat MDP whose states can be listed (value iteration, exhaustive tests).
template <class D>
concept EnumerableDomain = FlatDomain<D> && requires(const D& d, const typename D::State& s) {
  /// Number of states; state_index maps each to 0 .. num_states()-1, state_at inverts it.
  { d.num_states() } -> std::convertible_to<int>;
  { d.state_index(s) } -> std::convertible_to<int>;
  { d.state_at(0) } -> std::same_as<typename D::State>;
};

/// A MAXQ task hierarchy over a flat MDP (spec maxq-op.md §1–§3).
template <class D>
concept HierarchicalDomain =
    FlatDomain<D> &&
    requires(const D& d, const typename D::State& s, TaskRef t, TaskRef child, std::vector<TaskRef>& children,
             std::vector<Weighted<typename D::State>>& terminal, const CompletionRequest& request) {
      /// The root task.
      { d.root() } -> std::same_as<TaskRef>;
      /// Number of task instances, and a dense index 0 .. num_tasks()-1 of each: the depth
      /// array d[i], the depth limits D[i] and the per-task caches are indexed by it.
      { d.num_tasks() } -> std::convertible_to<int>;
      { d.task_index(t) } -> std::convertible_to<int>;
      /// Primitive tasks are actions; primitive_action maps one to its Action.
      { d.is_primitive(t) } -> std::convertible_to<bool>;
      { d.primitive_action(t) } -> std::convertible_to<Action>;
      /// s ∈ S_t (active) and s ∈ G_t (terminal). Neither: the task is inapplicable (−∞).
      { d.is_active(t, s) } -> std::convertible_to<bool>;
      { d.is_task_terminal(t, s) } -> std::convertible_to<bool>;
      /// The children t may call in s, appended in the fixed tie-break order.
      d.children(t, s, children);
      /// The approximate terminating distribution of `child` started in s under parent t,
      /// appended to `terminal` (enumerated where the domain can, else request.samples
      /// draws from request.rng, each weighted 1/samples).
      d.completion(t, s, child, request, terminal);
      /// H(t, s): the value estimate used when d[t] reaches D[t].
      { d.heuristic(t, s) } -> std::convertible_to<double>;
      /// D[t]: completion expansions of t allowed on one search path.
      { d.max_depth(t) } -> std::convertible_to<int>;
      /// The state after t's abstraction, as a 64-bit cache key (spec §3.8).
      { d.abstract_key(t, s) } -> std::convertible_to<std::uint64_t>;
    };

/// Optional for a HierarchicalDomain: every abstract_key(t, ·) is below
/// abstract_key_bound(t), so the planners' per-task caches may be dense tables indexed by
/// the key instead of hash tables (Taxi: at most 500 keys a task).
template <class D>
concept HasAbstractKeyBound = requires(const D& d, TaskRef t) {
  { d.abstract_key_bound(t) } -> std::convertible_to<std::uint64_t>;
};

}  // namespace planner
