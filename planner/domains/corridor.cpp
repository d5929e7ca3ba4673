#include "planner/domains/corridor.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace planner {

namespace {

int floor_index(RandomSource& rng, int n) {
  // floor(u·n) with u in [0, 1): uniform over 0 .. n−1, from the planner's own conversion.
  int v = static_cast<int>(rng.uniform01() * n);
  return v < n ? v : n - 1;
}

}  // namespace

Corridor::Corridor() : Corridor(Config{}) {}

Corridor::Corridor(Config config) : config_(std::move(config)) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("Corridor config: " + what); };
  if (config_.length < 2) bad("length must be at least 2");
  if (config_.sites.size() < 2) bad("sites needs at least two cells");
  for (std::size_t i = 0; i < config_.sites.size(); ++i) {
    const int c = config_.sites[i];
    if (c < 0 || c >= config_.length) bad("sites[" + std::to_string(i) + "] is outside 0 .. length-1");
    for (std::size_t j = 0; j < i; ++j)
      if (config_.sites[j] == c) bad("sites[" + std::to_string(i) + "] repeats a cell");
  }
  const double p_back = 1.0 - config_.p_intended - config_.p_stay;
  if (config_.p_intended <= 0.0 || config_.p_stay < 0.0 || p_back < -1e-12)
    bad("p_intended > 0, p_stay >= 0 and p_intended + p_stay <= 1 are required");
  if (config_.go_depth < 1) bad("go_depth must be at least 1");
  if (config_.max_steps < 1) bad("max_steps must be at least 1");
}

int Corridor::moved(int pos, int dir) const {
  const int n = pos + dir;
  return (n < 0 || n >= config_.length) ? pos : n;
}

void Corridor::move_outcomes(const State& s, Action a, State next[3], double p[3]) const {
  const int dir = a == kActLeft ? -1 : +1;
  next[0] = next[1] = next[2] = s;
  next[0].pos = moved(s.pos, dir);
  next[2].pos = moved(s.pos, -dir);
  p[0] = config_.p_intended;
  p[1] = config_.p_stay;
  p[2] = 1.0 - config_.p_intended - config_.p_stay;
}

double Corridor::reward(const State& s, Action a) const {
  switch (a) {
    case kActGrab:
      return (s.item != held() && s.pos == site(s.item)) ? -1.0 : -5.0;
    case kActDrop:
      return (s.item == held() && s.pos == site(s.goal)) ? 10.0 : -5.0;
    default:
      return -1.0;
  }
}

void Corridor::successors(const State& s, Action a, std::vector<Outcome<State>>& out) const {
  const double r = reward(s, a);
  if (a == kActLeft || a == kActRight) {
    State next[3];
    double p[3];
    move_outcomes(s, a, next, p);
    for (int k = 0; k < 3; ++k)
      if (p[k] > 0.0) out.push_back({next[k], p[k], r});
    return;
  }
  State n = s;
  if (a == kActGrab && r == -1.0) n.item = held();
  if (a == kActDrop && r == 10.0) n.item = s.goal;
  out.push_back({n, 1.0, r});
}

Outcome<Corridor::State> Corridor::sample(const State& s, Action a, RandomSource& rng) const {
  if (a == kActLeft || a == kActRight) {
    State next[3];
    double p[3];
    move_outcomes(s, a, next, p);
    // One draw walks the cumulative weights intended, stay, opposite.
    const double u = rng.uniform01();
    const int k = u < p[0] ? 0 : (u < p[0] + p[1] ? 1 : 2);
    return {next[k], p[k], -1.0};
  }
  std::vector<Outcome<State>> one;
  successors(s, a, one);
  return one.front();
}

Corridor::State Corridor::state_at(int index) const {
  const int k = num_sites();
  State s;
  s.goal = index % k;
  index /= k;
  s.item = index % (k + 1);
  s.pos = index / (k + 1);
  return s;
}

int Corridor::task_index(TaskRef t) const {
  switch (t.kind) {
    case kRoot:
    case kFetch:
    case kDeliver:
      return t.kind;
    case kGo:
      return 3 + t.arg;
    default:
      return 3 + num_sites() + (t.kind - kLeft);
  }
}

bool Corridor::is_active(TaskRef t, const State& s) const {
  switch (t.kind) {
    case kFetch:
      return s.item != held();
    case kDeliver:
      return s.item == held();
    default:
      return true;
  }
}

