// Dribbling: kick-and-run (a kick ahead that the dribbler catches up with after a number
// of full dashes, spec §4.1, §4.5) and hold-and-turn (a kick that keeps the ball kickable
// while the body turns toward the dribble direction, spec §4.2). Noise-free predictions of
// the rcss step; the ball must not touch the dribbler on the way (spec §6.2).
#pragma once
#include <span>

#include "agents/skills/kick_area.hpp"

namespace agents::skills {

/// Most dashes a kick-and-run plan looks ahead.
inline constexpr int kMaxDribbleDashes = 8;

/// A kick-and-run: kick now, then `dashes` dashes of `dash_power` in `dash_dir` (degrees,
/// relative to the body), and the ball is kickable again in cycle `catch_cycle` (from now).
struct DribblePlan {
  bool valid = false;
  sim::Command kick;
  int dashes = 0;
  double dash_power = 0.0;
  double dash_dir = 0.0;
  int catch_cycle = 0;
  sim::Vec2 ball_vel;    ///< the ball's velocity right after the kick (before the step's decay)
  sim::Vec2 catch_ball;  ///< the ball at catch_cycle
  sim::Vec2 catch_me;    ///< the dribbler at catch_cycle
  double safety = 0.0;   ///< least opponent reach margin over the ball's path (m; large: none near)

  /// The dash of the run cycles.
  sim::Command dash() const { return sim::Command::dash(dash_power, dash_dir); }
};

/// The kick-and-run toward `dir` (radians) that puts the ball in front of the dribbler,
/// mid-way across its kickable area, after `dashes` full dashes (it is kickable again then,
/// or earlier). Invalid when one kick cannot do it, the ball would touch the dribbler, or
/// it would first come within reach only at the very edge of the kickable area. The dashes
/// are predicted at the dribbler's effort with enough stamina for full power.
DribblePlan kick_and_run(const KickArea& area, const Mover& me, const BallState& ball, double dir, int dashes,
                         std::span<const Mover> opponents = {});

/// The valid kick-and-run toward `dir` with the most dashes (up to `max_dashes`) whose ball
/// stays out of the opponents' reach; invalid when there is none.
DribblePlan best_kick_and_run(const KickArea& area, const Mover& me, const BallState& ball, double dir,
                              std::span<const Mover> opponents = {}, int max_dashes = kMaxDribbleDashes);

/// Hold-and-turn: turn the body toward `dir` (radians) while keeping the ball. Either a turn
/// now (the ball stays kickable without a kick), or a kick now and the turn next cycle.
struct TurnWithBall {
  bool valid = false;
  bool kick_first = false;   ///< true: send `kick` now and `turn` next cycle; false: `turn` now
  sim::Command kick;
  sim::Command turn;
  double body_after = 0.0;   ///< the body once the turn is committed
  int cycles = 0;            ///< cycles until the turn is done and the ball is kickable again
  sim::Vec2 ball_after;      ///< the ball then
  double safety = 0.0;       ///< least opponent reach margin of the ball until then
};
TurnWithBall turn_with_ball(const KickArea& area, const Mover& me, const BallState& ball, double dir,
                            std::span<const Mover> opponents = {});

}  // namespace agents::skills
