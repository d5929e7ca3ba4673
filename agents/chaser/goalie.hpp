// The chaser goalie's own skills: where to stand, and when a catch is sure.
#pragma once
#include <optional>

#include "agents/chaser/views.hpp"
#include "sim/command.hpp"

namespace agents::chaser {

/// The point between the ball and the centre of `goal` (own frame) where the goalie
/// waits: further out the further away the ball is, between 1.5 m and 10 m, never
/// less than 1 m in front of the goal line.
sim::Vec2 guard_position(sim::Vec2 goal, sim::Vec2 ball);

/// The catch, when it cannot fail: the ball lies in front of the body (within the
/// ±90° catch directions) and within the certain catch length catchable_area_l·(2 - stretch)
/// (spec §4.7), and the catch ban is over. Play-mode, area and back-pass rules are the caller's.
std::optional<sim::Command> sure_catch(const OwnFrame& f, const PlayerView& me);

}  // namespace agents::chaser
