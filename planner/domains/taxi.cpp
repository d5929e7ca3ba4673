#include "planner/domains/taxi.hpp"

#include <stdexcept>

namespace planner::taxi {

namespace {

// floor(u · n) for u uniform in [0, 1): an integer uniform in 0 .. n-1.
int uniform_below(RandomSource& rng, int n) { return static_cast<int>(rng.uniform01() * n); }

constexpr std::array<const char*, Taxi::kLandmarks> kLandmarkName{"Y", "R", "B", "G"};

}  // namespace

Taxi::Taxi(const TaxiOptions& options) : options_(options) {
  if (options_.max_steps <= 0)
    throw std::invalid_argument("taxi: max_steps must be positive, got " + std::to_string(options_.max_steps));
  constexpr int dx[4] = {0, 0, 1, -1}, dy[4] = {1, -1, 0, 0};
  for (int c = 0; c < kCells; ++c)
    for (int dir = 0; dir < 4; ++dir) {
      const int nx = c % kSize + dx[dir], ny = c / kSize + dy[dir];
      const bool inside = nx >= 0 && nx < kSize && ny >= 0 && ny < kSize;
      next_cell_[c][dir] = static_cast<std::uint8_t>(inside ? nx + kSize * ny : c);
    }
  // Internal walls (spec §4.3): for i = 0 .. ⌊(SIZE−1)/2⌋ − 1, walls between x 0|1 in row
  // i, x 1|2 in row SIZE−1−i, and x SIZE−3|SIZE−2 in row i.
  auto block = [this](int x, int y, int dir) {
    const int c = x + kSize * y;
    next_cell_[c][dir] = static_cast<std::uint8_t>(c);
  };
  for (int i = 0; i < (kSize - 1) / 2; ++i) {
    block(0, i, kEast), block(1, i, kWest);
    block(1, kSize - 1 - i, kEast), block(2, kSize - 1 - i, kWest);
    block(kSize - 3, i, kEast);
    if (options_.walls == TaxiWalls::Standard) {
      block(kSize - 2, i, kWest);
    } else {
      // v2015's bug: the wall blocks West out of x = SIZE−3 instead of out of x = SIZE−2.
      block(kSize - 3, i, kWest);
    }
  }
}

void Taxi::successors(State s, Action a, std::vector<Outcome<State>>& outcomes) const {
  const double r = reward(s, a);
  if (a < kPickup) {
    const int from = cell(s);
    for (int k = 0; k < 3; ++k) outcomes.push_back({with_cell(s, next_cell_[from][kSlip[a][k]]), kSlipWeight[k], r});
    return;
  }
  State next = s;
  const int p = passenger(s);
  if (a == kPickup && p != kInTaxi && cell(s) == kLandmarkCell[p]) next = with_passenger(s, kInTaxi);
  if (a == kPutdown && p == kInTaxi && cell(s) == kLandmarkCell[destination(s)]) next = with_passenger(s, destination(s));
  outcomes.push_back({next, 1.0, r});
}

Outcome<TaxiState> Taxi::sample(State s, Action a, RandomSource& rng) const {
  if (a < kPickup) {
    // One uniform draw walked along the cumulative weights 0.8, 0.9, 1.0 (spec §4.4).
    const double u = rng.uniform01();
    const int k = u < 0.8 ? 0 : (u < 0.9 ? 1 : 2);
    return {with_cell(s, next_cell_[cell(s)][kSlip[a][k]]), kSlipWeight[k], -1.0};
  }
  thread_local std::vector<Outcome<State>> one;
  one.clear();
  successors(s, a, one);
  return one.front();
}

std::vector<TaxiState> Taxi::start_states() const {
  std::vector<State> out;
  for (int code = 0; code < kNumStates; ++code) {
    const State s{static_cast<std::uint16_t>(code)};
    if (passenger(s) != kInTaxi && passenger(s) != destination(s)) out.push_back(s);
  }
  return out;
}

TaxiState Taxi::sample_start(RandomSource& rng) const {
  for (;;) {
    const int x = uniform_below(rng, kSize), y = uniform_below(rng, kSize);
    const int p = uniform_below(rng, kLandmarks), dest = uniform_below(rng, kLandmarks);
    if (p != dest) return make_state(x, y, p, dest);
  }
}

std::string Taxi::task_name(TaskRef t) {
  switch (t.kind) {
    case kRootTask: return "Root";
    case kGetTask: return "Get";
    case kPutTask: return "Put";
    case kNavTask:
      if (t.arg >= 0 && t.arg < kLandmarks) return std::string("Nav") + kLandmarkName[t.arg];
      break;
    default:
      if (t.kind >= kPrimitiveTask && t.kind < kPrimitiveTask + kNumActions) return action_name(t.kind - kPrimitiveTask);
  }
  return "Task(" + std::to_string(t.kind) + "," + std::to_string(t.arg) + ")";
}

std::string Taxi::action_name(Action a) {
  static constexpr std::array<const char*, kNumActions> kName{"North", "South", "East", "West", "Pickup", "Putdown"};
  return (a >= 0 && a < kNumActions) ? kName[a] : "Action(" + std::to_string(a) + ")";
}

std::string Taxi::state_name(State s) {
  const int p = passenger(s);
  // Appended piece by piece: GCC 12 misreads `"(" + std::string` as an overlapping memcpy
  // (-Wrestrict, a known false positive).
  std::string name = "(";
  name += std::to_string(x(s));
  name += ",";
  name += std::to_string(y(s));
  name += ",";
  name += p == kInTaxi ? "taxi" : kLandmarkName[p];
  name += ",";
  name += kLandmarkName[destination(s)];
  name += ")";
  return name;
}

void Taxi::no_completion_model(TaskRef parent, TaskRef child) {
  throw std::logic_error("taxi: no completion model for child " + task_name(child) + " under " + task_name(parent));
}

}  // namespace planner::taxi
