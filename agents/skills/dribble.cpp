#include "agents/skills/dribble.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "agents/skills/opponent_reach.hpp"
#include "agents/world_model/action_model.hpp"

namespace agents::skills {
namespace {

/// Reach margin given when no opponent is near.
constexpr double kNoOpponent = 1.0e9;
/// Reach margin (m) beyond which an opponent no longer lowers a hold-and-turn place's value.
constexpr double kSafetyCap = 1.0;
/// Value per m/cycle of the ball's leftover speed after a hold-and-turn (a slow ball is easier to keep).
constexpr double kSpeedWeight = -0.5;

/// The least margin of a ball at `b` out of the discs.
double least_margin(const std::vector<ReachDisc>& discs, sim::Vec2 b) {
  double m = kNoOpponent;
  for (const ReachDisc& d : discs) m = std::min(m, d.margin(b));
  return m;
}

/// The opponents' reach discs `cycle` cycles from now.
std::vector<ReachDisc> discs_at(const sim::ServerParams& sp, std::span<const Mover> opponents, int cycle) {
  std::vector<ReachDisc> out;
  for (const Mover& o : opponents) out.push_back(reach_disc(sp, o, cycle));
  return out;
}

/// One step of a player dashing with push `accel` (spec §3.4: the caps, then move and decay).
void dash_step(const sim::ServerParams& sp, const sim::PlayerType& t, sim::Vec2 accel, sim::Vec2& pos, sim::Vec2& vel) {
  if (!accel.is_zero()) {
    if (accel.r() > sp.player_accel_max) accel = accel.normalized(sp.player_accel_max);
    vel += accel;
    if (vel.r() > t.player_speed_max) vel = vel.normalized(t.player_speed_max);
  }
  pos += vel;
  vel *= t.player_decay;
}

/// The dash direction (degrees, relative to the body) toward `dir`, as rcss rounds it.
double dash_dir_toward(const sim::ServerParams& sp, double body, double dir) {
  double d = std::clamp(sim::rad2deg(sim::normalize_angle(dir - body)), sp.min_dash_angle, sp.max_dash_angle);
  if (sp.dash_angle_step >= sim::kEps) d = sp.dash_angle_step * std::rint(d / sp.dash_angle_step);
  return d;
}

}  // namespace

DribblePlan kick_and_run(const KickArea& area, const Mover& me, const BallState& ball, double dir, int dashes,
                         std::span<const Mover> opponents) {
  DribblePlan plan;
  const sim::ServerParams& sp = area.sp();
  const sim::PlayerType& t = area.type();
  const sim::Vec2 rel0 = ball.pos - me.pos;
  if (dashes < 1 || rel0.r() > area.kickable_dist()) return plan;
  const double inner = area.collision_dist() + kBodyClearance;
  const double outer = area.kickable_dist() - kEdgeClearance;
  const sim::Vec2 u = sim::Vec2::polar(1.0, dir);

  // The dribbler: it drifts in the kick's cycle, then dashes.
  plan.dash_power = sp.max_dash_power;
  plan.dash_dir = dash_dir_toward(sp, me.body, dir);
  const sim::Vec2 dash = world_model::dash_accel(t, sp, me.body, plan.dash_power, plan.dash_dir, me.effort);
  const int last = dashes + 1;
  std::vector<sim::Vec2> at(static_cast<std::size_t>(last) + 1);
  sim::Vec2 pos = me.pos, vel = me.vel;
  at[0] = pos;
  for (int k = 0; k < last; ++k) {
    dash_step(sp, t, k == 0 ? sim::Vec2{} : dash, pos, vel);
    at[static_cast<std::size_t>(k) + 1] = pos;
  }

  // The first speed that puts the ball mid-way across the kickable area, ahead, at `last`.
  const double travel = (1.0 - std::pow(sp.ball_decay, last)) / (1.0 - sp.ball_decay);
  const double ahead = 0.5 * (inner + outer);
  const double speed = (ahead + (at[static_cast<std::size_t>(last)] - ball.pos).dot(u)) / travel;
  if (speed <= 0.0 || speed > sp.ball_speed_max) return plan;
  const sim::Vec2 v = u * speed;
  const sim::Vec2 push = v - ball.vel;
  if (push.r() > max_kick_accel(sp, t, rel0, me.body, push.th()) * (1.0 + 1e-9)) return plan;
  const auto kick = kick_for_accel(sp, t, rel0, me.body, push);
  if (!kick) return plan;

  // Follow the ball until it is kickable again; it must not touch the dribbler before.
  double safety = kNoOpponent;
  std::vector<ReachTrack> tracks;
  for (const Mover& o : opponents) tracks.emplace_back(sp, o);
  sim::Vec2 b = ball.pos, w = v;
  for (int k = 1; k <= last; ++k) {
    b += w;
    w *= sp.ball_decay;
    const sim::Vec2 me_k = at[static_cast<std::size_t>(k)];
    const double d = (b - me_k).r();
    for (ReachTrack& track : tracks) safety = std::min(safety, track.next().margin(b));
    if (d < inner) return plan;
    if (d > area.kickable_dist()) continue;
    if (d > outer) return plan;  // caught only at the very edge: too risky
    plan.valid = true;
    plan.kick = *kick;
    plan.dashes = k - 1;
    plan.catch_cycle = k;
    plan.ball_vel = v;
    plan.catch_ball = b;
    plan.catch_me = me_k;
    plan.safety = safety;
    return plan;
  }
  return plan;
}

DribblePlan best_kick_and_run(const KickArea& area, const Mover& me, const BallState& ball, double dir,
                              std::span<const Mover> opponents, int max_dashes) {
  DribblePlan best;
  for (int n = 1; n <= max_dashes; ++n) {
    const DribblePlan p = kick_and_run(area, me, ball, dir, n, opponents);
    if (p.valid && p.safety >= 0.0 && (!best.valid || p.dashes > best.dashes)) best = p;
  }
  return best;
}

TurnWithBall turn_with_ball(const KickArea& area, const Mover& me, const BallState& ball, double dir,
                            std::span<const Mover> opponents) {
  TurnWithBall out;
  const sim::ServerParams& sp = area.sp();
  const sim::PlayerType& t = area.type();
  const sim::Vec2 rel0 = ball.pos - me.pos;
  if (rel0.r() > area.kickable_dist()) return out;
  const double inner = area.collision_dist() + kBodyClearance;
  const double outer = area.kickable_dist() - kEdgeClearance;
  const double wanted = sim::rad2deg(sim::normalize_angle(dir - me.body));
  // The moment that turns by `wanted` at speed `speed` (spec §4.2), within the limits.
  const auto moment_at = [&](double speed) {
    return std::clamp(wanted * (1.0 + t.inertia_moment * speed), sp.minmoment, sp.maxmoment);
  };
  const sim::Vec2 p1 = drifted(me, 1), p2 = drifted(me, 2);
  const std::vector<ReachDisc> discs1 = discs_at(sp, opponents, 1), discs2 = discs_at(sp, opponents, 2);

  // Turn now: the ball rolls on and must stay kickable, clear of the body.
  {
    const double speed = me.vel.r();
    const sim::Vec2 b1 = ball.pos + ball.vel;
    const double d = (b1 - p1).r();
    if (d >= inner && d <= outer) {
      out.valid = true;
      out.kick_first = false;
      out.turn = sim::Command::turn(moment_at(speed));
      out.body_after = world_model::turned_body(t, sp, me.body, out.turn.a, speed);
      out.cycles = 1;
      out.ball_after = b1;
      out.safety = least_margin(discs1, b1);
      if (out.safety >= 0.0) return out;
    }
  }

  // Kick now, turn next cycle: the ball waits at a place of the turned body's grid.
  const double speed1 = me.vel.r() * t.player_decay;
  const double moment = moment_at(speed1);
  const double body_after = world_model::turned_body(t, sp, me.body, moment, speed1);
  const double c = std::cos(body_after), s = std::sin(body_after);
  TurnWithBall best;
  double best_value = -1e18;
  for (const KickPlace& place : area.places()) {
    const sim::Vec2 b2 = p2 + sim::Vec2{place.rel.x * c - place.rel.y * s, place.rel.x * s + place.rel.y * c};
    const sim::Vec2 w = (b2 - ball.pos) / (1.0 + sp.ball_decay);
    if (w.r() > sp.ball_speed_max) continue;
    const sim::Vec2 b1 = ball.pos + w;
    const double d1 = (b1 - p1).r();
    if (d1 < inner) continue;
    const sim::Vec2 push = w - ball.vel;
    if (push.r() > max_kick_accel(sp, t, rel0, me.body, push.th()) * (1.0 + 1e-9)) continue;
    const double safety = std::min(least_margin(discs1, b1), least_margin(discs2, b2));
    // Strong places for the next kick, safe, with a slow ball.
    const double value = place.max_accel / sp.ball_accel_max + std::min(safety, kSafetyCap) +
                         kSpeedWeight * w.r() * sp.ball_decay * sp.ball_decay;
    if (value <= best_value) continue;
    const auto kick = kick_for_accel(sp, t, rel0, me.body, push);
    if (!kick) continue;
    best_value = value;
    best.valid = true;
    best.kick_first = true;
    best.kick = *kick;
    best.turn = sim::Command::turn(moment);
    best.body_after = body_after;
    best.cycles = 2;
    best.ball_after = b2;
    best.safety = safety;
  }
  if (best.valid && (!out.valid || best.safety > out.safety)) return best;
  return out;
}

}  // namespace agents::skills
