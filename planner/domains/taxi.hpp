// The Taxi domain (Dietterich 2000) exactly as the MAXQ-OP reference release sets it up
// (spec maxq-op.md §4), with the MAXQ task graph its planner uses (§3, §4.10).
//
//   grid      5×5, cell (x, y): x column 0 = west .. 4 = east, y row 0 = south .. 4 = north
//   landmarks Y (0,0), R (0,4), B (3,0), G (4,4), in that index order; passenger 4 = in taxi
//   moves     0.8 intended, 0.1 each perpendicular (never backwards); blocked = stay; −1
//   Pickup    −1 legal (passenger goes in), −10 otherwise;  Putdown +20 legal, −10 otherwise
//   terminal  passenger == destination;  cap 128 steps (HEAD) or 1024 (v2015)
//   walls     HEAD: Dietterich's map, both sides; Reference2015: the v2015 one-way bug
//
// The state is one packed integer (cell + 25·passenger + 125·destination) so the planners'
// tables index it directly. Everything the planners call per node is inline here; the
// source file holds the tables' construction, the start sampler and the names.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "planner/domain.hpp"
#include "planner/random_source.hpp"

namespace planner::taxi {

/// The internal wall layout (spec §4.3).
enum class TaxiWalls {
  Standard,       ///< HEAD: Dietterich's map, every wall blocks both sides (default)
  Reference2015,  ///< v2015: x=2 in rows 0,1 cannot move West; x=3 there can (one-way)
};

/// The packed Taxi state: code = cell + 25·passenger + 125·destination, cell = x + 5·y.
struct TaxiState {
  std::uint16_t code = 0;
  friend bool operator==(const TaxiState&, const TaxiState&) = default;
};

/// Primitive action ids of the flat domain (ties in flat planners go to the lower id).
inline constexpr Action kNorth = 0, kSouth = 1, kEast = 2, kWest = 3, kPickup = 4, kPutdown = 5;

/// Task kinds (TaskRef::kind). Nav takes the landmark index (0 Y, 1 R, 2 B, 3 G) as its
/// argument; a primitive's kind is kPrimitiveTask + its action id.
inline constexpr int kRootTask = 0, kGetTask = 1, kPutTask = 2, kNavTask = 3, kPrimitiveTask = 4;

/// Dense task indices in the reference's enum order (tie-breaks and depth arrays use it).
enum TaxiTaskIndex : int {
  kIndexRoot, kIndexGet, kIndexPut, kIndexNavR, kIndexNavY, kIndexNavB, kIndexNavG,
  kIndexPickup, kIndexPutdown, kIndexNorth, kIndexSouth, kIndexEast, kIndexWest, kNumTaxiTasks
};

struct TaxiOptions {
  TaxiWalls walls = TaxiWalls::Standard;
  int max_steps = 128;  ///< episode cap (HEAD 128, v2015 1024)
  /// D[i] of spec §3.4: Root, Get, Put, and each Nav(t) (`primitive_depth`).
  int root_depth = 2, get_depth = 2, put_depth = 2, nav_depth = 15;
  /// The v2015 release: its walls and its 1024-step cap.
  static TaxiOptions reference2015() {
    TaxiOptions o;
    o.walls = TaxiWalls::Reference2015;
    o.max_steps = 1024;
    return o;
  }
};

namespace detail {
// The packed fields and the cell distances as tables: a load instead of divisions on
// every planner node.
struct DecodeTables {
  std::array<std::uint8_t, 500> cell{}, passenger{}, destination{};
  std::array<std::array<std::uint8_t, 25>, 25> distance{};
};
constexpr DecodeTables make_decode_tables() {
  DecodeTables d;
  for (int code = 0; code < 500; ++code) {
    d.cell[code] = static_cast<std::uint8_t>(code % 25);
    d.passenger[code] = static_cast<std::uint8_t>((code / 25) % 5);
    d.destination[code] = static_cast<std::uint8_t>(code / 125);
  }
  for (int a = 0; a < 25; ++a)
    for (int b = 0; b < 25; ++b) {
      const int dx = a % 5 - b % 5, dy = a / 5 - b / 5;
      d.distance[a][b] = static_cast<std::uint8_t>((dx < 0 ? -dx : dx) + (dy < 0 ? -dy : dy));
    }
  return d;
}
}  // namespace detail

class Taxi {
 public:
  using State = TaxiState;
  static constexpr int kSize = 5;
  static constexpr int kCells = kSize * kSize;
  static constexpr int kLandmarks = 4;
  static constexpr int kInTaxi = 4;  ///< passenger index meaning "in the taxi"
  static constexpr int kNumStates = kCells * (kLandmarks + 1) * kLandmarks;  // 500
  static constexpr int kNumActions = 6;
  static constexpr int kNumStartStates = kCells * kLandmarks * (kLandmarks - 1);  // 300
  /// Landmark cells in index order Y, R, B, G.
  static constexpr std::array<int, kLandmarks> kLandmarkCell{0, 20, 3, 24};