bool Corridor::is_task_terminal(TaskRef t, const State& s) const {
  switch (t.kind) {
    case kRoot:
      return is_terminal(s);
    case kFetch:
      return s.item == held();
    case kDeliver:
      return s.item == s.goal;
    case kGo:
      return s.pos == site(t.arg);
    default:
      return true;  // primitives end after one step
  }
}

void Corridor::children(TaskRef t, const State&, std::vector<TaskRef>& out) const {
  switch (t.kind) {
    case kRoot:
      out.push_back({kFetch, 0});
      out.push_back({kDeliver, 0});
      return;
    case kFetch:
    case kDeliver:
      for (int i = 0; i < num_sites(); ++i) out.push_back({kGo, i});
      out.push_back({t.kind == kFetch ? kGrab : kDrop, 0});
      return;
    case kGo:
      out.push_back({kLeft, 0});
      out.push_back({kRight, 0});
      return;
    default:
      return;
  }
}

void Corridor::completion(TaskRef, const State& s, TaskRef child, const CompletionRequest& request,
                          std::vector<Weighted<State>>& out) const {
  State n = s;
  switch (child.kind) {
    case kFetch:
      // Fetch ends with the item in hand at its site.
      if (s.item != held()) {
        n.pos = site(s.item);
        n.item = held();
      }
      out.push_back({n, 1.0});
      return;
    case kDeliver:
      // Deliver ends with the item dropped at the goal.
      n.pos = site(s.goal);
      n.item = s.goal;
      out.push_back({n, 1.0});
      return;
    case kGo:
      n.pos = site(child.arg);
      out.push_back({n, 1.0});
      return;
    case kGrab:
    case kDrop: {
      std::vector<Outcome<State>> one;
      successors(s, primitive_action(child), one);
      out.push_back({one.front().next, 1.0});
      return;
    }
    default: {  // a move inside Go(t)
      const Action a = primitive_action(child);
      if (config_.sample_moves && request.rng != nullptr && request.samples > 0) {
        const double w = 1.0 / request.samples;
        for (int k = 0; k < request.samples; ++k) out.push_back({sample(s, a, *request.rng).next, w});
        return;
      }
      State next[3];
      double p[3];
      move_outcomes(s, a, next, p);
      for (int k = 0; k < 3; ++k)
        if (p[k] > 0.0) out.push_back({next[k], p[k]});
      return;
    }
  }
}

double Corridor::heuristic(TaskRef t, const State& s) const {
  // Deterministic shortest paths: each move −1, a legal Grab −1, a legal Drop +10.
  const int to_goal = std::abs(s.pos - site(s.goal));
  switch (t.kind) {
    case kRoot:
      if (s.item == held()) return -to_goal + 10.0;
      return -std::abs(s.pos - site(s.item)) - 1.0 - std::abs(site(s.item) - site(s.goal)) + 10.0;
    case kFetch:
      return s.item == held() ? 0.0 : -std::abs(s.pos - site(s.item)) - 1.0;
    case kDeliver:
      return -to_goal + 10.0;
    case kGo:
      return -std::abs(s.pos - site(t.arg));
    default:
      return 0.0;
  }
}

int Corridor::max_depth(TaskRef t) const {
  if (t.kind == kGo) return config_.go_depth;
  if (t.kind <= kDeliver) return 2;
  return 0;
}

std::uint64_t Corridor::abstract_key(TaskRef t, const State& s) const {
  State a = s;
  switch (t.kind) {
    case kFetch:
      a.goal = 0;  // where the item must go does not matter while fetching it
      break;
    case kDeliver:
      a.item = 0;  // Deliver is active only while held
      break;
    case kGo:
      a.item = 0;
      a.goal = 0;
      break;
    default:
      break;
  }
  return static_cast<std::uint64_t>(state_index(a));
}

Corridor::State Corridor::sample_start(RandomSource& rng) const {
  for (;;) {
    State s;
    s.pos = floor_index(rng, config_.length);
    s.item = floor_index(rng, num_sites());
    s.goal = floor_index(rng, num_sites());
    if (s.item != s.goal) return s;
  }
}

std::vector<Corridor::State> Corridor::start_states() const {
  std::vector<State> all;
  for (int pos = 0; pos < config_.length; ++pos)
    for (int item = 0; item < num_sites(); ++item)
      for (int goal = 0; goal < num_sites(); ++goal)
        if (item != goal) all.push_back({pos, item, goal});
  return all;
}

}  // namespace planner
