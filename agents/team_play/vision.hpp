// Where a player looks and how wide: the neck and the view width chosen each cycle alongside
// the body command (spec §4.0). The head points where the belief the next decision needs is
// oldest: each direction the neck can take (given the body command sent this cycle) is scored
// by the ages of the objects its view cone would show, the ball weighted most and nearer
// players more than far ones; the ball must stay in the cone once it has gone unseen for
// kBallSeeEvery cycles (or at once when it is near), so it is never lost for long in play.
// The width is narrow (a see every cycle in synch mode, spec §8.2) near the ball, normal
// otherwise.
#pragma once
#include <optional>

#include "agents/world_model/own_frame.hpp"
#include "sim/command.hpp"

namespace agents::team_play {

/// The ball is kept in view when unseen for this many cycles.
inline constexpr int kBallSeeEvery = 2;
/// Within this distance of the ball it is kept in view every cycle, and the view is narrow.
inline constexpr double kNearBallDistance = 15.0;

/// The neck direction (relative to the body after `body`) that looks where the belief is
/// oldest, under the ball rule above; radians.
double best_neck_direction(const world_model::OwnFrame& f, const std::optional<sim::Command>& body);

/// The turn_neck that points the head there (none within a degree).
std::optional<sim::Command> choose_neck(const world_model::OwnFrame& f, const std::optional<sim::Command>& body);

/// The change_view the player needs, if any.
std::optional<sim::Command> choose_view(const world_model::OwnFrame& f);

}  // namespace agents::team_play