  explicit Taxi(const TaxiOptions& options = {});

  const TaxiOptions& options() const { return options_; }
  int max_steps() const { return options_.max_steps; }

  // ---- state packing
  static State make_state(int x, int y, int passenger, int destination) {
    return State{static_cast<std::uint16_t>(x + kSize * y + kCells * passenger + kCells * 5 * destination)};
  }
  static int cell(State s) { return kDecode.cell[s.code]; }
  static int x(State s) { return cell(s) % kSize; }
  static int y(State s) { return cell(s) / kSize; }
  static int passenger(State s) { return kDecode.passenger[s.code]; }
  static int destination(State s) { return kDecode.destination[s.code]; }
  static State with_cell(State s, int c) { return State{static_cast<std::uint16_t>(s.code - cell(s) + c)}; }
  static State with_passenger(State s, int p) {
    return State{static_cast<std::uint16_t>(s.code + kCells * (p - passenger(s)))};
  }
  /// The cell a move from `from` reaches in direction `dir` (0 N, 1 S, 2 E, 3 W): itself when blocked.
  int move_target(int from, int dir) const { return next_cell_[from][dir]; }
  /// Whether the move from `from` in direction `dir` is blocked by a wall or the border.
  bool blocked(int from, int dir) const { return next_cell_[from][dir] == from; }

  // ---- FlatDomain
  int num_actions() const { return kNumActions; }
  bool is_terminal(State s) const { return passenger(s) == destination(s); }
  double reward(State s, Action a) const {
    if (a < kPickup) return -1.0;
    const int p = passenger(s);
    if (a == kPickup) return (p != kInTaxi && cell(s) == kLandmarkCell[p]) ? -1.0 : -10.0;
    return (p == kInTaxi && cell(s) == kLandmarkCell[destination(s)]) ? 20.0 : -10.0;
  }
  void successors(State s, Action a, std::vector<Outcome<State>>& outcomes) const;
  Outcome<State> sample(State s, Action a, RandomSource& rng) const;
  std::uint64_t state_key(State s) const { return s.code; }

  // ---- EnumerableDomain
  int num_states() const { return kNumStates; }
  int state_index(State s) const { return s.code; }
  State state_at(int index) const { return State{static_cast<std::uint16_t>(index)}; }

  /// The 300 start states (passenger at a landmark ≠ destination, taxi anywhere), in code order.
  std::vector<State> start_states() const;
  /// A start state uniform over the 300, drawn as the reference does (taxi x, y,
  /// passenger, destination redrawn together until passenger ≠ destination).
  State sample_start(RandomSource& rng) const;

  // ---- HierarchicalDomain
  static TaskRef root_task() { return {kRootTask, 0}; }
  static TaskRef get_task() { return {kGetTask, 0}; }
  static TaskRef put_task() { return {kPutTask, 0}; }
  static TaskRef nav_task(int landmark) { return {kNavTask, landmark}; }
  static TaskRef primitive_task(Action a) { return {kPrimitiveTask + a, 0}; }
  /// The task of a dense index (inverse of task_index).
  static TaskRef task_at(int index) { return kTaskAt[index]; }

