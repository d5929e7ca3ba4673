// The soccer task hierarchy of the `maxq` team as a planner::HierarchicalDomain (spec
// maxq-op.md §1–§3, wrighteagle-agents.md §3, §4, §11; issue "The MAXQ-OP team").
//
//   Root → Attack | Defense
//   Attack  → Shoot(t) | Pass(r, lead) | Dribble(d) | Hold | Clear      (the ball holder)
//           → Intercept | Position                                       (off the ball)
//   Defense → Formation | Intercept | Block | Mark
//   Shoot, Pass, Dribble, Hold, Clear → KickTo(b);  the others → NavTo(b)
//   KickTo(b), NavTo(b) → the primitive b: the body command (kick, dash or turn) that the
//                         skill plans for behaviour b in the real world
//
// A behaviour instance is one id b (0 .. kBehaviours-1, the task argument of every level
// below Attack/Defense): shot target t, receiver and lead, dribble direction, or one of the
// single behaviours. The primitive actions are these ids, so the planner's decision names
// the behaviour whose skill command the agent sends (agents/maxq/maxq_play.cpp).
//
// States (SoccerState) are the planner's prediction of the match at the end of a macro
// action: every player's place, the ball, who holds it and whose decision comes next (the
// "virtual agent" of Zhang & Chen 2013: after a pass, the receiver). A macro action's
// completion model is its approximate terminating distribution from the race for the ball
// (agents/maxq/race.hpp): it continues with the ball ours (received, kept) with the
// probability of winning the race, or ends the attack (lost, shot). The values of the ends
// (a goal: 1, the opponents' possession where they win the ball: their_possession_value) are
// paid as the expected reward of the macro's primitive, so that Attack's search stays within
// Attack: its leaves are valued by H = possession_value of the ball.
//
// Where this differs from the seed's graph: Tackle is not a skill here (no tackle model: the
// team never tackles, as `rules`); Defense is searched one step deep (each of its behaviours
// ends it), the depth of the search being spent on attacks, where the choices are; Root's
// completion of Attack or Defense is the end of the decision's horizon.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "agents/maxq/race.hpp"
#include "planner/domain.hpp"
#include "sim/params.hpp"
#include "sim/player_type.hpp"
#include "sim/vec2.hpp"
#include "sim/world.hpp"

namespace agents::maxq {

inline constexpr int kPlayers = 2 * sim::kTeamSize;
inline constexpr int kOpponentBase = sim::kTeamSize;  ///< player index of the opponent with unum 1

// Behaviour ids.
inline constexpr int kShots = 7;                          ///< targets across the goal mouth
inline constexpr int kLeads = 7;                          ///< pass points per receiver
inline constexpr int kDribbles = 8;                       ///< dribble directions
inline constexpr int kShootBase = 0;
inline constexpr int kPassBase = kShootBase + kShots;
inline constexpr int kDribbleBase = kPassBase + sim::kTeamSize * kLeads;
inline constexpr int kHold = kDribbleBase + kDribbles;
inline constexpr int kClear = kHold + 1;
inline constexpr int kIntercept = kClear + 1;
inline constexpr int kPosition = kIntercept + 1;
inline constexpr int kBlock = kPosition + 1;
inline constexpr int kMark = kBlock + 1;
inline constexpr int kFormation = kMark + 1;
inline constexpr int kBehaviours = kFormation + 1;

/// Task kinds (TaskRef::kind). Behaviour, skill and primitive tasks take a behaviour id.
enum Kind : int { kRoot, kAttack, kDefense, kBehaviour, kKickTo, kNavTo, kPrimitive };

/// Whose ball, in a planned state.
enum class Phase : std::uint8_t {
  Ours,    ///< we have it or will get it first
  Theirs,  ///< they have it or will get it first
  Over,    ///< the attack or the defence has ended (its value already paid)
};

/// A player's place in a planned state, in single precision: a state is copied at every node
/// of a search, and centimetres are more than the plan's models resolve.
struct Spot {
  float x = 0.0f, y = 0.0f;
  Spot() = default;
  Spot(double px, double py) : x(static_cast<float>(px)), y(static_cast<float>(py)) {}
  Spot(sim::Vec2 v) : x(static_cast<float>(v.x)), y(static_cast<float>(v.y)) {}  // NOLINT: a place is a point
  operator sim::Vec2() const { return {x, y}; }                                    // NOLINT
};
inline sim::Vec2 operator-(Spot a, sim::Vec2 b) { return sim::Vec2(a) - b; }
inline sim::Vec2 operator-(sim::Vec2 a, Spot b) { return a - sim::Vec2(b); }

struct SoccerState {
  std::array<Spot, kPlayers> pos{};  ///< own frame; index unum-1, opponents from kOpponentBase
  sim::Vec2 ball;
  int holder = -1;   ///< the player with the ball at its feet; -1: loose (the root only)
  int actor = 0;     ///< our player deciding here (the agent at the root, the holder after)
  Phase phase = Phase::Ours;
  int cycle = 0;     ///< cycles from the decision
  int finished = -1; ///< task index of the behaviour or skill that has just completed here
  std::uint64_t key = 0;
};

/// What the planner knows of one player for the whole decision.
struct PlayerInfo {
  bool known = false;
  bool goalie = false;
  double speed = 1.05;   ///< top speed
  double reach = 1.085;  ///< kickable area (a goalie: its sure catch reach)
  int delay = 1;         ///< cycles to turn and accelerate
};

/// A player of type `type` as every decision sees it: its top speed, its kickable area (a
/// goalie: at least its sure catch reach), and the cycles before it runs at top speed (an
/// opponent unseen for `age` ≥ 1 cycles may have turned already: 0; else 1).
PlayerInfo player_info(const sim::PlayerType& type, bool goalie, bool opponent, int age, const sim::ServerParams& sp);

/// The real ball of the root state as the interception table solves it, and the off-ball
/// choices the agent's situation allows (agents/maxq/maxq_play.cpp fills it).
struct RootFacts {
  int actor_cycles = kNever;  ///< the agent's own interception
  sim::Vec2 actor_point;
  int mate = -1;              ///< our fastest other than the agent (player index), -1 none
  int mate_cycles = kNever;
  sim::Vec2 mate_point;
  int opp_cycles = kNever;    ///< their fastest
  sim::Vec2 opp_point;
  bool may_intercept = false; ///< the agent is the one of ours who goes for the ball
  bool may_block = false;     ///< it may press the opponents' ball (the second man)
  sim::Vec2 block_point;
  int block_cycles = kNever;
  bool may_mark = false;      ///< it has a man to mark
  sim::Vec2 man;              ///< the man's place
  int mark_cycles = kNever;   ///< to the marking place
};

/// One decision's constants.
struct DomainSetup {
  const sim::ServerParams* sp = nullptr;
  std::array<PlayerInfo, kPlayers> players{};
  RootFacts root;
  int attack_depth = 3;  ///< D[Attack]: macro actions along one chain (MaxSearchStep)
};

/// A macro action's model in one state: its expected reward (the ends' values, less the
/// time it takes) and, with probability `p`, the state it continues in.
struct Macro {
  bool applicable = false;
  double reward = 0.0;
  double p = 0.0;            ///< weight of the continuing outcome
  int next_holder = -1;      ///< who has the ball then (our player index)
  sim::Vec2 point;           ///< where
  int cycles = 0;            ///< when
  sim::Vec2 target;          ///< the kick's target (ball behaviours)
  double speed = 0.0;        ///< the kick's first speed
  double direction = 0.0;    ///< a dribble's direction (rad)
  int advantage = 0;         ///< a pass's race: the cycle advantage that p is race_probability of
};

class SoccerDomain {
 public:
  using State = SoccerState;

