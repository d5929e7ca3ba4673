// UCT (Kocsis & Szepesvári 2006) over any FlatDomain, as the MAXQ-OP reference release
// builds it (spec maxq-op.md §6.1), with the switches that turn it into a correct search.
//
// One decision runs `simulations` simulations from the current state. A simulation walks
// the tree by UCB1 — Q(s,a) + c·sqrt(2 ln N(s) / N(s,a)), an unvisited action scoring
// `unvisited_bonus`, ties broken uniformly from the planner's stream — samples each step
// from the domain, and stops when the state is terminal or the depth exceeds
// `depth_limit` (the root is depth 0, so at most depth_limit + 1 steps). The first state not
// in the table is added with N(s) = 1 and valued by a uniform-random rollout to the same
// depth limit. Backups: v = r + γ·v_child, folded in as Q ← Q + (v − Q)/(N(s,a) + 1).
// The action taken is argmax Q(s0, a) over visited actions (c = 0), ties uniform.
//
// The tables Q(s,a), N(s), N(s,a) are transposition tables keyed by state_key (and by the
// depth below the root with `key_by_depth`). reference() is the release's setting: keyed by
// state only, kept forever, N(root) := 1 each decision, c = 10, rollouts returning the
// *undiscounted* sum. It never delivers in Taxi: a uniform rollout there scores about −4 a
// step (a third of its actions are illegal Pickup/Putdown at −10), so an action's first
// rollout lands around −80 ± 20, while every expansion replaces rollout steps by tree steps
// near −1; the first action to be expanded keeps looking better, and c = 10 (UCB1's
// constant for payoffs in [0, 1]) cannot pull the search off it: the tree locks onto one
// action per state and the taxi oscillates. corrected() changes that one constant: c on
// the scale of the returns (100), everything else as the reference; with the tables kept
// across episodes (the paper's protocol) it delivers and scores near the paper's −23.
// Every switch is independent, so the reference stays reachable.
#pragma once
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "planner/domain.hpp"
#include "planner/planner.hpp"
#include "planner/random_source.hpp"

namespace planner {

struct UctOptions {
  /// How long the tables live.
  enum class Tables {
    kForever,   ///< across decisions and episodes (the reference); only clear() empties them
    kEpisode,   ///< emptied by new_episode()
    kDecision,  ///< emptied at every decision (a fresh tree per decision)
  };
  int simulations = 1024;     ///< per decision (reference 2^10)
  double gamma = 0.95;        ///< discount of the backups (reference 0.95)
  int depth_limit = 20;       ///< stop when depth > depth_limit; reference 1/(1−γ) = 20
  double exploration = 10.0;  ///< c of UCB1 (reference 10)
  double unvisited_bonus = 1e6;
  Tables tables = Tables::kForever;
  bool reset_root_count = true;      ///< N(root) := 1 at each decision (reference), Q and N(s,a) kept
  bool discounted_rollout = false;   ///< false: the rollout returns Σ r (reference); true: Σ γ^i r_i
  bool key_by_depth = false;         ///< nodes keyed by (state, depth below the decision's root)
  int rollout_steps = -1;            ///< at most this many rollout steps (−1: to the depth limit; 0: leaf value 0)

  /// The reference release's setting (spec §6.1).
  static UctOptions reference() { return UctOptions{}; }
  /// A correct UCT at the reference's budget, discount, depth, rollout and tables: only the
  /// exploration constant differs, on the scale of the returns (they span about −210 .. +20
  /// in Taxi) instead of UCB1's [0, 1] payoffs. It is the one switch that decides delivery
  /// (the README's Taxi section has the measurements behind each switch; discounting the
  /// rollout as well also delivers, at a lower return).
  static UctOptions corrected() {
    UctOptions o;
    o.exploration = 100.0;
    return o;
  }
};

template <FlatDomain D>
class Uct {
 public:
  using State = typename D::State;
  using Options = UctOptions;

  Uct(const D& domain, const Options& options, RandomSource& rng)
      : domain_(&domain), options_(options), rng_(&rng), num_actions_(domain.num_actions()) {}

  Action decide(const State& s) {
    ++stats_.decisions;
    if (options_.tables == Options::Tables::kDecision) clear_tables();
    const int root = node(s, 0);
    if (options_.reset_root_count) counts_[static_cast<std::size_t>(root)] = 1;
    for (int i = 0; i < options_.simulations; ++i) {
      ++stats_.simulations;
      simulate(s, 0);
    }
    return best_action(node_index(s, 0), 0.0);
  }

  void new_episode() {
    if (options_.tables != Options::Tables::kForever) clear_tables();
  }

  void clear() {
    clear_tables();
    stats_ = {};
  }

  PlannerStats stats() const { return stats_; }
  const Options& options() const { return options_; }

