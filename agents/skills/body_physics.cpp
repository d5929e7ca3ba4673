#include "agents/skills/body_physics.hpp"

#include <algorithm>
#include <cmath>

namespace agents::skills {
namespace {

/// Below this total stamina need a dash does nothing (rcss applyDashEffect).
constexpr double kNoDashNeed = 1.0e-5;

/// A squared length below this part of a squared cap is surely below the cap, rounding
/// included (the caps' own test takes the square root).
constexpr double kSureBelow = 0.999;

/// One leg's acceleration with stamina share `c` (rcss Leg::calcDashAccel).
sim::Vec2 leg_accel(double power_arg, double c, double rate, double effort, double dash_power_rate,
                    sim::Vec2 unit, const sim::ServerParams& sp) {
  const double power = std::clamp(power_arg < 0.0 ? -c : 2.0 * c, sp.min_dash_power, sp.max_dash_power);
  const double edp = std::fabs(effort * power * rate * dash_power_rate);
  sim::Vec2 accel{edp * unit.x, edp * unit.y};
  if (power < 0.0) accel = -accel;
  return accel;
}

/// The movement part of the step (sim integrate with no noise and no wind): the caps when
/// there is an acceleration, the angle commit, the move and the decay.
void integrate(Mover& m, sim::Vec2 accel, double body_pending, const sim::ServerParams& sp) {
  const sim::PlayerType& t = *m.type;
  if (!accel.is_zero()) {
    // The caps compare lengths; squares well below the cap's skip the square root.
    const double a2 = accel.r2();
    if (a2 >= kSureBelow * sp.player_accel_max * sp.player_accel_max && accel.r() > sp.player_accel_max)
      accel = accel.normalized(sp.player_accel_max);
    m.vel += accel;
    const double v2 = m.vel.r2();
    if (v2 >= kSureBelow * t.player_speed_max * t.player_speed_max && m.vel.r() > t.player_speed_max)
      m.vel = m.vel.normalized(t.player_speed_max);
  }
  m.body = body_pending;
  m.pos += m.vel;
  m.vel *= t.player_decay;
}

}  // namespace

double dash_direction(double dir_deg, const sim::ServerParams& sp) {
  double d = std::clamp(dir_deg, sp.min_dash_angle, sp.max_dash_angle);
  if (sp.dash_angle_step >= sim::kEps) d = sp.dash_angle_step * std::rint(d / sp.dash_angle_step);
  return d;
}

double dash_dir_rate(double dir_deg, const sim::ServerParams& sp) {
  const double a = std::fabs(dir_deg);
  return std::clamp(a > 90.0 ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (a - 90.0) / 90.0)
                             : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - a / 90.0),
                    0.0, 1.0);
}

double turn_moment(const Mover& m, double angle, const sim::ServerParams& sp) {
  return std::clamp(sim::rad2deg(angle) * (1.0 + m.type->inertia_moment * m.vel.r()), sp.minmoment, sp.maxmoment);
}

void recover_stamina(Mover& m, const sim::ServerParams& sp) {
  const sim::PlayerType& t = *m.type;
  if (m.stamina <= sp.recover_dec_thr * sp.stamina_max) {
    if (m.recovery > sp.recover_min) m.recovery -= sp.recover_dec;
    m.recovery = std::max(m.recovery, sp.recover_min);
  }
  if (m.stamina <= sp.effort_dec_thr * sp.stamina_max) {
    if (m.effort > t.effort_min) m.effort -= sp.effort_dec;
    m.effort = std::max(m.effort, t.effort_min);
  }
  if (m.stamina >= sp.effort_inc_thr * sp.stamina_max && m.effort < t.effort_max) {
    m.effort += sp.effort_inc;
    m.effort = std::min(m.effort, t.effort_max);
  }
  double inc = std::min(m.recovery * t.stamina_inc_max, sp.stamina_max - m.stamina);
  if (sp.stamina_capacity >= 0.0) inc = std::min(inc, m.capacity);
  m.stamina = std::min(m.stamina + inc, sp.stamina_max);
  if (sp.stamina_capacity >= 0.0) m.capacity = std::max(0.0, m.capacity - inc);
}

void coast(Mover& m, const sim::ServerParams& sp) {
  integrate(m, {0.0, 0.0}, m.body, sp);
  recover_stamina(m, sp);
}

void turn(Mover& m, double moment, const sim::ServerParams& sp) {
  const double a = sim::deg2rad(std::clamp(moment, sp.minmoment, sp.maxmoment));
  const double pending = sim::normalize_angle(m.body + a / (1.0 + m.type->inertia_moment * m.vel.r()));
  integrate(m, {0.0, 0.0}, pending, sp);
  recover_stamina(m, sp);
}

void dash(Mover& m, double power, double dir_deg, const sim::ServerParams& sp) {
  const double dir = dash_direction(dir_deg, sp);
  const double angle = sim::normalize_angle(m.body + sim::deg2rad(dir));
  const sim::Vec2 unit = sim::Vec2::polar(1.0, angle);
  dash(m, power, dir, unit, angle == m.body ? unit : sim::Vec2::polar(1.0, m.body), sp);
}

void dash(Mover& m, double power_arg, double dir_deg, sim::Vec2 unit, sim::Vec2 body_unit,
          const sim::ServerParams& sp) {
  const sim::PlayerType& t = *m.type;
  const double power = std::clamp(power_arg, sp.min_dash_power, sp.max_dash_power);
  const double dir = dir_deg;  // stepped by the caller
  // Both legs hold the same command; the arithmetic follows the server's two-leg form.
  const double c = power < 0.0 ? -power : power * 0.5;
  sim::Vec2 accel{0.0, 0.0};
  double pending = m.body;
  if (c + c >= kNoDashNeed) {
    const double used = std::min(c + c, m.stamina + t.extra_stamina);
    const double cl = used * c / (c + c);
    const double rate = dash_dir_rate(dir, sp);
    const sim::Vec2 v_l = m.vel + leg_accel(power, cl, rate, m.effort, t.dash_power_rate, unit, sp);
    if (cl == c) {
      // Equal shares (the right one is then the same quotient): the server's mean of the two
      // legs is v_l itself, and the body does not turn (normalize_angle(body + 0) = body).
      accel = v_l - m.vel;
      pending = sim::normalize_angle(m.body);
    } else {
      const double cr = used * c / (cl + c);
      const sim::Vec2 v_r = m.vel + leg_accel(power, cr, rate, m.effort, t.dash_power_rate, unit, sp);
      accel = (v_l + v_r) / 2.0 - m.vel;
      // Unequal leg shares (a short stamina) turn the body, as in the server.
      const double omega = (v_l.dot(body_unit) - v_r.dot(body_unit)) / (2.0 * t.player_size);
      pending = sim::normalize_angle(m.body + omega);
    }
    m.stamina = std::max(0.0, m.stamina - used);
  }
  integrate(m, accel, pending, sp);
  recover_stamina(m, sp);
}

}  // namespace agents::skills
