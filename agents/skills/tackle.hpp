// Tackling as rcss v19 judges it (spec §4.6, §7.10): the success probability of a tackle
// (front and back distances, tackle_exponent, or foul_exponent for an intentional foul on a
// player who has the ball), the ball's velocity after a tackle in a direction, and the risk
// that the referee calls a foul or shows a card.
#pragma once
#include <span>

#include "agents/skills/mover.hpp"
#include "sim/command.hpp"
#include "sim/params.hpp"

namespace agents::skills {

/// The probability that `tackler` tackling now succeeds (1 − fail, 0 when fail >= 1 or the
/// tackle distance on the ball's side is 0). `intentional_foul`: the tackle is sent with the
/// foul flag while an opponent has the ball kickable (the exponent is then foul_exponent).
double tackle_probability(const sim::ServerParams& sp, const Mover& tackler, sim::Vec2 ball,
                          bool intentional_foul = false);

/// True when a tackle with the foul flag on would be an intentional foul: one of
/// `opponents` has the ball kickable.
bool foul_applies(const sim::ServerParams& sp, sim::Vec2 ball, std::span<const Mover> opponents);

/// The ball's push from a successful tackle toward `dir` (radians, caller's frame) before
/// the step's caps (spec §4.6, protocol v12+: the argument is a direction).
sim::Vec2 tackle_accel(const sim::ServerParams& sp, const Mover& tackler, sim::Vec2 ball, double dir);

/// The ball's velocity right after a successful tackle toward `dir` (before the step's
/// decay), the ball_accel_max and ball_speed_max caps applied.
sim::Vec2 tackle_ball_velocity(const sim::ServerParams& sp, const Mover& tackler, const BallState& ball, double dir);

/// The tackle command toward `dir` (radians, caller's frame).
sim::Command tackle_toward(const sim::ServerParams& sp, const Mover& tackler, double dir, bool foul = false);

/// The tackle direction (radians) among `steps` evenly spaced ones whose resulting ball
/// velocity points nearest `wanted_dir`, with that velocity.
struct TackleAim {
  double dir = 0.0;
  sim::Vec2 ball_vel;
};
TackleAim best_tackle_dir(const sim::ServerParams& sp, const Mover& tackler, const BallState& ball, double wanted_dir,
                          int steps = 72);

/// An opponent a successful tackle may be judged against: its state and whether its dash
/// counter is live (it dashed this cycle or the last step applied a dash).
struct TackleVictim {
  Mover player;
  bool dashing = false;
};

/// What a successful tackle risks (spec §7.10): the probability of a foul call, of at
/// least a yellow card and of a red card (a second yellow counts as red when the tackler
/// has one already).
struct FoulRisk {
  double call = 0.0;
  double yellow = 0.0;  ///< a yellow card or worse
  double red = 0.0;
};
FoulRisk foul_risk(const sim::ServerParams& sp, const Mover& tackler, sim::Vec2 ball,
                   std::span<const TackleVictim> opponents, bool intentional_foul, bool tackler_has_yellow = false);

}  // namespace agents::skills
