// A hierarchical domain written out by hand in a test: integer states, tasks given by
// tables and lambdas. Each MAXQ-OP / best-first rule test builds the smallest hierarchy on
// which that rule changes the answer.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "planner/domain.hpp"
#include "planner/random_source.hpp"

namespace planner::testing {

struct ScriptDomain {
  using State = int;
  struct Task {
    bool primitive = false;
    Action action = 0;
    std::vector<int> children;  // task indices, in tie-break order
    int depth = 1;              // D[i]
    std::function<bool(int)> active = [](int) { return true; };
    std::function<bool(int)> terminal = [](int) { return false; };
    std::function<double(int)> heuristic = [](int) { return 0.0; };
  };
  std::vector<Task> tasks;
  int root_index = 0;
  int actions = 1;
  std::function<double(int, Action)> reward_of = [](int, Action) { return 0.0; };
  /// The terminating distribution of child started in s under parent.
  std::function<std::vector<Weighted<int>>(int parent, int s, int child)> completion_of;

  /// Adds a task, returning its index.
  int add(Task t) {
    tasks.push_back(std::move(t));
    return static_cast<int>(tasks.size()) - 1;
  }
  int add_primitive(Action a) {
    Task t;
    t.primitive = true;
    t.action = a;
    t.depth = 0;
    // Primitives are "always terminal" (as in Taxi): the skip rule must not skip them.
    t.terminal = [](int) { return true; };
    return add(std::move(t));
  }

  // FlatDomain
  int num_actions() const { return actions; }
  bool is_terminal(int s) const { return tasks[root_index].terminal(s); }
  double reward(int s, Action a) const { return reward_of(s, a); }
  void successors(int s, Action a, std::vector<Outcome<int>>& out) const { out.push_back({s, 1.0, reward(s, a)}); }
  Outcome<int> sample(int s, Action a, RandomSource&) const { return {s, 1.0, reward(s, a)}; }
  std::uint64_t state_key(int s) const { return static_cast<std::uint64_t>(s); }

  // HierarchicalDomain
  TaskRef root() const { return {root_index, 0}; }
  int num_tasks() const { return static_cast<int>(tasks.size()); }
  int task_index(TaskRef t) const { return t.kind; }
  bool is_primitive(TaskRef t) const { return tasks[t.kind].primitive; }
  Action primitive_action(TaskRef t) const { return tasks[t.kind].action; }
  bool is_active(TaskRef t, int s) const { return tasks[t.kind].active(s); }
  bool is_task_terminal(TaskRef t, int s) const { return tasks[t.kind].terminal(s); }
  void children(TaskRef t, int, std::vector<TaskRef>& out) const {
    for (int c : tasks[t.kind].children) out.push_back({c, 0});
  }
  void completion(TaskRef parent, int s, TaskRef child, const CompletionRequest&, std::vector<Weighted<int>>& out) const {
    for (const auto& w : completion_of(parent.kind, s, child.kind)) out.push_back(w);
  }
  double heuristic(TaskRef t, int s) const { return tasks[t.kind].heuristic(s); }
  int max_depth(TaskRef t) const { return tasks[t.kind].depth; }
  std::uint64_t abstract_key(TaskRef, int s) const { return static_cast<std::uint64_t>(s); }
};
static_assert(HierarchicalDomain<ScriptDomain>);
static_assert(!HasAbstractKeyBound<ScriptDomain>);  // exercises the hashed caches

/// Counts the draws made from a wrapped source.
struct CountingSource final : RandomSource {
  explicit CountingSource(std::uint64_t seed) : inner(seed) {}
  SplitMix64Source inner;
  std::int64_t draws = 0;
  std::uint64_t next() override {
    ++draws;
    return inner.next();
  }
};

/// Returns chosen uniforms in order (u → the word whose top 53 bits are ⌊u·2⁵³⌋).
struct FixedUniforms final : RandomSource {
  std::vector<double> values;
  std::size_t next_index = 0;
  std::uint64_t next() override {
    const double u = values.at(next_index++);
    return static_cast<std::uint64_t>(u * 0x1.0p53) << 11;
  }
};

}  // namespace planner::testing
