// The chaser's 4-4-2 formation, in the own frame (attacking +x).
#pragma once
#include "sim/vec2.hpp"

namespace agents::chaser {

/// Where player `unum` stands before a kick-off: in its own half, the number 10 on the
/// centre spot's edge so that it can take the kick-off.
sim::Vec2 kick_off_position(int unum);

/// Where player `unum` (2..11) stands in open play: its home position shifted with the
/// ball, kept inside the pitch and not beyond `offside_line` (the x a teammate must stay
/// behind to be onside). The goalie's position is decided by the goalie itself.
sim::Vec2 formation_position(int unum, sim::Vec2 ball, double offside_line);

}  // namespace agents::chaser
