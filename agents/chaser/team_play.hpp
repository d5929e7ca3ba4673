// Deductions every chaser player makes identically from the same world, so that the
// team agrees without talking: who chases the ball, who takes a set play, where the
// offside line is.
#pragma once
#include "agents/chaser/own_frame.hpp"

namespace agents::chaser {

/// Own penalty area in the own frame (x <= -36, |y| <= 20.16), shrunk by `margin`.
bool in_own_penalty_area(sim::Vec2 p, double margin = 0.0);

/// The teammate that intercepts: the fewest cycles to the ball, ties to the lower unum.
/// The goalie takes part only when it would intercept inside its penalty area; the
/// player numbered `excluded` (a set-play taker that must not touch the ball again) does not.
/// Returns 0 when nobody can.
int team_chaser(const OwnFrame& f, int excluded);

/// team_chaser(f, excluded) == f.me().unum, found without working out every teammate's
/// interception in full: each is searched only up to this player's own interception cycle.
bool is_team_chaser(const OwnFrame& f, int excluded);

/// The teammate that takes our set play: the goalie for goal kicks and when it holds
/// the ball, otherwise the field player nearest the ball (ties to the lower unum).
int set_play_taker(const OwnFrame& f);

/// The x our players must stay behind (own frame): max(second-largest opponent x, ball x, 0),
/// as the offside referee computes it (spec §7.7).
double offside_line(const OwnFrame& f);

}  // namespace agents::chaser
