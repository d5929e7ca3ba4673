// dash: the v19 two-leg model (spec §4.1). The command only records the legs; the
// acceleration and the stamina cost are applied at the start of the next step.
#include <algorithm>
#include <cmath>

#include "sim/simulator.hpp"

namespace sim {
namespace {

/// Clamps and steps one leg's arguments as the server does on receipt.
void set_leg(Leg& leg, const ServerParams& sp, double power, double dir) {
  leg.dash = true;
  leg.used = true;
  leg.power = std::clamp(power, sp.min_dash_power, sp.max_dash_power);
  double d = std::clamp(dir, sp.min_dash_angle, sp.max_dash_angle);
  if (sp.dash_angle_step >= kEps) d = sp.dash_angle_step * std::rint(d / sp.dash_angle_step);
  leg.dir = d;
}

/// Leg::calcDashAccel: the acceleration one leg contributes with stamina share `c`;
/// `dir_unit` is polar(1, normalize_angle(body + dir)), computed once by the caller.
Vec2 leg_accel(const Leg& leg, double c, const ServerParams& sp, double effort,
               double dash_power_rate, Vec2 dir_unit, double slowness) {
  const double power = std::clamp(leg.power < 0.0 ? -c : 2.0 * c, sp.min_dash_power, sp.max_dash_power);
  const double abs_dir = std::fabs(leg.dir);
  const double dir_rate = std::clamp(
      abs_dir > 90.0 ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (abs_dir - 90.0) / 90.0)
                     : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - abs_dir / 90.0),
      0.0, 1.0);
  double edp = std::fabs(effort * power * dir_rate * dash_power_rate);
  edp /= slowness;  // slowness_on_top for y < 0, else 1
  Vec2 accel{edp * dir_unit.x, edp * dir_unit.y};
  if (power < 0.0) accel = -accel;
  return accel;
}

}  // namespace

void Simulator::do_dash(Player& p, const Command& c) {
  const ServerParams& sp = model_->params.server;
  if (!c.bipedal) {
    if (p.command_done) return;
    // dashLeftLeg / dashRightLeg: each checks only its own leg.
    if (!p.leg_l.used) set_leg(p.leg_l, sp, c.left.power, c.left.dir);
    if (!p.leg_r.used) set_leg(p.leg_r, sp, c.right.power, c.right.dir);
    p.command_done = true;
  } else {
    // Q2: the bipedal form does not check command_done.
    if (c.left.given && !p.leg_l.used) {
      set_leg(p.leg_l, sp, c.left.power, c.left.dir);
      p.command_done = true;
    }
    if (c.right.given && !p.leg_r.used) {
      set_leg(p.leg_r, sp, c.right.power, c.right.dir);
      p.command_done = true;
    }
  }
  p.dash_cycles = 1;
}

void Simulator::apply_legs_effect(Player& p) {
  if (!p.leg_l.dash && !p.leg_r.dash) return;
  const ServerParams& sp = model_->params.server;
  const PlayerType& t = type_of(p);
  ++p.count.dash;
  auto need = [](const Leg& leg) {
    if (!leg.dash) return 0.0;
    return leg.power < 0.0 ? -leg.power : leg.power * 0.5;
  };
  const double c_l = need(p.leg_l);
  const double c_r = need(p.leg_r);
  const double total = c_l + c_r;
  if (total < 1.0e-5) return;
  const double used = std::min(total, p.stamina + t.extra_stamina);
  // Q3: the right share is computed with the already rescaled left share.
  const double cl = used * c_l / (c_l + c_r);
  const double cr = used * c_r / (cl + c_r);

  double slowness = 1.0;
  if (p.pos.y < 0.0)
    slowness = p.side == Side::Left ? sp.slowness_on_top_for_left_team : sp.slowness_on_top_for_right_team;
  // cos/sin of each leg's direction, computed once when the legs (and the body) agree.
  const double angle_l = normalize_angle(p.body + deg2rad(p.leg_l.dir));
  const double angle_r = normalize_angle(p.body + deg2rad(p.leg_r.dir));
  const Vec2 unit_l = Vec2::polar(1.0, angle_l);
  const Vec2 unit_r = angle_r == angle_l ? unit_l : Vec2::polar(1.0, angle_r);
  const Vec2 accel_l = leg_accel(p.leg_l, cl, sp, p.effort, t.dash_power_rate, unit_l, slowness);
  const Vec2 accel_r = leg_accel(p.leg_r, cr, sp, p.effort, t.dash_power_rate, unit_r, slowness);
  const Vec2 v_l = p.vel + accel_l;
  const Vec2 v_r = p.vel + accel_r;
  const Vec2 new_v = (v_l + v_r) / 2.0;
  p.accel += new_v - p.vel;

  // Q4: the rotation is applied whenever the left leg holds a dash.
  if (p.leg_l.dash) {
    const Vec2 u = angle_l == p.body ? unit_l : Vec2::polar(1.0, p.body);
    const double omega = (v_l.dot(u) - v_r.dot(u)) / (2.0 * t.player_size);
    const double rand = player_rand(p);
    p.body_pending = normalize_angle(p.body + (1.0 + rng_.drand(-rand, rand)) * omega);
  }
  p.stamina = std::max(0.0, p.stamina - used);
}

}  // namespace sim
