// MAXQ-OP online planning (Bai, Wu, Chen 2012/2015) over any HierarchicalDomain, as
// spec maxq-op.md §2–§3 gives it and its reference code does it:
//
//   EvaluateState(i, s, d), checks in this order (§3.3):
//     1 i primitive                      → (R(s, i), i)
//     2 s ∉ S_i and s ∉ G_i              → (−∞, nil)      −∞ is −Options::infinity (1e6)
//     3 s ∈ G_i                          → (0, nil)
//     4 d[i] ≥ D[i]                      → (H(i, s), nil)
//     5 cache probe (task i, abstract_key(i, s)): reuse when an entry exists, its stored
//       depth ≤ d[i], and the refresh coin (drawn on every probe) says reuse
//     6 for each child j (skipping composite j with s ∈ G_j), in the domain's order:
//         v_j = EvaluateState(j, s, d).v + Σ_{s'} w(s') EvaluateState(i, s', d with d[i]+1).v
//       keep the first strictly greatest (starting from −∞); store it in the cache when
//       there is no entry or d[i] ≤ the stored depth.
//
// The depth array d has one counter per task index; only d[i] is raised, and only around
// i's own completion evaluations. The cache persists across decisions and episodes
// (clear() empties it). Every entry into EvaluateState counts as one evaluation: that
// count is the budget unit (Options::max_evaluations) and PlannerStats::evaluations.
//
// Speed: a template over the domain (the domain's calls inline), per-recursion-level
// scratch vectors (no allocation once warm), and dense per-task tables when the domain
// bounds its abstract keys.
#pragma once
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "planner/domain.hpp"
#include "planner/planner.hpp"
#include "planner/random_source.hpp"
#include "planner/task_cache.hpp"

namespace planner {

template <class D>
class MaxqOp {
  static_assert(HierarchicalDomain<D>, "MAXQ-OP needs a HierarchicalDomain");

 public:
  using State = typename D::State;

  struct Options {
    /// Chance that a probe which could reuse a valid entry recomputes it instead (the
    /// reference's 10 % refresh coin, drawn from the planner's own RandomSource on every
    /// probe). 0: always reuse a valid entry, and no draw at all (deterministic).
    double refresh_probability = 0.1;
    /// CompletionRequest::samples for completion models that sample.
    int completion_samples = 1;
    /// Evaluations allowed per decision; 0 = unlimited. Once spent, every completion not
    /// yet begun is cut to its heuristic (as at the depth limit) and nothing more is cached
    /// this decision: the nodes already open finish cheaply (a bounded overshoot, a few
    /// hundred evaluations on Taxi) and the decision still has an action.
    std::int64_t max_evaluations = 0;
    /// The reference's `infty`: inapplicable tasks score −infinity and the max starts there.
    double infinity = 1e6;
  };

  /// A value and the first primitive action of the plan behind it (kNoAction: nil).
  struct Evaluation {
    double value = 0.0;
    Action action = kNoAction;
  };
  static constexpr Action kNoAction = -1;

  MaxqOp(const D& domain, const Options& options, RandomSource& rng)
      : domain_(domain), options_(options), rng_(&rng) {
    if (options_.refresh_probability < 0.0 || options_.refresh_probability > 1.0)
      throw std::invalid_argument("maxq-op: refresh_probability must be in [0, 1]");
    if (options_.completion_samples < 1) throw std::invalid_argument("maxq-op: completion_samples must be ≥ 1");
    if (options_.max_evaluations < 0) throw std::invalid_argument("maxq-op: max_evaluations must be ≥ 0");
    request_.samples = options_.completion_samples;
    request_.rng = rng_;
    coin_ = options_.refresh_probability > 0.0;
    // uniform01() = m·2⁻⁵³ with m = next() >> 11, so uniform01() < r ⟺ m < ⌈r·2⁵³⌉ exactly.
    reuse_below_ = static_cast<std::uint64_t>(std::ceil((1.0 - options_.refresh_probability) * 0x1.0p53));
    const int n = domain_.num_tasks();
    depth_.assign(n, 0);
    caches_.resize(n);
    reset_caches();
  }

  /// EvaluateState(root, s, 0)'s action. Throws std::logic_error if the hierarchy yields
  /// no primitive action in s.
  Action decide(const State& s) {
    const Evaluation e = evaluate(domain_.root(), s);
    ++stats_.decisions;
    if (e.action == kNoAction) throw std::logic_error("maxq-op: the root task returned no primitive action");
    return e.action;
  }

  /// One search EvaluateState(task, s, d = 0), counted like a decision's (the cache is
  /// used and filled). Other planners (best-first) evaluate subtasks through this.
  Evaluation evaluate(TaskRef task, const State& s) {
    decision_start_ = stats_.evaluations;
    over_budget_ = false;
    return eval(task, s);
  }

  void new_episode() {}
  void clear() {
    reset_caches();
    stats_ = {};
  }
  PlannerStats stats() const { return stats_; }
  /// Evaluations of the last decide()/evaluate() call.
  std::int64_t last_evaluations() const { return stats_.evaluations - decision_start_; }
  const Options& options() const { return options_; }
  /// Entries held in the cache of the task with dense index `task_index`.
  std::size_t cache_size(int task_index) const { return caches_[task_index].size(); }
  /// The cached entry of (task, s) (depth TaskCache::kEmpty when there is none).
  const TaskCache::Entry& cache_entry(TaskRef task, const State& s) const {
    return caches_[domain_.task_index(task)].find(domain_.abstract_key(task, s));
  }

