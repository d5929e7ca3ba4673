// The value of having the ball (the planner's H at the depth limit, spec wrighteagle-agents
// §3.3, §11.3): the chance that a side in possession at a point scores before the ball is
// lost for good, in goals (the reward of a goal is 1). Own frame: we attack +x; the
// opponents' possession at p is worth -possession_value(-p) to us (their frame is ours
// turned by pi).
#pragma once
#include "sim/vec2.hpp"

namespace agents::maxq {

/// Our possession at `p` (own frame), in goals, in (0, kMaxPossessionValue].
double possession_value(sim::Vec2 p);

/// Their possession at `p` (own frame), as a value to us (≤ 0).
inline double their_possession_value(sim::Vec2 p) { return -possession_value(-p); }

/// The largest possession value (at the goal mouth): below a goal's reward.
inline constexpr double kMaxPossessionValue = 0.6;

}  // namespace agents::maxq
