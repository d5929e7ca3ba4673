#include "agents/skills/tackle.hpp"

#include <algorithm>
#include <cmath>

namespace agents::skills {
namespace {

/// Tackle distance below which rcss fails the tackle at once (spec §4.6).
constexpr double kNoTackleDist = 1.0e-5;

/// The ball's offset from the tackler in its body frame (rcss rotates the offset by −body).
sim::Vec2 body_offset(const Mover& tackler, sim::Vec2 ball) { return (ball - tackler.pos).rotated(-tackler.body); }

bool has_ball(const sim::ServerParams& sp, const Mover& m, sim::Vec2 ball) {
  const double area = m.type->kickable_area(sp.ball_size);
  return (ball - m.pos).r2() <= area * area;
}

/// Whether `victim` stands where a tackle charges it (spec §7.10): no farther than the ball,
/// in front of the tackler within the two bodies' width of the tackler→ball line, and facing
/// within 90 degrees of that line.
bool in_the_way(const Mover& tackler, sim::Vec2 ball, const Mover& victim) {
  const double ball_angle = (ball - tackler.pos).th();
  sim::Vec2 rel = victim.pos - tackler.pos;
  if (rel.r2() > (tackler.pos - ball).r2()) return false;
  rel = rel.rotated(-ball_angle);
  if (rel.x < 0.0 || std::fabs(rel.y) > victim.type->player_size + tackler.type->player_size) return false;
  return std::fabs(sim::normalize_angle(victim.body - ball_angle)) <= sim::kPi * 0.5;
}

}  // namespace

double tackle_probability(const sim::ServerParams& sp, const Mover& tackler, sim::Vec2 ball, bool intentional_foul) {
  const sim::Vec2 b = body_offset(tackler, ball);
  const double dist = b.x > 0.0 ? sp.tackle_dist : sp.tackle_back_dist;
  if (std::fabs(dist) <= kNoTackleDist) return 0.0;
  const double exponent = intentional_foul ? sp.foul_exponent : sp.tackle_exponent;
  const double fail =
      std::pow(std::fabs(b.x) / dist, exponent) + std::pow(std::fabs(b.y) / sp.tackle_width, exponent);
  return fail >= 1.0 ? 0.0 : 1.0 - fail;
}

bool foul_applies(const sim::ServerParams& sp, sim::Vec2 ball, std::span<const Mover> opponents) {
  return std::any_of(opponents.begin(), opponents.end(), [&](const Mover& o) { return has_ball(sp, o, ball); });
}

sim::Vec2 tackle_accel(const sim::ServerParams& sp, const Mover& tackler, sim::Vec2 ball, double dir) {
  const double angle = sim::deg2rad(std::clamp(sim::rad2deg(sim::normalize_angle(dir - tackler.body)), sp.minmoment,
                                               sp.maxmoment));
  double eff = (sp.max_back_tackle_power +
                (sp.max_tackle_power - sp.max_back_tackle_power) * (1.0 - std::fabs(angle) / sim::kPi)) *
               sp.tackle_power_rate;
  // A ball off the body's axis gets less of the push.
  eff *= 1.0 - 0.5 * std::fabs(body_offset(tackler, ball).th()) / sim::kPi;
  return sim::Vec2::polar(eff, angle + tackler.body);
}

sim::Vec2 tackle_ball_velocity(const sim::ServerParams& sp, const Mover& tackler, const BallState& ball, double dir) {
  sim::Vec2 a = tackle_accel(sp, tackler, ball.pos, dir);
  if (a.is_zero()) return ball.vel;
  if (a.r() > sp.ball_accel_max) a = a.normalized(sp.ball_accel_max);
  sim::Vec2 v = ball.vel + a;
  if (v.r() > sp.ball_speed_max) v = v.normalized(sp.ball_speed_max);
  return v;
}

sim::Command tackle_toward(const sim::ServerParams& sp, const Mover& tackler, double dir, bool foul) {
  const double d = std::clamp(sim::rad2deg(sim::normalize_angle(dir - tackler.body)), sp.minmoment, sp.maxmoment);
  return sim::Command::tackle(d, foul);
}

TackleAim best_tackle_dir(const sim::ServerParams& sp, const Mover& tackler, const BallState& ball, double wanted_dir,
                          int steps) {
  TackleAim best;
  double best_off = 1e9;
  for (int k = 0; k < steps; ++k) {
    const double dir = sim::normalize_angle(tackler.body - sim::kPi + 2.0 * sim::kPi * k / steps);
    const sim::Vec2 v = tackle_ball_velocity(sp, tackler, ball, dir);
    const double off = v.is_zero() ? sim::kPi : std::fabs(sim::normalize_angle(v.th() - wanted_dir));
    // Nearest direction first, then the faster ball.
    if (off < best_off - 1e-12 || (off < best_off + 1e-12 && v.r2() > best.ball_vel.r2())) {
      best_off = off;
      best = {dir, v};
    }
  }
  return best;
}

FoulRisk foul_risk(const sim::ServerParams& sp, const Mover& tackler, sim::Vec2 ball,
                   std::span<const TackleVictim> opponents, bool intentional_foul, bool tackler_has_yellow) {
  const double detect = tackler.type->foul_detect_probability;
  const double red = sp.red_card_probability;
  // Probabilities that no victim gives a call, a yellow (or worse), a red.
  double no_call = 1.0, no_yellow = 1.0, no_red = 1.0;
  for (const TackleVictim& v : opponents) {
    if (!has_ball(sp, v.player, ball)) continue;
    const bool charged = v.dashing && in_the_way(tackler, ball, v.player);
    if (intentional_foul) {
      // Every victim is frozen and the foul is detected with `detect`; a detected foul on a
      // victim in the way is a yellow, or a red with `red`.
      no_call *= 1.0 - detect;
      if (charged) {
        no_yellow *= 1.0 - detect;
        no_red *= 1.0 - detect * red;
      }
    } else if (charged) {
      // A charge on a dashing victim in the way is called with `detect`; a called one is a
      // yellow with `red`.
      no_call *= 1.0 - detect;
      no_yellow *= 1.0 - detect * red;
    }
  }
  FoulRisk risk{1.0 - no_call, 1.0 - no_yellow, 1.0 - no_red};
  if (tackler_has_yellow) risk.red = risk.yellow;  // a second yellow is a red
  return risk;
}

}  // namespace agents::skills