 private:
  // Every task's cache empty. With a key bound the tables become dense when the task first
  // stores (the bound is per task instance), otherwise they are hash tables.
  void reset_caches() {
    for (auto& c : caches_) {
      if constexpr (HasAbstractKeyBound<D>)
        c.make_dense(0);
      else
        c.make_hashed();
    }
  }

  void store(TaskCache& cache, TaskRef task, std::uint64_t key, int depth, const Evaluation& e) {
    if constexpr (HasAbstractKeyBound<D>) {
      if (cache.dense() && cache.dense_bound() == 0) {
        const std::uint64_t bound = domain_.abstract_key_bound(task);
        if (bound <= kMaxDenseKeys)
          cache.make_dense(bound);
        else
          cache.make_hashed();
      }
    }
    cache.offer(key, depth, e.value, e.action);
  }

  // EvaluateState checks 1–5, inline at every call site so that leaves, depth-limit
  // returns and cache hits cost no call; only an expansion (step 6) is a call.
  [[gnu::always_inline]] inline Evaluation eval(TaskRef task, const State& s) {
    ++stats_.evaluations;
    if (domain_.is_primitive(task)) {  // 1
      const Action a = domain_.primitive_action(task);
      return {domain_.reward(s, a), a};
    }
    const bool terminal = domain_.is_task_terminal(task, s);
    if (!terminal && !domain_.is_active(task, s)) return {-options_.infinity, kNoAction};  // 2
    if (terminal) return {0.0, kNoAction};                                                 // 3
    const int ti = domain_.task_index(task);
    return eval_composite(task, ti, domain_.max_depth(task), s);
  }

  // Checks 2–5 of a composite task whose index and D are known (the completion states of
  // one task all share them, so its loop skips those look-ups).
  [[gnu::always_inline]] inline Evaluation eval_composite(TaskRef task, int ti, int max_depth, const State& s) {
    const int depth = depth_[ti];
    if (depth >= max_depth) return {domain_.heuristic(task, s), kNoAction};  // 4
    // 5: the probe. The coin is drawn on every probe, hit or miss, as the reference does.
    const std::uint64_t key = domain_.abstract_key(task, s);
    const bool reuse = !coin_ || (rng_->next() >> 11) < reuse_below_;  // ⟺ uniform01() < 1 − p
    const TaskCache::Entry& e = caches_[ti].find(key);
    if (reuse && e.depth <= depth) {
      ++stats_.cache_hits;
      return {e.value, e.action};
    }
    return expand(task, ti, depth, key, s);
  }

  // Step 6: every child j (composite j already terminal in s skipped), v_j plus the
  // completion; the first strictly greatest wins. The children and terminal states live
  // on two shared stacks (this call's slice is popped on return): no allocation once warm.
  [[gnu::noinline]] Evaluation expand(TaskRef task, int ti, int depth, std::uint64_t key, const State& s) {
    const std::size_t child_begin = child_stack_.size();
    domain_.children(task, s, child_stack_);
    const std::size_t child_end = child_stack_.size();
    Evaluation best{-options_.infinity, kNoAction};
    for (std::size_t c = child_begin; c < child_end; ++c) {
      const TaskRef child = child_stack_[c];
      if (!domain_.is_primitive(child) && domain_.is_task_terminal(child, s)) continue;
      Evaluation v = eval(child, s);
      v.value += completion(task, ti, s, child);
      if (v.value > best.value) best = v;
    }
    child_stack_.resize(child_begin);
    if (!over_budget_) store(caches_[ti], task, key, depth, best);
    return best;
  }

  // EvaluateCompletion(i, s, child, d): Σ w(s') EvaluateState(i, s', d with d[i] + 1).
  double completion(TaskRef task, int ti, const State& s, TaskRef child) {
    const std::size_t begin = terminal_stack_.size();
    domain_.completion(task, s, child, request_, terminal_stack_);
    const std::size_t end = terminal_stack_.size();
    const int saved = depth_[ti];
    if (options_.max_evaluations > 0 && !over_budget_ &&
        stats_.evaluations - decision_start_ >= options_.max_evaluations)
      over_budget_ = true;
    const int max_depth = domain_.max_depth(task);
    depth_[ti] = over_budget_ ? max_depth : saved + 1;
    double sum = 0.0;
    for (std::size_t k = begin; k < end; ++k) {
      const Weighted<State> w = terminal_stack_[k];  // a copy: the stack may grow below
      // EvaluateState(task, s', d'): checks 1–3 here, 4–5 (and 6) in eval_composite.
      ++stats_.evaluations;
      const bool terminal = domain_.is_task_terminal(task, w.state);
      double v;
      if (!terminal && !domain_.is_active(task, w.state))
        v = -options_.infinity;
      else if (terminal)
        v = 0.0;
      else
        v = eval_composite(task, ti, max_depth, w.state).value;
      sum += w.weight * v;
    }
    depth_[ti] = saved;
    terminal_stack_.resize(begin);
    return sum;
  }

  static constexpr std::uint64_t kMaxDenseKeys = 1u << 20;

  const D& domain_;
  Options options_;
  RandomSource* rng_;
  CompletionRequest request_;
  std::vector<int> depth_;
  std::vector<TaskCache> caches_;
  std::vector<TaskRef> child_stack_;
  std::vector<Weighted<State>> terminal_stack_;
  bool coin_ = false;        // refresh_probability > 0: draw the coin on every probe
  std::uint64_t reuse_below_ = 0;  // reuse when next() >> 11 is below this (uniform01() < 1 − p)
  PlannerStats stats_;
  std::int64_t decision_start_ = 0;
  bool over_budget_ = false;
};

}  // namespace planner
