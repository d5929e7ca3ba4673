// Where the chaser kicks a kickable ball: shoot when close to the goal, pass in set
// plays and under pressure, clear from danger, otherwise dribble-kick forward.
#pragma once
#include <optional>

#include "agents/chaser/views.hpp"
#include "sim/command.hpp"

namespace agents::chaser {

/// Shooting distance: within it the player shoots at the goal it attacks.
inline constexpr double kShootDistance = 25.0;

/// A shot at `goal` (own frame), aimed inside the post away from the opponent goalie.
sim::Command shoot(const OwnFrame& f, const PlayerView& me, sim::Vec2 goal);

/// A dribble kick toward `goal`: the open direction nearest the goal direction, short
/// enough for the kicker to catch up with the ball.
sim::Command dribble(const OwnFrame& f, const PlayerView& me, sim::Vec2 goal);

/// A long kick into the most open direction within ±75° of `base_dir` (own frame;
/// 0 is straight at the opponent goal, away from ours).
sim::Command clear(const OwnFrame& f, const PlayerView& me, double base_dir = 0.0);

/// A pass to the most open teammate at most `max_back` metres behind the ball and not
/// beyond `offside_x`, if there is one worth making.
std::optional<sim::Command> pass(const OwnFrame& f, const PlayerView& me, double offside_x, double max_back);

/// The open-play choice for a kickable ball: shoot, clear, pass or dribble.
sim::Command play_on_kick(const OwnFrame& f, const PlayerView& me, double offside_x);

/// The set-play kick: a pass when one is open, otherwise a long kick upfield.
sim::Command set_play_kick(const OwnFrame& f, const PlayerView& me, double offside_x);

}  // namespace agents::chaser
