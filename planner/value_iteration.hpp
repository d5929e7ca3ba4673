// Exact value iteration on any EnumerableDomain (undiscounted, γ = 1: every domain here is
// episodic with a proper optimal policy), the optimal-action sets it implies, and the
// policy that plays them (the "upper bound" row of the Taxi table and the oracle the
// MAXQ-OP tests check every decision against).
//
//   V*(s) = 0 if s is terminal, else max_a Q*(s, a);  Q*(s, a) = R(s, a) + Σ P(s'|s,a) V*(s')
//
// Gauss–Seidel sweeps in state-index order from V = 0 until no value moves by more than
// `tolerance`; a domain whose sweeps do not settle (no proper policy) is an error.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/domain.hpp"
#include "planner/planner.hpp"

namespace planner {

struct ValueIterationOptions {
  double tolerance = 1e-12;  ///< stop when the largest change of a sweep is below this
  int max_sweeps = 1'000'000;
  double tie_epsilon = 1e-9;  ///< a is optimal in s when Q*(s, a) ≥ V*(s) − tie_epsilon
};

class OptimalValues;
/// Solves D exactly (to `options.tolerance`). Throws std::runtime_error when the sweeps do
/// not converge within options.max_sweeps.
template <class D>
OptimalValues solve_values(const D& domain, const ValueIterationOptions& options = {});

/// V*, Q* and the optimal actions of every state of one domain.
class OptimalValues {
 public:
  OptimalValues(int num_states, int num_actions, double tie_epsilon)
      : num_actions_(num_actions), tie_epsilon_(tie_epsilon), v_(num_states, 0.0),
        q_(static_cast<std::size_t>(num_states) * num_actions, 0.0), terminal_(num_states, 0) {}

  int num_states() const { return static_cast<int>(v_.size()); }
  int num_actions() const { return num_actions_; }
  double value(int state_index) const { return v_[state_index]; }
  /// Q*(s, a); 0 for a terminal s.
  double q(int state_index, Action a) const { return q_[static_cast<std::size_t>(state_index) * num_actions_ + a]; }
  bool terminal(int state_index) const { return terminal_[state_index] != 0; }
  /// Q*(s, a) ≥ V*(s) − tie_epsilon (every action is "optimal" in a terminal state).
  bool is_optimal(int state_index, Action a) const {
    return terminal(state_index) || q(state_index, a) >= v_[state_index] - tie_epsilon_;
  }
  /// The optimal actions of s in increasing id order.
  std::vector<Action> optimal_actions(int state_index) const {
    std::vector<Action> out;
    for (Action a = 0; a < num_actions_; ++a)
      if (is_optimal(state_index, a)) out.push_back(a);
    return out;
  }
  /// The lowest-id optimal action of s.
  Action best_action(int state_index) const {
    for (Action a = 0; a < num_actions_; ++a)
      if (is_optimal(state_index, a)) return a;
    return 0;
  }
  int sweeps() const { return sweeps_; }
  double residual() const { return residual_; }

 private:
  template <class D>
  friend OptimalValues solve_values(const D&, const ValueIterationOptions&);
  int num_actions_;
  double tie_epsilon_;
  std::vector<double> v_, q_;
  std::vector<std::uint8_t> terminal_;
  int sweeps_ = 0;
  double residual_ = 0.0;
};

template <class D>
OptimalValues solve_values(const D& domain, const ValueIterationOptions& options) {
  static_assert(EnumerableDomain<D>, "value iteration needs an EnumerableDomain");
  using State = typename D::State;
  const int n = domain.num_states(), na = domain.num_actions();
  OptimalValues out(n, na, options.tie_epsilon);
  // The model once: per (state, action) its reward and outcome range.
  struct Edge {
    int next;
    double probability;
  };
  std::vector<Edge> edges;
  std::vector<std::size_t> begin(static_cast<std::size_t>(n) * na + 1, 0);
  std::vector<double> reward(static_cast<std::size_t>(n) * na, 0.0);
  std::vector<Outcome<State>> outcomes;
  for (int i = 0; i < n; ++i) {
    const State s = domain.state_at(i);
    out.terminal_[i] = domain.is_terminal(s) ? 1 : 0;
    for (Action a = 0; a < na; ++a) {
      const std::size_t k = static_cast<std::size_t>(i) * na + a;
      begin[k] = edges.size();
      if (out.terminal_[i]) continue;
      reward[k] = domain.reward(s, a);
      outcomes.clear();
      domain.successors(s, a, outcomes);
      for (const auto& o : outcomes) edges.push_back({domain.state_index(o.next), o.probability});
    }
  }
  begin.back() = edges.size();
  auto backup = [&](std::size_t k) {
    double q = reward[k];
    for (std::size_t e = begin[k]; e < begin[k + 1]; ++e) q += edges[e].probability * out.v_[edges[e].next];
    return q;
  };
  for (int sweep = 1;; ++sweep) {
    double change = 0.0;
    for (int i = 0; i < n; ++i) {
      if (out.terminal_[i]) continue;
      double best = -INFINITY;
      for (Action a = 0; a < na; ++a) best = std::max(best, backup(static_cast<std::size_t>(i) * na + a));
      change = std::max(change, std::abs(best - out.v_[i]));
      out.v_[i] = best;
    }
    out.sweeps_ = sweep;
    out.residual_ = change;
    if (change < options.tolerance) break;
    if (sweep >= options.max_sweeps)
      throw std::runtime_error("value iteration: no convergence after " + std::to_string(sweep) +
                               " sweeps (largest change " + std::to_string(change) + "); has the domain a proper policy?");
  }
  for (int i = 0; i < n; ++i)
    for (Action a = 0; a < na; ++a) {
      const std::size_t k = static_cast<std::size_t>(i) * na + a;
      out.q_[k] = out.terminal_[i] ? 0.0 : backup(k);
    }
  return out;
}

/// The optimal policy as a planner: the lowest-id action among the optimal ones.
template <class D>
class OptimalPolicy {
 public:
  using State = typename D::State;
  struct Options {
    ValueIterationOptions value_iteration;
  };

  /// Solves the domain (rng is not used: the policy is deterministic).
  OptimalPolicy(const D& domain, const Options& options, RandomSource&)
      : domain_(&domain), values_(std::make_shared<const OptimalValues>(solve_values(domain, options.value_iteration))) {}
  /// Plays already solved values (several policies, or a policy and a test, share one solve).
  OptimalPolicy(const D& domain, std::shared_ptr<const OptimalValues> values) : domain_(&domain), values_(std::move(values)) {}

  Action decide(const State& s) {
    ++stats_.decisions;
    ++stats_.evaluations;
    return values_->best_action(domain_->state_index(s));
  }
  void new_episode() {}
  void clear() { stats_ = {}; }
  PlannerStats stats() const { return stats_; }
  const OptimalValues& values() const { return *values_; }

 private:
  const D* domain_;
  std::shared_ptr<const OptimalValues> values_;
  PlannerStats stats_;
};

}  // namespace planner