  // --- inspection, for tests and reports ---
  /// Number of nodes in the table.
  std::size_t table_size() const { return index_.size(); }
  /// Q(s,a), N(s,a), N(s) of the node of s at `depth` (depth ignored unless key_by_depth);
  /// −1 counts when s has no node.
  double q(const State& s, Action a, int depth = 0) const {
    const int n = node_index(s, depth);
    return n < 0 ? 0.0 : q_[slot(n, a)];
  }
  std::int64_t visits(const State& s, Action a, int depth = 0) const {
    const int n = node_index(s, depth);
    return n < 0 ? -1 : n_sa_[slot(n, a)];
  }
  std::int64_t state_visits(const State& s, int depth = 0) const {
    const int n = node_index(s, depth);
    return n < 0 ? -1 : counts_[static_cast<std::size_t>(n)];
  }
  /// The undiscounted or discounted (per options) return of one uniform-random rollout from
  /// s at `depth`, drawn from the planner's stream: exposed so tests can check the scale.
  double rollout(State s, int depth) {
    double total = 0.0;
    double discount = 1.0;
    for (int step = 0; step != options_.rollout_steps && !domain_->is_terminal(s) && depth <= options_.depth_limit;
         ++step) {
      const Action a = uniform_index(num_actions_);
      const Outcome<State> o = domain_->sample(s, a, *rng_);
      ++stats_.evaluations;
      total += discount * o.reward;
      if (options_.discounted_rollout) discount *= options_.gamma;
      s = o.next;
      ++depth;
    }
    return total;
  }

 private:
  struct Key {
    std::uint64_t state;
    int depth;
    friend bool operator==(const Key&, const Key&) = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = k.state * 0x9E3779B97F4A7C15ull ^ (static_cast<std::uint64_t>(k.depth) + 0x632BE59BD9B4E019ull);
      h ^= h >> 29;
      return static_cast<std::size_t>(h * 0xBF58476D1CE4E5B9ull);
    }
  };

  std::size_t slot(int n, Action a) const {
    return static_cast<std::size_t>(n) * static_cast<std::size_t>(num_actions_) + static_cast<std::size_t>(a);
  }
  Key key(const State& s, int depth) const { return {domain_->state_key(s), options_.key_by_depth ? depth : 0}; }
  int node_index(const State& s, int depth) const {
    const auto it = index_.find(key(s, depth));
    return it == index_.end() ? -1 : it->second;
  }
  /// The node of s, created with N(s) = 1 when missing.
  int node(const State& s, int depth) {
    const auto [it, inserted] = index_.try_emplace(key(s, depth), static_cast<int>(counts_.size()));
    if (inserted) {
      counts_.push_back(1);
      q_.insert(q_.end(), static_cast<std::size_t>(num_actions_), 0.0);
      n_sa_.insert(n_sa_.end(), static_cast<std::size_t>(num_actions_), 0);
    }
    return it->second;
  }
  void clear_tables() {
    index_.clear();
    counts_.clear();
    q_.clear();
    n_sa_.clear();
  }

  int uniform_index(int n) {
    const int k = static_cast<int>(rng_->uniform01() * n);
    return k < n ? k : n - 1;
  }

  /// argmax over actions of Q + c·sqrt(2 ln N / n) (unvisited: bonus), ties uniform. With
  /// c == 0 (the final choice) only visited actions compete, unless none is.
  Action best_action(int n, double c) {
    const double log_n = std::log(static_cast<double>(counts_[static_cast<std::size_t>(n)]));
    bool any_visited = false;
    for (Action a = 0; a < num_actions_; ++a) any_visited |= n_sa_[slot(n, a)] > 0;
    const bool final_choice = c == 0.0 && any_visited;
    double best = -HUGE_VAL;
    int ties = 0;
    Action chosen = 0;
    for (Action a = 0; a < num_actions_; ++a) {
      const std::int64_t na = n_sa_[slot(n, a)];
      double value;
      if (na == 0) {
        if (final_choice) continue;
        value = options_.unvisited_bonus;
      } else {
        value = q_[slot(n, a)] + c * std::sqrt(2.0 * log_n / static_cast<double>(na));
      }
      if (value > best) {
        best = value;
        chosen = a;
        ties = 1;
      } else if (value == best) {
        ++ties;
      }
    }
    if (ties > 1) {
      // The k-th of the tied actions, k uniform.
      int k = uniform_index(ties);
      for (Action a = 0; a < num_actions_; ++a) {
        const std::int64_t na = n_sa_[slot(n, a)];
        if (final_choice && na == 0) continue;
        const double value = na == 0 ? options_.unvisited_bonus
                                     : q_[slot(n, a)] + c * std::sqrt(2.0 * log_n / static_cast<double>(na));
        if (value == best && k-- == 0) return a;
      }
    }
    return chosen;
  }

  /// One simulation from s at `depth`; returns its value from s.
  double simulate(const State& s, int depth) {
    if (domain_->is_terminal(s) || depth > options_.depth_limit) return 0.0;
    const int n = node_index(s, depth);  // node indices stay valid while the table grows
    if (n < 0) {
      node(s, depth);
      return rollout(s, depth);
    }
    ++stats_.cache_hits;
    const Action a = best_action(n, options_.exploration);
    const Outcome<State> o = domain_->sample(s, a, *rng_);
    ++stats_.evaluations;
    const double v = o.reward + options_.gamma * simulate(o.next, depth + 1);
    const std::size_t k = slot(n, a);
    q_[k] += (v - q_[k]) / static_cast<double>(n_sa_[k] + 1);
    ++n_sa_[k];
    ++counts_[static_cast<std::size_t>(n)];
    return v;
  }

  const D* domain_;
  Options options_;
  RandomSource* rng_;
  int num_actions_;
  std::unordered_map<Key, int, KeyHash> index_;
  std::vector<std::int64_t> counts_;  ///< N(s) per node
  std::vector<double> q_;             ///< Q(s,a), num_actions per node
  std::vector<std::int64_t> n_sa_;    ///< N(s,a)
  PlannerStats stats_;
};

}  // namespace planner
