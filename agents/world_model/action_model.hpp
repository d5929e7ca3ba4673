// What one's own commands do, noise-free, from the rcss command model (spec §4.1, §4.2,
// §4.5, §3.4): a client knows the formulas and its own type, so it predicts the effect of
// what it sent. Shared by the world model's dead reckoning and the agents' skills.
#pragma once
#include "sim/params.hpp"
#include "sim/player_type.hpp"
#include "sim/vec2.hpp"

namespace agents::world_model {

/// The kick power rate for a ball at `ball_rel` (global offset from the player) with body
/// angle `body`: kick_power_rate·(1 - 0.25·dir_diff/pi - 0.25·dist_ball/kickable_margin),
/// never below 0. The ball's acceleration is power times this.
double kick_rate(const sim::PlayerType& type, const sim::ServerParams& sp, sim::Vec2 ball_rel, double body);

/// The ball's velocity right after a kick (power, dir in degrees relative to the body) and
/// the step's caps (ball_accel_max on the push, ball_speed_max on the speed), before its decay.
sim::Vec2 kicked_ball_velocity(const sim::PlayerType& type, const sim::ServerParams& sp, sim::Vec2 ball_rel,
                               sim::Vec2 ball_vel, double body, double power, double dir_deg);

/// The body angle after a turn of `moment` degrees at speed `speed` (the mean of its noise).
double turned_body(const sim::PlayerType& type, const sim::ServerParams& sp, double body, double moment, double speed);

/// The neck angle (radians, relative to the body) after a turn_neck of `moment` degrees.
double turned_neck(const sim::ServerParams& sp, double neck, double moment);

/// The acceleration of a forward two-leg dash of `power` in direction `dir_deg` (relative
/// to the body) with `effort` (spec §4.1: dir_rate, dash_power_rate), before the step's caps.
sim::Vec2 dash_accel(const sim::PlayerType& type, const sim::ServerParams& sp, double body, double power,
                     double dir_deg, double effort);

}  // namespace agents::world_model
