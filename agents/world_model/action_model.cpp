#include "agents/world_model/action_model.hpp"

#include <algorithm>
#include <cmath>

namespace agents::world_model {

double kick_rate(const sim::PlayerType& type, const sim::ServerParams& sp, sim::Vec2 ball_rel, double body) {
  const double dir_diff = std::fabs(sim::normalize_angle(ball_rel.th() - body));
  const double dist_ball = ball_rel.r() - type.player_size - sp.ball_size;
  return type.kick_power_rate *
         std::max(0.0, 1.0 - 0.25 * dir_diff / sim::kPi - 0.25 * dist_ball / type.kickable_margin);
}

sim::Vec2 kicked_ball_velocity(const sim::PlayerType& type, const sim::ServerParams& sp, sim::Vec2 ball_rel,
                               sim::Vec2 ball_vel, double body, double power, double dir_deg) {
  power = std::clamp(power, sp.minpower, sp.maxpower);
  dir_deg = std::clamp(dir_deg, sp.minmoment, sp.maxmoment);
  sim::Vec2 accel = sim::Vec2::polar(power * kick_rate(type, sp, ball_rel, body), sim::deg2rad(dir_deg) + body);
  if (accel.is_zero()) return ball_vel;
  if (accel.r() > sp.ball_accel_max) accel = accel.normalized(sp.ball_accel_max);
  sim::Vec2 v = ball_vel + accel;
  if (v.r() > sp.ball_speed_max) v = v.normalized(sp.ball_speed_max);
  return v;
}

double turned_body(const sim::PlayerType& type, const sim::ServerParams& sp, double body, double moment, double speed) {
  moment = std::clamp(moment, sp.minmoment, sp.maxmoment);
  return sim::normalize_angle(body + sim::deg2rad(moment) / (1.0 + type.inertia_moment * speed));
}

double turned_neck(const sim::ServerParams& sp, double neck, double moment) {
  moment = std::clamp(moment, sp.minneckmoment, sp.maxneckmoment);
  return std::clamp(neck + sim::deg2rad(moment), sim::deg2rad(sp.minneckang), sim::deg2rad(sp.maxneckang));
}

sim::Vec2 dash_accel(const sim::PlayerType& type, const sim::ServerParams& sp, double body, double power,
                     double dir_deg, double effort) {
  power = std::clamp(power, sp.min_dash_power, sp.max_dash_power);
  dir_deg = std::clamp(dir_deg, sp.min_dash_angle, sp.max_dash_angle);
  if (sp.dash_angle_step >= sim::kEps) dir_deg = sp.dash_angle_step * std::rint(dir_deg / sp.dash_angle_step);
  const double a = std::fabs(dir_deg);
  const double rate = std::clamp(a > 90.0 ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (a - 90.0) / 90.0)
                                          : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - a / 90.0),
                                 0.0, 1.0);
  return sim::Vec2::polar(std::fabs(effort * power * rate * type.dash_power_rate),
                          sim::normalize_angle(body + sim::deg2rad(dir_deg)));
}

}  // namespace agents::world_model