  TaskRef root() const { return root_task(); }
  int num_tasks() const { return kNumTaxiTasks; }
  int task_index(TaskRef t) const {
    if (t.kind == kNavTask) return kNavIndex[t.arg];
    if (t.kind >= kPrimitiveTask) return kPrimitiveIndex[t.kind - kPrimitiveTask];
    return t.kind;
  }
  bool is_primitive(TaskRef t) const { return t.kind >= kPrimitiveTask; }
  Action primitive_action(TaskRef t) const { return t.kind - kPrimitiveTask; }
  bool is_active(TaskRef t, State s) const {
    switch (t.kind) {
      case kGetTask: return passenger(s) != kInTaxi;
      case kPutTask: return passenger(s) == kInTaxi;
      default: return true;  // Root, Nav(t), primitives
    }
  }
  bool is_task_terminal(TaskRef t, State s) const {
    switch (t.kind) {
      case kRootTask: return passenger(s) == destination(s);
      case kGetTask: return passenger(s) == kInTaxi;
      case kPutTask: return passenger(s) == destination(s);
      case kNavTask: return cell(s) == kLandmarkCell[t.arg];
      default: return true;  // primitives
    }
  }
  /// Children in the reference's enum order (spec §3.1); the same in every state.
  void children(TaskRef t, State, std::vector<TaskRef>& out) const {
    const auto& list = kChildren[t.kind < kPrimitiveTask ? t.kind : kPrimitiveTask];
    for (int i = 0; i < list.count; ++i) out.push_back(list.task[i]);
  }
  /// The enumerated completion models of spec §3.6 (no sampling: `request` is unused).
  void completion(TaskRef parent, State s, TaskRef child, const CompletionRequest&,
                  std::vector<Weighted<State>>& out) const {
    const int p = passenger(s), dest = destination(s);
    switch (parent.kind) {
      case kRootTask:
        if (child.kind == kGetTask && p != kInTaxi) {  // taxi on the passenger's landmark, passenger in
          out.push_back({with_passenger(with_cell(s, kLandmarkCell[p]), kInTaxi), 1.0});
          return;
        }
        if (child.kind == kPutTask) {  // taxi on the destination, passenger delivered
          out.push_back({with_passenger(with_cell(s, kLandmarkCell[dest]), dest), 1.0});
          return;
        }
        break;
      case kGetTask:
      case kPutTask:
        if (child.kind == kNavTask) {  // the taxi teleported to the landmark
          out.push_back({with_cell(s, kLandmarkCell[child.arg]), 1.0});
          return;
        }
        if (child.kind == kPrimitiveTask + kPickup && parent.kind == kGetTask) {
          const bool legal = p != kInTaxi && cell(s) == kLandmarkCell[p];
          out.push_back({legal ? with_passenger(s, kInTaxi) : s, 1.0});
          return;
        }
        if (child.kind == kPrimitiveTask + kPutdown && parent.kind == kPutTask) {
          const bool legal = p == kInTaxi && cell(s) == kLandmarkCell[dest];
          out.push_back({legal ? with_passenger(s, dest) : s, 1.0});
          return;
        }
        break;
      case kNavTask:
        if (child.kind >= kPrimitiveTask && child.kind < kPrimitiveTask + kPickup) {
          // The exact one-step model; outcomes landing in the same cell are not merged.
          const int from = cell(s);
          const auto& dirs = kSlip[child.kind - kPrimitiveTask];
          for (int k = 0; k < 3; ++k) out.push_back({with_cell(s, next_cell_[from][dirs[k]]), kSlipWeight[k]});
          return;
        }
        break;
      default:
        break;
    }
    no_completion_model(parent, child);
  }
  /// H(i, s) of spec §3.7 (Manhattan distances, walls and noise ignored).
  [[gnu::always_inline]] double heuristic(TaskRef t, State s) const {
    const int c = cell(s), p = passenger(s), dest = destination(s);
    switch (t.kind) {
      case kRootTask:
        if (p == kInTaxi) return -distance(c, kLandmarkCell[dest]) - 1 + 20;
        return -distance(c, kLandmarkCell[p]) - 1 - distance(kLandmarkCell[p], kLandmarkCell[dest]) - 1 + 20;
      case kGetTask: return p == kInTaxi ? 0.0 : -distance(c, kLandmarkCell[p]) - 1;
      case kPutTask: return -distance(c, kLandmarkCell[dest]) - 1 + 20;
      case kNavTask: return -distance(c, kLandmarkCell[t.arg]);
      default: return 0.0;
    }
  }
  int max_depth(TaskRef t) const {
    switch (t.kind) {
      case kRootTask: return options_.root_depth;
      case kGetTask: return options_.get_depth;
      case kPutTask: return options_.put_depth;
      case kNavTask: return options_.nav_depth;
      default: return 0;
    }
  }
  /// The abstraction keys of spec §3.8: Root the full state; Get (x, y, passenger); Put
  /// (x, y, destination); Nav(t) (x, y).
  std::uint64_t abstract_key(TaskRef t, State s) const {
    switch (t.kind) {
      case kRootTask: return s.code;
      case kGetTask: return s.code % (kCells * (kLandmarks + 1));
      case kPutTask: return cell(s) + kCells * 5 * destination(s);
      case kNavTask: return cell(s);
      default: return 0;
    }
  }
  /// Every abstract_key(t, ·) is below this bound, so planners may use dense tables.
  std::uint64_t abstract_key_bound(TaskRef t) const {
    switch (t.kind) {
      case kRootTask: return kNumStates;
      case kGetTask: return kCells * (kLandmarks + 1);
      case kPutTask: return kNumStates;
      case kNavTask: return kCells;
      default: return 1;
    }
  }

