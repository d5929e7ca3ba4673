// The best-first variant of MAXQ-OP (WrightEagle; Zhang & Chen 2013; spec
// wrighteagle-agents.md §4, §9, §10.2) over the same HierarchicalDomain interface.
//
// Where MAXQ-OP expands a task's completion depth-first to the limit D[i], this planner
// grows the completion tree of a *behaviour* task (one whose children include a composite
// task) best-first:
//
//   node      a state s' inside task i, reached from the search root by a chain of
//             children and their completion outcomes; it carries g (the summed child
//             values along the chain) and its value v, first the heuristic reward H(i, s')
//             (0 if s' ∈ G_i, −∞ if i is inapplicable in s')
//   open list the unexpanded nodes ordered by g + v, highest first (ties: older first)
//   expand    pop the best node; for each child j (composite j with s' ∈ G_j skipped):
//             Q_j = V(j, s') + Σ w(s'') v(s'') over j's completion outcomes s'', which
//             become new nodes; the node's heuristic reward is replaced by max_j Q_j
//             (first strictly greatest), and the change is backed up to the root
//   limits    MaxSearchNode expansions per search; MaxSearchStep chain length (a node
//             that many completion steps from the root is a leaf and keeps H)
//
// V(j, s') of a child: R for a primitive; a nested best-first search for a behaviour
// task (memoised within the decision); and for a *skill* task (every child primitive,
// e.g. Taxi's Nav(t)) the MAXQ-OP recursion with its persistent cache, since a skill's
// tree is an expectimax over primitive outcomes that best-first node limits would cut
// far too short. The decision is the first primitive action of the
// best chain at the root.
//
// On Taxi: Root and Get/Put are searched best-first (MaxSearchStep defaults to the
// domain's D[i] = 2), Nav(t) by MAXQ-OP with D = 15; with the default MaxSearchNode
// every node of those small trees is expanded, so it plays as MAXQ-OP does.
#pragma once
#include <algorithm>
#include <cstdint>
#include <memory>
#include <queue>
#include <unordered_map>
#include <utility>
#include <stdexcept>
#include <vector>

#include "planner/domain.hpp"
#include "planner/maxq_op.hpp"
#include "planner/planner.hpp"

namespace planner {

template <class D>
class BestFirst {
  static_assert(HierarchicalDomain<D>, "best-first MAXQ-OP needs a HierarchicalDomain");

 public:
  using State = typename D::State;
  using Skill = MaxqOp<D>;
  using Evaluation = typename Skill::Evaluation;
  static constexpr Action kNoAction = Skill::kNoAction;

  struct Options {
    /// MaxSearchNode: node expansions allowed in one best-first search.
    int max_search_node = 256;
    /// MaxSearchStep: completion steps from the search root to a leaf; 0 = the domain's
    /// D[i] of the searched task.
    int max_search_step = 0;
    /// The MAXQ-OP evaluation of skill tasks (samples, budget, refresh coin). The coin is
    /// off by default: a skill is evaluated afresh from d = 0 several times per decision,
    /// and on Taxi a 10 % refresh there costs ~45× the evaluations for the same actions.
    typename Skill::Options skill = deterministic_skill();
  };
  static typename Skill::Options deterministic_skill() {
    typename Skill::Options o;
    o.refresh_probability = 0.0;
    return o;
  }

  BestFirst(const D& domain, const Options& options, RandomSource& rng)
      : domain_(domain), options_(options), skill_(domain, options.skill, rng) {
    if (options_.max_search_node < 1) throw std::invalid_argument("best-first: max_search_node must be ≥ 1");
    if (options_.max_search_step < 0) throw std::invalid_argument("best-first: max_search_step must be ≥ 0");
    request_.samples = options.skill.completion_samples;
    request_.rng = &rng;
  }

  Action decide(const State& s) {
    memo_.clear();
    const Evaluation e = evaluate_task(domain_.root(), s, 0);
    ++decisions_;
    if (e.action == kNoAction) throw std::logic_error("best-first: the root task returned no primitive action");
    return e.action;
  }
  void new_episode() { skill_.new_episode(); }
  void clear() {
    skill_.clear();
    decisions_ = 0;
    nodes_ = 0;
    expansions_ = 0;
  }
  /// evaluations: the skills' EvaluateState entries plus the search nodes created.
  PlannerStats stats() const {
    PlannerStats st = skill_.stats();
    st.decisions = decisions_;
    st.evaluations += nodes_;
    return st;
  }
  /// Node expansions since construction or clear() (MaxSearchNode counts these per search).
  std::int64_t expansions() const { return expansions_; }
  const Options& options() const { return options_; }

