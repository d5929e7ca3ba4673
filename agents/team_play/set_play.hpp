// Where every player stands in each set play of the referee, and who takes ours. The modes
// are read through world_model::Situation; positions are in the own frame.
//  - Their set play: the strategic position of the Defend layout, pushed out of the circle the
//    referee clears around the ball (9.15 m, plus a margin so that nobody is pushed back every
//    cycle) and, at their goal kick, out of their penalty area.
//  - Our set play: the Attack layout for the ball's position; at our corner kick the forwards
//    go to the near post, the penalty spot and the far post; the taker goes to the ball.
//  - The taker: the field player who reaches the ball first by the interception table (its
//    cycles given by the caller), the goalie for goal kicks and its own free kick.
#pragma once
#include <array>

#include "agents/team_play/formation.hpp"
#include "sim/playmode.hpp"

namespace agents::team_play {

/// Radius our players keep from the ball in the other side's set plays (rcss clears 9.15 m).
inline constexpr double kSetPlayClearance = 10.0;

/// The position of `unum` in a set play (mode as read by `side`), for the ball at `ball` (own
/// frame) and the offside line `offside_x`. Not used for the taker of our set play.
sim::Vec2 set_play_position(int unum, sim::PlayMode mode, sim::Side side, sim::Vec2 ball, double offside_x);

/// The taker of our set play: the goalie (unum 1) at our goal kick and when it holds the ball
/// (goalie_free_kick); otherwise the field player with the fewest `reach_cycles` (index
/// unum-1; negative: unknown, left out), ties to the lower unum. 0 when nobody is known.
int set_play_taker(const std::array<int, sim::kTeamSize>& reach_cycles, sim::PlayMode mode, bool goalie_holds);

/// True when `ball` (own frame) is in our penalty area, shrunk by `margin`.
bool in_own_penalty_area(sim::Vec2 ball, double margin = 0.0);
/// True when `p` is in the opponent's penalty area, grown by `margin`.
bool in_their_penalty_area(sim::Vec2 p, double margin = 0.0);

}  // namespace agents::team_play
