// Holding the ball: one kick (or none) per cycle that keeps the ball in the kickable area,
// out of the kicker's body, on the side away from the opponents, and slow enough that it
// would still be kickable a cycle later if the next kick failed.
#pragma once
#include <span>

#include "agents/skills/kick_area.hpp"

namespace agents::skills {

/// This cycle's part of holding the ball.
struct HoldPlan {
  bool valid = false;      ///< false: the ball is not kickable and cannot be held
  bool kick = false;       ///< false: the ball stays well placed without a kick (the body is free)
  sim::Command command;    ///< the kick when `kick`
  sim::Vec2 ball_next;     ///< where the ball is next cycle
  sim::Vec2 ball_vel_next; ///< its velocity then (as stored after the step)
  double safety = 0.0;     ///< least opponent reach margin there (m; large: none near)
};

/// The place for the ball next cycle, among the grid places one kick reaches and the place
/// it rolls to unkicked, that is farthest from the opponents' reach.
HoldPlan hold_ball(const KickArea& area, const Mover& me, const BallState& ball, std::span<const Mover> opponents);

}  // namespace agents::skills