  /// The children valued at the root node of the last search at nesting `level` (0: the
  /// task given to decide/evaluate; 1: the behaviour searched inside its first expansion,
  /// and so on): each child's first primitive action and its Q, in the domain's order.
  /// For explanations (which alternatives came close); empty when there was none.
  std::vector<std::pair<Action, double>> root_choices(int level) const {
    std::vector<std::pair<Action, double>> out;
    if (level < 0 || level >= static_cast<int>(searches_.size())) return out;
    const Search& sr = *searches_[static_cast<std::size_t>(level)];
    if (sr.nodes.empty()) return out;
    const Node& root = sr.nodes[0];
    for (int c = root.first_choice; c >= 0 && c < root.first_choice + root.num_choices; ++c)
      out.emplace_back(sr.choices[static_cast<std::size_t>(c)].action, sr.choices[static_cast<std::size_t>(c)].q);
    return out;
  }

  /// V(task, s) as this planner computes it (a search for a behaviour task, MAXQ-OP for a
  /// skill, R for a primitive).
  Evaluation evaluate(TaskRef task, const State& s) {
    memo_.clear();
    return evaluate_task(task, s, 0);
  }

 private:
  struct Node {
    State state;
    double g = 0.0;      // summed child values from the root to here
    double value = 0.0;  // H first; max_j Q_j once expanded
    int step = 0;        // completion steps from the root
    int parent = -1;     // the choice (AND) index this node is an outcome of
    int first_choice = -1, num_choices = 0;
    int best_choice = -1;
  };
  struct Choice {  // child j at a node: Q_j = immediate + Σ weight · value(outcome)
    int node = -1;
    double immediate = 0.0;
    Action action = kNoAction;
    int first_outcome = 0, num_outcomes = 0;
    double q = 0.0;
  };
  struct Link {
    int node;
    double weight;
  };
  struct Open {
    double priority;
    std::int64_t order;
    int node;
    bool operator<(const Open& o) const {  // max-heap on priority; earlier first on ties
      return priority < o.priority || (priority == o.priority && order > o.order);
    }
  };
  struct Search {  // one search's storage, reused by every search at this nesting level
    std::vector<Node> nodes;
    std::vector<Choice> choices;
    std::vector<Link> links;
    std::vector<Open> open;
    std::vector<TaskRef> children;
    std::vector<Weighted<State>> terminal;
  };
  // The memo of behaviour values within one decision: (task index, abstract key) → value.
  struct MemoKey {
    int task_index;
    std::uint64_t key;
    bool operator==(const MemoKey&) const = default;
  };
  struct MemoHash {
    std::size_t operator()(const MemoKey& k) const {
      std::uint64_t h = k.key ^ (static_cast<std::uint64_t>(k.task_index) * 0x9e3779b97f4a7c15ull);
      h ^= h >> 33;
      h *= 0xff51afd7ed558ccdull;
      h ^= h >> 33;
      return static_cast<std::size_t>(h);
    }
  };

  bool is_behaviour(TaskRef task, const State& s, std::vector<TaskRef>& scratch) const {
    scratch.clear();
    domain_.children(task, s, scratch);
    for (const TaskRef& c : scratch)
      if (!domain_.is_primitive(c)) return true;
    return false;
  }

  Evaluation evaluate_task(TaskRef task, const State& s, int level) {
    if (domain_.is_primitive(task)) {
      const Action a = domain_.primitive_action(task);
      return {domain_.reward(s, a), a};
    }
    const double inf = options_.skill.infinity;
    const bool terminal = domain_.is_task_terminal(task, s);
    if (!terminal && !domain_.is_active(task, s)) return {-inf, kNoAction};
    if (terminal) return {0.0, kNoAction};
    Search& sr = search(level);
    if (!is_behaviour(task, s, sr.children)) return skill_.evaluate(task, s);
    const int ti = domain_.task_index(task);
    const std::uint64_t key = domain_.abstract_key(task, s);
    if (const auto it = memo_.find({ti, key}); it != memo_.end()) return it->second;
    const Evaluation e = best_first(task, s, level);
    memo_.emplace(MemoKey{ti, key}, e);
    return e;
  }

