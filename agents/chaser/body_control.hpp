// Low-level skills of the chaser: one body command toward a point, a direction or a
// wanted ball velocity, from the rcss command model (spec §4.1, §4.2, §4.5).
#pragma once
#include <optional>

#include "agents/chaser/views.hpp"
#include "sim/command.hpp"

namespace agents::chaser {

/// Stamina below which dashes are throttled to what the player recovers per cycle, so that
/// it stays above recover_dec_thr·stamina_max (2400 by default) and keeps its recovery.
inline constexpr double kStaminaReserve = 2800.0;

/// `wanted` power, or the sustainable power (recovery·stamina_inc_max) when the dash
/// would eat into the reserve.
double dash_power_budget(const PlayerView& me, double wanted);

/// The turn that points the body at `target` (none when it already does within `tolerance` rad).
std::optional<sim::Command> face(const PlayerView& me, sim::Vec2 target, double tolerance);

/// One command moving `me` toward `target`: none within `arrive` metres; a turn when the
/// body points off the target; otherwise a dash of `power` (budgeted).
std::optional<sim::Command> go_to(const PlayerView& me, sim::Vec2 target, double arrive, double power);

/// One command moving `me` toward a near `target` without turning: none within `arrive`
/// metres, otherwise a dash of `power` (budgeted) in the target's direction relative to
/// the body (rcss dashes in any direction, slower sideways and backwards, spec §4.1).
std::optional<sim::Command> step_to(const PlayerView& me, sim::Vec2 target, double arrive, double power);

/// The kick that gives the ball velocity `wanted` (own frame), or, when one kick cannot,
/// the fastest ball velocity along `wanted`'s direction. Requires the ball kickable.
sim::Command kick_to_velocity(const OwnFrame& f, const PlayerView& me, sim::Vec2 wanted);

/// The first speed a ball needs to travel `distance` and still move at `end_speed`
/// (noise-free decay): end_speed + distance·(1 - ball_decay).
double ball_speed_for(double distance, double end_speed, double ball_decay);

}  // namespace agents::chaser
