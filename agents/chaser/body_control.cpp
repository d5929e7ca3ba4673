#include "agents/chaser/body_control.hpp"

#include <algorithm>
#include <cmath>

#include "agents/world_model/action_model.hpp"

namespace agents::chaser {

double dash_power_budget(const PlayerView& me, double wanted) {
  if (me.stamina - wanted >= kStaminaReserve) return wanted;
  return std::min(wanted, me.recovery * me.type->stamina_inc_max);
}

std::optional<sim::Command> face(const PlayerView& me, sim::Vec2 target, double tolerance) {
  const sim::Vec2 to = target - (me.pos + me.vel);
  if (to.is_zero()) return std::nullopt;
  const double off = sim::normalize_angle(to.th() - me.body);
  if (std::fabs(off) <= tolerance) return std::nullopt;
  // A turn's effect is divided by 1 + inertia·speed (spec §4.2); ask for that much more.
  const double moment = sim::rad2deg(off) * (1.0 + me.type->inertia_moment * me.vel.r());
  return sim::Command::turn(std::clamp(moment, -180.0, 180.0));
}

std::optional<sim::Command> go_to(const PlayerView& me, sim::Vec2 target, double arrive, double power) {
  const sim::Vec2 to = target - (me.pos + me.vel);
  const double dist = to.r();
  if (dist <= arrive) return std::nullopt;
  // Close targets need a tighter heading than far ones; never tighter than 8 degrees.
  const double tolerance = std::max(sim::deg2rad(8.0), std::atan2(arrive, dist));
  if (auto turn = face(me, target, tolerance)) return turn;
  return sim::Command::dash(dash_power_budget(me, power));
}

std::optional<sim::Command> step_to(const PlayerView& me, sim::Vec2 target, double arrive, double power) {
  const sim::Vec2 to = target - (me.pos + me.vel);
  if (to.r() <= arrive) return std::nullopt;
  const double dir = std::rint(sim::rad2deg(sim::normalize_angle(to.th() - me.body)));
  return sim::Command::dash(dash_power_budget(me, power), dir);
}

sim::Command kick_to_velocity(const OwnFrame& f, const PlayerView& me, sim::Vec2 wanted) {
  const sim::ServerParams& sp = f.sp();
  const sim::PlayerType& t = *me.type;
  // Kick efficiency of the ball's place relative to the body (spec §4.5).
  const double rate = world_model::kick_rate(t, sp, f.ball - me.pos, me.body);
  const double max_accel = std::min(sp.maxpower * rate, sp.ball_accel_max);
  const double speed = std::min(wanted.r(), sp.ball_speed_max);
  const sim::Vec2 u = wanted.normalized(1.0);
  sim::Vec2 accel = u * speed - f.ball_vel;
  if (accel.r() > max_accel) {
    // Fastest ball along u: the largest s with |s·u - v| = max_accel.
    const double uv = u.dot(f.ball_vel);
    const double disc = uv * uv - f.ball_vel.r2() + max_accel * max_accel;
    if (disc >= 0.0) {
      const double s = std::max(0.0, uv + std::sqrt(disc));
      accel = u * std::min(s, speed) - f.ball_vel;
    } else {
      accel = u * max_accel;  // cannot turn the ball onto u: push along it as hard as possible
    }
  }
  const double power = rate > 0.0 ? std::min(sp.maxpower, accel.r() / rate) : sp.maxpower;
  const double dir = sim::rad2deg(sim::normalize_angle(accel.th() - me.body));
  return sim::Command::kick(power, dir);
}

double ball_speed_for(double distance, double end_speed, double ball_decay) {
  return end_speed + distance * (1.0 - ball_decay);
}

}  // namespace agents::chaser