  /// Manhattan distance between two cells.
  static int distance(int a, int b) { return kDecode.distance[a][b]; }
  /// "Root", "Get", "Put", "NavR", …, "North" (the reference's task names).
  static std::string task_name(TaskRef t);
  static std::string action_name(Action a);
  /// "(x,y,passenger,destination)" with landmark letters, e.g. "(1,3,R,G)" or "(1,3,taxi,G)".
  static std::string state_name(State s);

 private:
  static constexpr detail::DecodeTables kDecode = detail::make_decode_tables();

  struct ChildList {
    int count;
    std::array<TaskRef, 5> task;
  };
  static constexpr std::array<int, kLandmarks> kNavIndex{kIndexNavY, kIndexNavR, kIndexNavB, kIndexNavG};
  static constexpr std::array<int, kNumActions> kPrimitiveIndex{kIndexNorth, kIndexSouth, kIndexEast,
                                                                kIndexWest,  kIndexPickup, kIndexPutdown};
  static constexpr std::array<TaskRef, kNumTaxiTasks> kTaskAt{
      TaskRef{kRootTask, 0}, TaskRef{kGetTask, 0}, TaskRef{kPutTask, 0}, TaskRef{kNavTask, 1},
      TaskRef{kNavTask, 0},  TaskRef{kNavTask, 2}, TaskRef{kNavTask, 3},
      TaskRef{kPrimitiveTask + kPickup, 0}, TaskRef{kPrimitiveTask + kPutdown, 0},
      TaskRef{kPrimitiveTask + kNorth, 0},  TaskRef{kPrimitiveTask + kSouth, 0},
      TaskRef{kPrimitiveTask + kEast, 0},   TaskRef{kPrimitiveTask + kWest, 0}};
  // Children per kind: Root, Get, Put, Nav, primitives (none). Nav children in the enum
  // order NavR, NavY, NavB, NavG (landmark args 1, 0, 2, 3).
  static constexpr std::array<ChildList, 5> kChildren{
      ChildList{2, {TaskRef{kGetTask, 0}, TaskRef{kPutTask, 0}}},
      ChildList{5, {TaskRef{kNavTask, 1}, TaskRef{kNavTask, 0}, TaskRef{kNavTask, 2}, TaskRef{kNavTask, 3},
                    TaskRef{kPrimitiveTask + kPickup, 0}}},
      ChildList{5, {TaskRef{kNavTask, 1}, TaskRef{kNavTask, 0}, TaskRef{kNavTask, 2}, TaskRef{kNavTask, 3},
                    TaskRef{kPrimitiveTask + kPutdown, 0}}},
      ChildList{4, {TaskRef{kPrimitiveTask + kNorth, 0}, TaskRef{kPrimitiveTask + kSouth, 0},
                    TaskRef{kPrimitiveTask + kEast, 0}, TaskRef{kPrimitiveTask + kWest, 0}}},
      ChildList{0, {}}};

  /// The realised directions of a move in order intended, first perpendicular, second
  /// (N, S slip to E then W; E, W slip to S then N) and their weights.
  static constexpr std::array<std::array<int, 3>, 4> kSlip{
      std::array<int, 3>{kNorth, kEast, kWest}, std::array<int, 3>{kSouth, kEast, kWest},
      std::array<int, 3>{kEast, kSouth, kNorth}, std::array<int, 3>{kWest, kSouth, kNorth}};
  static constexpr std::array<double, 3> kSlipWeight{0.8, 0.1, 0.1};

  [[noreturn]] static void no_completion_model(TaskRef parent, TaskRef child);

  TaxiOptions options_;
  std::array<std::array<std::uint8_t, 4>, kCells> next_cell_{};
};

}  // namespace planner::taxi
