// The interception table (spec wrighteagle-agents §6.1), built once per cycle: along the
// ball's noise-free path (rcss §3.4: pos += vel, vel *= ball_decay), the first cycle at which
// each known player can have the ball in its kickable area (a goalie allowed to catch: or in
// its sure catch area), with the point and the plan, then the players in order of those
// cycles, the fastest teammate and opponent, and oneself.
//
// A ball cycle t counts for a player when the reach model (reach_by, reach.hpp) brings it
// there within t + age cycles and keeps it there until then, holding as NavTo does: the age
// of what is known of the player (cycles since it was seen) counts as time it has already
// spent running. Bounds on how far the player can get in n cycles (straight on, or after a
// turn) skip the cycles it cannot make, so that the exact model runs only near the answer.
// The interception is executed with nav_plan_by(mover, goal, cycles) (nav_to.hpp).
#pragma once
#include <array>
#include <optional>
#include <span>

#include "agents/skills/mover.hpp"
#include "agents/skills/reach.hpp"
#include "sim/params.hpp"
#include "sim/world.hpp"

namespace agents::skills {

/// Ball cycles the table follows; after them the ball counts as lying still
/// (0.94^150 ≈ 1e-4 of its speed is left).
inline constexpr int kBallHorizon = 150;
/// Ball speed (m/cycle) below which the ball counts as lying still: it rolls < 2 cm more.
inline constexpr double kBallStopSpeed = 1.0e-3;
/// Kept off the kickable area by default (m): the goal is this much inside the edge.
inline constexpr double kKickBuffer = 0.05;
/// By default the path ends where the ball is more than this beyond the pitch lines (m).
inline constexpr double kOutOfPitchMargin = 4.0;

/// An axis-aligned box, in the caller's frame (a goalie's penalty area).
struct CatchZone {
  sim::Vec2 min, max;
  bool contains(sim::Vec2 p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
};

/// One known player.
struct TablePlayer {
  Mover mover;
  int age = 0;                          ///< cycles since its state was seen: time already spent
  bool teammate = true;
  bool self = false;
  int unum = 0;                         ///< 1..11, 0 when unknown
  std::optional<CatchZone> catch_zone;  ///< a goalie (mover.goalie) whose catch counts there
};

/// How the table is built.
struct TableOptions {
  double kick_buffer = kKickBuffer;
  double out_margin = kOutOfPitchMargin;  ///< negative: the path does not end at the lines
  DashPolicy policy;                      ///< the dashes the players are assumed to use
};

/// One player's interception.
struct Interception {
  int player = -1;            ///< index in the input
  int cycles = kUnreachable;  ///< the ball cycle at which it can have the ball
  sim::Vec2 point;            ///< the ball's place then
  ReachGoal goal;             ///< where to go: nav_plan_by(mover, goal, cycles) executes it
  Reach reach;                ///< the plan (its cycles ≤ cycles + age)
  bool lower_bound = false;   ///< cycles is only a lower bound (no plan): the search stopped short
  bool reachable() const { return cycles != kUnreachable; }
};

class InterceptTable {
 public:
  /// Fills the table for `ball` and up to sim::kNumPlayers `players` (the rest are ignored).
  void build(const BallState& ball, std::span<const TablePlayer> players, const sim::ServerParams& sp,
             const TableOptions& options = {});

  /// The interception of input player `index`.
  const Interception& of(int index) const { return by_player_[static_cast<std::size_t>(index)]; }
  /// All players, the earliest first (ties: input order); the unreachable ones last.
  std::span<const Interception> ordered() const { return {ordered_.data(), static_cast<std::size_t>(count_)}; }
  /// The earliest teammate other than oneself, the earliest opponent, oneself; null when none.
  const Interception* fastest_teammate() const { return pick(fastest_teammate_); }
  const Interception* fastest_opponent() const { return pick(fastest_opponent_); }
  const Interception* self() const { return pick(self_); }
  /// The predicted ball positions from now (index = cycle).
  std::span<const sim::Vec2> ball_path() const { return {path_.data(), static_cast<std::size_t>(path_len_)}; }

  /// One player's interception on the path of the last build. With `max_cycles`, the ball
  /// cycles after it are not searched: a player that needs more gets the lower bound
  /// max_cycles + 1 (lower_bound set, no plan; the path's point then), one that can never
  /// reach the ball kUnreachable.
  Interception solve(const TablePlayer& player, const sim::ServerParams& sp, const TableOptions& options,
                     int max_cycles = kUnreachable) const;

 private:
  const Interception* pick(int index) const { return index < 0 ? nullptr : &of(index); }
  void predict_ball(const BallState& ball, const sim::ServerParams& sp, const TableOptions& options);

  std::array<sim::Vec2, kBallHorizon + 1> path_{};
  int path_len_ = 0;
  bool path_leaves_pitch_ = false;  ///< the path ended at the pitch margin, not at rest
  std::array<Interception, sim::kNumPlayers> by_player_{};
  std::array<Interception, sim::kNumPlayers> ordered_{};
  int count_ = 0;
  int fastest_teammate_ = -1, fastest_opponent_ = -1, self_ = -1;
};

}  // namespace agents::skills
