// Deductions every chaser player makes the same way from its own beliefs, so that the
// team mostly agrees without talking: who chases the ball, who takes a set play, where the
// offside line is. Beliefs differ from player to player, so each rule leans toward acting:
// two players going for the ball is better than none.
#pragma once
#include "agents/chaser/views.hpp"

namespace agents::chaser {

/// Own penalty area in the own frame (x <= -36, |y| <= 20.16), shrunk by `margin`.
bool in_own_penalty_area(sim::Vec2 p, double margin = 0.0);

/// Cycles added to a teammate's interception for what this player does not know of it:
/// half the cycles since it was last seen (it may have run toward the ball since).
int stale_cycles(const PlayerView& p);

/// The teammate that intercepts: the fewest cycles to the ball (plus stale_cycles), ties to the lower unum.
/// The goalie takes part only when it would intercept inside its penalty area; the
/// player numbered `excluded` (a set-play taker that must not touch the ball again) does not.
/// Returns 0 when nobody can.
int team_chaser(const OwnFrame& f, int excluded);

/// team_chaser(f, excluded) == f.me().unum, found without working out every teammate's
/// interception in full: each is searched only up to this player's own interception cycle.
bool is_team_chaser(const OwnFrame& f, int excluded);

/// The teammate that takes our set play: the goalie for goal kicks and when it holds
/// the ball, otherwise the field player nearest the ball (ties to the lower unum), each
/// teammate's distance lengthened by half a metre per cycle unseen (at most 10 m).
int set_play_taker(const OwnFrame& f);

/// Whether this player goes for our set-play ball: it is set_play_taker, or (a field
/// player) within `margin` metres of the taker's claim. The overlap keeps two players whose
/// beliefs disagree from both waiting for the other.
bool is_set_play_taker(const OwnFrame& f, double margin);


}  // namespace agents::chaser
