// The noise-free motion of one player over one cycle, operation for operation as sim steps
// it (spec §3.4, §4.1, §4.2, §5): a cycle without a body command, a turn, a dash, and the
// stamina update at the end of the step. The skills simulate their plans with these, so a
// plan's predicted states are the simulator's own for a lone player with noise off (no
// collisions, no goal posts, no wind, slowness_on_top 1).
#pragma once
#include "agents/skills/mover.hpp"
#include "sim/params.hpp"

namespace agents::skills {

/// The dash direction after the server's clamp to [min_dash_angle, max_dash_angle] and its
/// rounding to dash_angle_step (degrees, relative to the body).
double dash_direction(double dir_deg, const sim::ServerParams& sp);

/// The dash direction rate of a direction already stepped: 1 forward, side_dash_rate at
/// ±90°, back_dash_rate at 180°, linear in between.
double dash_dir_rate(double dir_deg, const sim::ServerParams& sp);

/// The turn command (degrees, clamped to [minmoment, maxmoment]) that turns `m` by `angle`
/// radians, or as far as one turn goes: the server divides a moment by 1 + inertia·|vel|.
double turn_moment(const Mover& m, double angle, const sim::ServerParams& sp);

/// The stamina, effort, recovery and capacity update at the end of every step.
void recover_stamina(Mover& m, const sim::ServerParams& sp);

/// One cycle without a body command: drift by the velocity, decay, recover.
void coast(Mover& m, const sim::ServerParams& sp);

/// One cycle after (turn moment).
void turn(Mover& m, double moment, const sim::ServerParams& sp);

/// One cycle after (dash power dir), the classic form (both legs alike).
void dash(Mover& m, double power, double dir_deg, const sim::ServerParams& sp);

/// The same with the direction already stepped (dash_direction) and its vectors given:
/// `unit` = polar(1, normalize_angle(body + dir°)), `body_unit` = polar(1, body) (the same
/// vector when the two angles are equal, as the server takes it). Saves the trigonometry
/// in loops.
void dash(Mover& m, double power, double dir_deg, sim::Vec2 unit, sim::Vec2 body_unit, const sim::ServerParams& sp);

}  // namespace agents::skills
