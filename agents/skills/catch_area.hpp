// The goalie's sure catch area (spec rcss §4.7): the ball is caught for certain when, for a
// catch direction within [min_catch_angle, max_catch_angle], it lies in the rectangle of
// length catchable_area_l·(2 − catchable_area_l_stretch) (the type's l_min) and width
// catchable_area_w in front of the body turned by that direction. Beyond l_min, up to l_max,
// a catch only succeeds with a falling probability; that band does not count here.
#pragma once
#include <optional>

#include "agents/skills/mover.hpp"
#include "sim/params.hpp"

namespace agents::skills {

/// The sure catch length l_min of a type.
double sure_catch_length(const sim::PlayerType& type, const sim::ServerParams& sp);

/// The farthest a ball can be from the goalie's centre and still lie in the sure area:
/// √(l_min² + (catchable_area_w/2)²).
double sure_catch_reach(const sim::PlayerType& type, const sim::ServerParams& sp);

/// A catch direction (degrees, for the catch command) that catches a ball at `ball` for
/// certain, or nothing. Only the geometry: the play mode, the ban and the penalty area are
/// the caller's. The middle of the possible directions is chosen, away from the edges.
std::optional<double> sure_catch_direction(const Mover& goalie, sim::Vec2 ball, const sim::ServerParams& sp);

/// True when sure_catch_direction finds a direction.
inline bool sure_catchable(const Mover& goalie, sim::Vec2 ball, const sim::ServerParams& sp) {
  return sure_catch_direction(goalie, ball, sp).has_value();
}

}  // namespace agents::skills