  // A fresh node for state s' of task i at `step`, its value the heuristic reward; pushed
  // on the open list when it can still be expanded.
  int add_node(Search& sr, TaskRef task, const State& s, double g, int step, int parent, int max_step) {
    ++nodes_;
    double value = 0.0;
    const bool terminal = domain_.is_task_terminal(task, s);
    bool open = false;
    if (terminal) {
      value = 0.0;
    } else if (!domain_.is_active(task, s)) {
      value = -options_.skill.infinity;
    } else {
      value = domain_.heuristic(task, s);
      open = step < max_step;
    }
    Node& n = sr.nodes.emplace_back();  // built in place: a state is copied once
    n.state = s;
    n.g = g;
    n.value = value;
    n.step = step;
    n.parent = parent;
    const int id = static_cast<int>(sr.nodes.size()) - 1;
    if (open) {
      sr.open.push_back({g + n.value, order_++, id});
      std::push_heap(sr.open.begin(), sr.open.end());
    }
    return id;
  }

  Evaluation best_first(TaskRef task, const State& s, int level) {
    const int max_step = options_.max_search_step > 0 ? options_.max_search_step : domain_.max_depth(task);
    {
      Search& sr = search(level);
      sr.nodes.clear(), sr.choices.clear(), sr.links.clear(), sr.open.clear();
      add_node(sr, task, s, 0.0, 0, -1, std::max(max_step, 1));
    }
    for (int expanded = 0; expanded < options_.max_search_node; ++expanded) {
      Search& sr = search(level);
      if (sr.open.empty()) break;
      std::pop_heap(sr.open.begin(), sr.open.end());
      const int id = sr.open.back().node;
      sr.open.pop_back();
      expand(task, id, level, max_step);
      ++expansions_;
    }
    Search& sr = search(level);
    const Node& root = sr.nodes[0];
    if (root.best_choice < 0) return {root.value, kNoAction};
    return {root.value, sr.choices[root.best_choice].action};
  }

  void expand(TaskRef task, int id, int level, int max_step) {
    const State s = search(level).nodes[id].state;
    const double g = search(level).nodes[id].g;
    const int step = search(level).nodes[id].step;
    // This level's children list is not touched by the nested evaluations (they use the
    // next level's storage).
    search(level).children.clear();
    domain_.children(task, s, search(level).children);
    const int first_choice = static_cast<int>(search(level).choices.size());
    for (std::size_t ci = 0; ci < search(level).children.size(); ++ci) {
      const TaskRef child = search(level).children[ci];
      if (!domain_.is_primitive(child) && domain_.is_task_terminal(child, s)) continue;
      const Evaluation v = evaluate_task(child, s, level + 1);
      Search& sr = search(level);
      Choice c;
      c.node = id;
      c.immediate = v.value;
      c.action = v.action;
      sr.terminal.clear();
      domain_.completion(task, s, child, request_, sr.terminal);
      c.first_outcome = static_cast<int>(sr.links.size());
      c.num_outcomes = static_cast<int>(sr.terminal.size());
      const int choice_id = static_cast<int>(sr.choices.size());
      sr.choices.push_back(c);
      for (std::size_t k = 0; k < sr.terminal.size(); ++k) {
        const int child_node = add_node(sr, task, sr.terminal[k].state, g + v.value, step + 1, choice_id, max_step);
        sr.links.push_back({child_node, sr.terminal[k].weight});
      }
    }
    Search& sr = search(level);
    sr.nodes[id].first_choice = first_choice;
    sr.nodes[id].num_choices = static_cast<int>(sr.choices.size()) - first_choice;
    // The heuristic reward is replaced by the children's evaluation, then backed up.
    for (int n = id; n >= 0;) {
      Node& node = sr.nodes[n];
      double best = -options_.skill.infinity;
      int best_choice = -1;
      for (int c = node.first_choice; c < node.first_choice + node.num_choices; ++c) {
        Choice& ch = sr.choices[c];
        double q = ch.immediate;
        for (int k = ch.first_outcome; k < ch.first_outcome + ch.num_outcomes; ++k)
          q += sr.links[k].weight * sr.nodes[sr.links[k].node].value;
        ch.q = q;
        if (q > best) best = q, best_choice = c;
      }
      node.value = best;
      node.best_choice = best_choice;
      n = node.parent >= 0 ? sr.choices[node.parent].node : -1;
    }
  }

  Search& search(int level) {
    while (static_cast<int>(searches_.size()) <= level) searches_.push_back(std::make_unique<Search>());
    return *searches_[level];
  }

  const D& domain_;
  Options options_;
  Skill skill_;
  CompletionRequest request_;
  std::vector<std::unique_ptr<Search>> searches_;
  std::unordered_map<MemoKey, Evaluation, MemoHash> memo_;
  std::int64_t decisions_ = 0, nodes_ = 0, expansions_ = 0, order_ = 0;
};

}  // namespace planner
