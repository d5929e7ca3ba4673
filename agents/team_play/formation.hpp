// The team's formation: eleven slots in lines (goalie, defenders, midfielders, forwards), each
// with a role, and the home position of every slot for a ball position. Two layouts of the same
// 4-3-3: Attack (long, wide: the lines 13.5 and 10.5 m apart) when our side controls the ball,
// Defend (compact, narrow) otherwise. Home positions follow the ball: the block's middle line
// moves with ball.x scaled so that the front line just reaches x = kMaxX at the opponent's goal
// line, and each line slides towards the ball's y. Own frame throughout (the team attacks +x).
#pragma once
#include <array>

#include "sim/vec2.hpp"
#include "sim/world.hpp"

namespace agents::team_play {

enum class Line { Goalie, Defender, Midfielder, Forward };

/// A slot's place in its line, from the left touchline (y < 0) to the right one.
enum class Flank { Left, Centre, Right };

struct Role {
  Line line = Line::Goalie;
  Flank flank = Flank::Centre;
  int index = 0;       ///< position within the line, 0 at the left (y < 0)
  int line_size = 1;
};

enum class Layout { Attack, Defend };

/// The role of `unum` (1..11): 1 the goalie, 2-5 defenders, 6-8 midfielders, 9-11 forwards,
/// each line numbered from the left.
Role role_of(int unum);

/// The front line's x when the ball is on the opponent's goal line.
inline constexpr double kMaxX = 50.0;
/// The widest |y| any home position takes.
inline constexpr double kMaxY = 30.0;
/// Offside margin: attackers wait this far behind the offside line.
inline constexpr double kOffsideBuffer = 1.0;
/// The goalie's home (own frame).
inline constexpr sim::Vec2 kGoalieHome{-48.0, 0.0};

/// The home position of `unum` for the ball at `ball`, in `layout`, before the offside rule.
sim::Vec2 home_position(int unum, sim::Vec2 ball, Layout layout);

/// The strategic position: home_position, then kept `kOffsideBuffer` behind `offside_x` (an
/// attacker never waits offside), defenders never beyond the half-way line and forwards never
/// behind x = -1, as the spec's SBSP rules say.
sim::Vec2 strategic_position(int unum, sim::Vec2 ball, Layout layout, double offside_x);

/// Where `unum` stands for a kick-off (own half, outside the centre circle except the taker,
/// unum 10, and its partner, unum 9, for our kick-off).
sim::Vec2 kick_off_position(int unum, bool our_kick_off);

}  // namespace agents::team_play
