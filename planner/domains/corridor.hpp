// Corridor: a tiny fetch-and-deliver MDP with a MAXQ hierarchy, the second domain of the
// planner library, so that no planner leans on Taxi by accident. It differs from Taxi on
// purpose: one dimension instead of two, 4 actions instead of 6, a move model that stalls
// or slips *backwards* (Taxi only slips sideways), its own rewards and sites.
//
//   cells 0 .. length-1 in a row; `sites` are cells where the item can lie or be wanted
//   (default length 7, sites {0, 3, 6}); state (pos, item, goal): item is a site index or
//   kHeld (= number of sites); goal is a site index; terminal when item == goal.
//
//   Left/Right: intended direction with p_intended (0.7), no move with p_stay (0.2), the
//               opposite direction with the rest (0.1); a move off either end stays; −1.
//   Grab:       item not held and pos == site(item): item := held, −1; otherwise −5, no effect.
//   Drop:       held and pos == site(goal): item := goal, +10; otherwise −5, no effect.
//
// Hierarchy (kinds in tie-break order): Root → Fetch, Deliver; Fetch → Go(0..K−1), Grab;
// Deliver → Go(0..K−1), Drop; Go(t) → Left, Right. Fetch is active while the item is not
// held (terminal once held); Deliver is active while held (terminal once delivered); Go(t)
// is terminal at site t. Completion models as Taxi's (spec maxq-op.md §3.6): subtasks end
// in their goal state, Grab/Drop by their exact effect, moves inside Go by the exact three
// outcomes — or, with sample_moves, by `request.samples` draws (the sampled completion path).
// H is the deterministic shortest-path value, an upper bound on V* (upper_bound(s) exposes
// it for LRTDP).
#pragma once
#include <cstdint>
#include <vector>

#include "planner/domain.hpp"
#include "planner/random_source.hpp"

namespace planner {

class Corridor {
 public:
  struct State {
    int pos = 0;
    int item = 0;  ///< a site index, or held() when carried
    int goal = 0;  ///< a site index
    friend bool operator==(const State&, const State&) = default;
  };

  struct Config {
    int length = 7;
    std::vector<int> sites = {0, 3, 6};
    double p_intended = 0.7;
    double p_stay = 0.2;  ///< the opposite direction gets 1 − p_intended − p_stay
    int go_depth = 10;    ///< D[Go(t)]; D[Root] = D[Fetch] = D[Deliver] = 2
    bool sample_moves = false;  ///< completion of a move inside Go: sampled instead of enumerated
    int max_steps = 100;        ///< episode cap
  };

  enum Kind : int { kRoot = 0, kFetch, kDeliver, kGo, kLeft, kRight, kGrab, kDrop };
  enum Act : int { kActLeft = 0, kActRight, kActGrab, kActDrop };

  Corridor();
  /// Throws std::invalid_argument naming the field when the configuration is unusable.
  explicit Corridor(Config config);

  const Config& config() const { return config_; }
  int max_steps() const { return config_.max_steps; }
  int num_sites() const { return static_cast<int>(config_.sites.size()); }
  int held() const { return num_sites(); }
  int site(int index) const { return config_.sites[static_cast<std::size_t>(index)]; }

  // --- FlatDomain ---
  int num_actions() const { return 4; }
  bool is_terminal(const State& s) const { return s.item == s.goal; }
  double reward(const State& s, Action a) const;
  void successors(const State& s, Action a, std::vector<Outcome<State>>& out) const;
  Outcome<State> sample(const State& s, Action a, RandomSource& rng) const;
  std::uint64_t state_key(const State& s) const { return static_cast<std::uint64_t>(state_index(s)); }

  // --- EnumerableDomain ---
  int num_states() const { return config_.length * (num_sites() + 1) * num_sites(); }
  int state_index(const State& s) const { return (s.pos * (num_sites() + 1) + s.item) * num_sites() + s.goal; }
  State state_at(int index) const;

  // --- HierarchicalDomain ---
  TaskRef root() const { return {kRoot, 0}; }
  int num_tasks() const { return 3 + num_sites() + 4; }
  int task_index(TaskRef t) const;
  bool is_primitive(TaskRef t) const { return t.kind >= kLeft; }
  Action primitive_action(TaskRef t) const { return t.kind - kLeft; }
  bool is_active(TaskRef t, const State& s) const;
  bool is_task_terminal(TaskRef t, const State& s) const;
  void children(TaskRef t, const State& s, std::vector<TaskRef>& out) const;
  void completion(TaskRef parent, const State& s, TaskRef child, const CompletionRequest& request,
                  std::vector<Weighted<State>>& out) const;
  double heuristic(TaskRef t, const State& s) const;
  int max_depth(TaskRef t) const;
  std::uint64_t abstract_key(TaskRef t, const State& s) const;
  /// Every abstract key is a state index, so below num_states() (dense per-task tables).
  std::uint64_t abstract_key_bound(TaskRef) const { return static_cast<std::uint64_t>(num_states()); }

  /// An admissible bound for LRTDP: V*(s) ≤ upper_bound(s) (0 in terminal states).
  double upper_bound(const State& s) const { return is_terminal(s) ? 0.0 : heuristic(root(), s); }

  // --- episodes ---
  /// Uniform over every cell × (item site ≠ goal site), by rejection (as Taxi draws).
  State sample_start(RandomSource& rng) const;
  /// Every state sample_start can return (each equally likely).
  std::vector<State> start_states() const;

 private:
  int moved(int pos, int dir) const;  ///< dir −1 / +1, clamped at the ends
  /// The three move outcomes of a (intended, stay, opposite) with their probabilities.
  void move_outcomes(const State& s, Action a, State next[3], double p[3]) const;

  Config config_;
};

}  // namespace planner
