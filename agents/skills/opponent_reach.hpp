// How far another player can get in a few cycles, noise-free and without turning: the
// simple reach estimate the ball skills use to keep the ball away from opponents. It is an
// upper bound on a straight run (full dashes from rest, as if already facing the right way),
// on top of the drift the player's velocity gives it anyway.
#pragma once
#include "agents/skills/mover.hpp"
#include "sim/params.hpp"

namespace agents::skills {

/// Distance `m` can run beyond its drift in `cycles` cycles: full dashes (max_dash_power at
/// effort `m.effort`, capped by player_accel_max and the type's speed) from rest, after its
/// idle cycles.
double run_distance(const sim::ServerParams& sp, const Mover& m, int cycles);

/// By how much a ball at `ball`, `cycles` cycles from now, is out of `m`'s reach then (its
/// kickable area around its drifted position, grown by run_distance); negative when `m`
/// may have it kickable.
double reach_margin(const sim::ServerParams& sp, const Mover& m, sim::Vec2 ball, int cycles);

}  // namespace agents::skills