  SoccerDomain() = default;
  /// A fresh decision: the constants, and the model cache emptied.
  void begin(const DomainSetup& setup);
  const DomainSetup& setup() const { return setup_; }

  /// The key of a root state: the hash of everything it holds (a planned state's key is
  /// derived from its root's and the macro steps that led to it).
  static std::uint64_t hash(const State& s);

  // FlatDomain
  int num_actions() const { return kBehaviours; }
  bool is_terminal(const State& s) const { return s.phase == Phase::Over; }
  double reward(const State& s, planner::Action a) const;
  void successors(const State& s, planner::Action a, std::vector<planner::Outcome<State>>& out) const;
  planner::Outcome<State> sample(const State& s, planner::Action a, planner::RandomSource& rng) const;
  std::uint64_t state_key(const State& s) const { return s.key; }

  // HierarchicalDomain
  planner::TaskRef root() const { return {kRoot, 0}; }
  int num_tasks() const { return 3 + 3 * kBehaviours; }
  int task_index(planner::TaskRef t) const;
  bool is_primitive(planner::TaskRef t) const { return t.kind == kPrimitive; }
  planner::Action primitive_action(planner::TaskRef t) const { return t.arg; }
  bool is_active(planner::TaskRef t, const State& s) const;
  bool is_task_terminal(planner::TaskRef t, const State& s) const;
  void children(planner::TaskRef t, const State& s, std::vector<planner::TaskRef>& out) const;
  void completion(planner::TaskRef t, const State& s, planner::TaskRef child, const planner::CompletionRequest& request,
                  std::vector<planner::Weighted<State>>& out) const;
  double heuristic(planner::TaskRef t, const State& s) const;
  int max_depth(planner::TaskRef t) const { return t.kind == kAttack ? setup_.attack_depth : 1; }
  std::uint64_t abstract_key(planner::TaskRef, const State& s) const { return s.key; }

  /// Behaviour b's model in s (memoised for the decision).
  const Macro& macro(const State& s, int b) const;
  /// The state after a macro that leaves the ball with our `holder` at `point` after
  /// `cycles`: the opponents closer (the two nearest run at the point, the others shift
  /// towards it), the holder the next to decide.
  State advance(const State& s, int holder, sim::Vec2 point, int cycles) const;
  /// The reachable-state check (Zhang & Chen 2013): player `i` of s can be within reach of
  /// `point` within `cycles` cycles by the lower bound on its reach (a state that fails it
  /// is not searched).
  bool reachable(const State& s, int i, sim::Vec2 point, int cycles) const;
  /// The offside line of a state (own frame): the second-last opponent's x, at least the
  /// ball's and 0.
  double offside_x(const State& s) const;
  /// Player i of s as the race sees it.
  Racer racer(const State& s, int i) const;
  /// Model computations since begin() (cache misses).
  std::int64_t models() const { return models_; }

 private:
  Macro compute(const State& s, int b) const;
  Macro shoot(const State& s, int t) const;
  Macro pass(const State& s, int receiver, int lead) const;
  Macro dribble(const State& s, int d) const;
  Macro hold(const State& s) const;
  Macro clear(const State& s) const;
  Macro off_ball(const State& s, int b) const;
  /// The first cycle an opponent of s reaches `path` (kNever: none before it leaves the
  /// pitch, or by cycle `limit`); `who` gets its index.
  int opponents_reach(const State& s, const BallPath& path, int* who = nullptr, int limit = kNever) const;

  struct Slot {
    std::uint64_t key = 0;
    int b = -1;
    std::uint32_t generation = 0;
    Macro macro;
  };
  DomainSetup setup_;
  mutable std::vector<Slot> cache_;
  mutable std::uint32_t generation_ = 0;
  mutable std::int64_t models_ = 0;
};

}  // namespace agents::maxq
