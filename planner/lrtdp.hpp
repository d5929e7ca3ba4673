// LRTDP, labelled real-time dynamic programming (Bonet & Geffner, ICAPS 2003), over any
// FlatDomain, maximising expected reward.
//
// Values V(s) start at an admissible heuristic h(s) ≥ V*(s). A trial starts at the current
// state and follows the greedy action — argmax_a Q(s,a), Q(s,a) = R(s,a) + γ Σ P(s'|s,a) V(s'),
// ties to the lowest action id — doing the Bellman update V(s) := max_a Q(s,a) in every state
// it visits and sampling the successor from the planner's own stream, until it reaches a
// state labelled solved (terminal states are) or `max_trial_depth` steps. It then calls
// checkSolved on the visited states in reverse order, stopping at the first that fails:
// checkSolved(s) explores the greedy envelope of s through unsolved states; if every state
// in it has residual |V − max_a Q| ≤ ε they are all labelled solved, otherwise they are all
// updated (in reverse discovery order). A decision runs trials until the current state is
// solved or `trials` trials are spent, then takes the greedy action.
//
// The heuristic: Options::heuristic when set; otherwise the domain's `upper_bound(s)` when it
// has one (the tiny Corridor does; Taxi gets one from planner/domains/taxi_bound.hpp);
// otherwise the constant Options::initial_value (admissible only if it bounds V*).
// Values and labels live in a table keyed by state_key; Options::memory says how long.
#pragma once
#include <cmath>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "planner/domain.hpp"
#include "planner/planner.hpp"
#include "planner/random_source.hpp"

namespace planner {

/// A domain that offers an admissible bound V*(s) ≤ upper_bound(s) for LRTDP.
template <class D>
concept HasUpperBound = requires(const D& d, const typename D::State& s) {
  { d.upper_bound(s) } -> std::convertible_to<double>;
};

template <FlatDomain D>
class Lrtdp {
 public:
  using State = typename D::State;

  enum class Memory {
    kForever,   ///< values and labels survive decisions and episodes (clear() empties them)
    kEpisode,   ///< emptied by new_episode()
    kDecision,  ///< emptied at every decision
  };

  struct Options {
    int trials = 1000;            ///< trials per decision at most (fewer once the state is solved)
    double epsilon = 1e-3;        ///< residual below which a state may be labelled solved
    double gamma = 1.0;           ///< discount (Taxi: undiscounted)
    int max_trial_depth = 1000;   ///< a trial stops after this many steps
    Memory memory = Memory::kForever;
    std::function<double(const State&)> heuristic;  ///< h(s); empty: upper_bound(s) or initial_value
    double initial_value = 0.0;
  };

  Lrtdp(const D& domain, const Options& options, RandomSource& rng)
      : domain_(&domain), options_(options), rng_(&rng) {}

  Action decide(const State& s) {
    ++stats_.decisions;
    if (options_.memory == Memory::kDecision) table_.clear();
    for (int t = 0; t < options_.trials && !solved(s); ++t) trial(s);
    last_solved_ = solved(s);
    return greedy(s).action;
  }

  void new_episode() {
    if (options_.memory != Memory::kForever) table_.clear();
  }

  void clear() {
    table_.clear();
    stats_ = {};
  }

  PlannerStats stats() const { return stats_; }
  const Options& options() const { return options_; }

  // --- inspection ---
  /// V(s) as the table holds it (the heuristic when s was never touched).
  double value(const State& s) const {
    const auto it = table_.find(domain_->state_key(s));
    return it != table_.end() ? it->second.value : h(s);
  }
  bool solved(const State& s) const {
    if (domain_->is_terminal(s)) return true;
    const auto it = table_.find(domain_->state_key(s));
    return it != table_.end() && it->second.solved;
  }
  /// Whether the last decision's state was solved when it chose.
  bool last_decision_solved() const { return last_solved_; }
  std::size_t table_size() const { return table_.size(); }
  /// The initial value LRTDP gives s.
  double h(const State& s) const {
    if (domain_->is_terminal(s)) return 0.0;
    if (options_.heuristic) return options_.heuristic(s);
    if constexpr (HasUpperBound<D>) {
      return domain_->upper_bound(s);
    } else {
      return options_.initial_value;
    }
  }

  /// The greedy action of s (ties to the lowest id) and its Q.
  struct Greedy {
    Action action = 0;
    double q = 0.0;
  };
  Greedy greedy(const State& s) {
    ++stats_.evaluations;
    Greedy best{0, -HUGE_VAL};
    for (Action a = 0; a < domain_->num_actions(); ++a) {
      const double q = q_value(s, a);
      if (q > best.q) best = {a, q};
    }
    return best;
  }

 private:
  struct Entry {
    double value = 0.0;
    bool solved = false;
  };

  double q_value(const State& s, Action a) {
    outcomes_.clear();
    domain_->successors(s, a, outcomes_);
    double q = domain_->reward(s, a);
    double future = 0.0;
    for (const auto& o : outcomes_) future += o.probability * value(o.next);
    return q + options_.gamma * future;
  }

  Entry& entry(const State& s) {
    const auto [it, inserted] = table_.try_emplace(domain_->state_key(s));
    if (inserted) {
      it->second.value = h(s);
      it->second.solved = domain_->is_terminal(s);
    } else {
      ++stats_.cache_hits;
    }
    return it->second;
  }

  /// Bellman update of s; returns the greedy action.
  Action update(const State& s) {
    const Greedy g = greedy(s);
    entry(s).value = g.q;
    return g.action;
  }

  void trial(const State& start) {
    ++stats_.simulations;
    visited_.clear();
    State x = start;
    for (int depth = 0; !solved(x); ++depth) {
      visited_.push_back(x);
      if (depth >= options_.max_trial_depth) break;
      const Action a = update(x);
      x = domain_->sample(x, a, *rng_).next;
    }
    while (!visited_.empty()) {
      const State y = visited_.back();
      visited_.pop_back();
      if (!check_solved(y)) break;
    }
  }

  bool check_solved(const State& s) {
    bool rv = true;
    std::vector<State> open, closed;
    std::unordered_set<std::uint64_t> seen;  // membership of open ∪ closed (never iterated)
    if (!solved(s)) {
      open.push_back(s);
      seen.insert(domain_->state_key(s));
    }
    std::vector<Outcome<State>> next;
    while (!open.empty()) {
      const State x = open.back();
      open.pop_back();
      closed.push_back(x);
      const Greedy g = greedy(x);
      if (std::fabs(value(x) - g.q) > options_.epsilon) {
        rv = false;
        continue;
      }
      next.clear();
      domain_->successors(x, g.action, next);
      for (const auto& o : next)
        if (!solved(o.next) && seen.insert(domain_->state_key(o.next)).second) open.push_back(o.next);
    }
    if (rv) {
      for (const State& x : closed) entry(x).solved = true;
    } else {
      while (!closed.empty()) {
        update(closed.back());
        closed.pop_back();
      }
    }
    return rv;
  }

  const D* domain_;
  Options options_;
  RandomSource* rng_;
  std::unordered_map<std::uint64_t, Entry> table_;
  std::vector<Outcome<State>> outcomes_;
  std::vector<State> visited_;
  PlannerStats stats_;
  bool last_solved_ = false;
};

}  // namespace planner
