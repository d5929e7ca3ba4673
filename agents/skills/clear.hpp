// Clearing: the fastest kick into the direction whose first opponent interception comes
// latest. The interception estimate is a small replaceable function: a plain noise-free
// one is given here (first_reach_cycle), and any other (a full interception table) can be
// passed in its place.
#pragma once
#include <functional>
#include <span>

#include "agents/skills/kick_to.hpp"

namespace agents::skills {

/// Cycles after the last kick to wait at most for an interception; later counts as never.
inline constexpr int kClearHorizon = 50;

/// The first cycle (1 = the step after the last kick) in which `opponent` may have a ball
/// that leaves `from` with velocity `vel`, `delay` cycles from now; `max_cycles` + 1 if not
/// within `max_cycles`.
using ReachEstimate =
    std::function<int(const Mover& opponent, sim::Vec2 from, sim::Vec2 vel, int delay, int max_cycles)>;

/// The plain estimate: the ball rolls noise-free; the opponent drifts and runs straight at
/// full dashes (opponent_reach.hpp), and has the ball once it lies within its kickable area.
int first_reach_cycle(const sim::ServerParams& sp, const Mover& opponent, sim::Vec2 from, sim::Vec2 vel, int delay,
                      int max_cycles);

/// Where to clear to.
struct ClearPlan {
  KickPlan kick;        ///< the fastest plan toward `dir` (kicks == 0: ball not kickable)
  double dir = 0.0;     ///< radians, caller's frame
  int safe_cycles = 0;  ///< cycles after the last kick before the first opponent (or the touch line) has the ball
  /// Cycles from now before the ball is lost: the kicks but the last, then safe_cycles.
  int free_cycles() const { return kick.kicks - 1 + safe_cycles; }
};

/// Clears within `half_width` radians of `base_dir`, trying `steps` directions evenly
/// spread and, in each, the fastest kick of one, two and three kicks (a longer sequence only
/// while the shorter falls more than 0.1 m/cycle short of ball_speed_max); the latest first
/// interception counted from now wins, then fewer kicks, then the direction nearer
/// `base_dir`. A ball leaving the pitch counts as lost when it crosses the line. `reach`
/// replaces the plain estimate when given.
ClearPlan clear_ball(const KickArea& area, const Mover& me, const BallState& ball, std::span<const Mover> opponents,
                     double base_dir, double half_width, int steps = 19, const ReachEstimate& reach = {});

}  // namespace agents::skills
