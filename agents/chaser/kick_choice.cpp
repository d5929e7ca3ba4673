#include "agents/chaser/kick_choice.hpp"

#include <algorithm>
#include <cmath>

#include "agents/chaser/body_control.hpp"
#include "sim/field.hpp"

namespace agents::chaser {
namespace {

using sim::field::kPitchHalfLength;
using sim::field::kPitchHalfWidth;

// Distance from the nearest enabled opponent to `p`.
double opponent_clearance(const OwnFrame& f, sim::Vec2 p) {
  double best = 1e9;
  for (const PlayerView& o : f.opps)
    if (o.enabled) best = std::min(best, (o.pos - p).r());
  return best;
}

// Smallest opponent clearance along the segment a→b (sampled at quarters).
double path_clearance(const OwnFrame& f, sim::Vec2 a, sim::Vec2 b) {
  double best = 1e9;
  for (int i = 1; i <= 4; ++i) best = std::min(best, opponent_clearance(f, a + (b - a) * (i / 4.0)));
  return best;
}

bool inside_pitch(sim::Vec2 p, double margin) {
  return std::fabs(p.x) <= kPitchHalfLength - margin && std::fabs(p.y) <= kPitchHalfWidth - margin;
}

// The most open of the directions `base + k·step` (k = 0, ±1, ... ±n) for a ball
// travelling `length` metres; each degree away from `base` costs a little, so that ties
// go forward. Directions that leave the pitch are skipped; `base` if all do.
double open_direction(const OwnFrame& f, double base, double step, int n, double length) {
  double best_dir = base;
  double best_score = -1e9;
  for (int k = -n; k <= n; ++k) {
    const double dir = base + k * step;
    const sim::Vec2 end = f.ball + sim::Vec2::polar(length, dir);
    if (!inside_pitch(end, 1.5)) continue;
    const double score = std::min(path_clearance(f, f.ball, end), 8.0) - std::fabs(k * step) * 2.0;
    if (score > best_score) {
      best_score = score;
      best_dir = dir;
    }
  }
  return best_dir;
}

}  // namespace

sim::Command shoot(const OwnFrame& f, const PlayerView& me, sim::Vec2 goal) {
  // Aim one metre inside the post on the side away from the goalie defending `goal`.
  double keeper_y = 0.0;
  double keeper_d2 = 1e18;
  for (const PlayerView& o : f.opps) {
    if (!o.enabled || !o.goalie) continue;
    const double d2 = (o.pos - goal).r2();
    if (d2 < keeper_d2) {
      keeper_d2 = d2;
      keeper_y = o.pos.y;
    }
  }
  const double post = f.sp().goal_width / 2.0 - 1.0;
  const sim::Vec2 aim{goal.x, keeper_y > 0.0 ? -post : post};
  return kick_to_velocity(f, me, (aim - f.ball).normalized(f.sp().ball_speed_max));
}

sim::Command dribble(const OwnFrame& f, const PlayerView& me, sim::Vec2 goal) {
  const double dir = open_direction(f, (goal - f.ball).th(), sim::deg2rad(20.0), 4, 6.0);
  // A free run allows a longer kick; near opponents the ball stays close.
  const double clearance = path_clearance(f, f.ball, f.ball + sim::Vec2::polar(8.0, dir));
  const double speed = clearance > 8.0 ? 1.4 : 0.9;
  return kick_to_velocity(f, me, sim::Vec2::polar(speed, dir));
}

sim::Command clear(const OwnFrame& f, const PlayerView& me, double base_dir) {
  const double dir = open_direction(f, base_dir, sim::deg2rad(15.0), 5, 25.0);
  return kick_to_velocity(f, me, sim::Vec2::polar(f.sp().ball_accel_max, dir));
}

std::optional<sim::Command> pass(const OwnFrame& f, const PlayerView& me, double offside_x, double max_back) {
  const PlayerView* best = nullptr;
  double best_score = -1e9;
  for (const PlayerView& m : f.mates) {
    if (!m.enabled || m.goalie || m.unum == me.unum) continue;
    const double d = (m.pos - f.ball).r();
    if (d < 5.0 || d > 30.0 || m.pos.x < f.ball.x - max_back || m.pos.x > offside_x) continue;
    const double lane = path_clearance(f, f.ball, m.pos);
    const double free = opponent_clearance(f, m.pos);
    if (lane < 2.5 || free < 4.0) continue;
    const double score = 0.3 * (m.pos.x - f.ball.x) + std::min(free, 10.0) + std::min(lane, 6.0);
    if (score > best_score) {
      best_score = score;
      best = &m;
    }
  }
  if (best == nullptr) return std::nullopt;
  const sim::Vec2 to = best->pos - f.ball;
  const double speed = std::min(ball_speed_for(to.r(), 0.7, f.sp().ball_decay), f.sp().ball_accel_max);
  return kick_to_velocity(f, me, to.normalized(speed));
}

sim::Command play_on_kick(const OwnFrame& f, const PlayerView& me, double offside_x) {
  const sim::Vec2 goal{kPitchHalfLength, 0.0};
  if ((goal - f.ball).r() < kShootDistance) return shoot(f, me, goal);
  const double pressure = opponent_clearance(f, f.ball);
  if (f.ball.x < -25.0 && pressure < 4.0) return clear(f, me);
  if (pressure < 3.0)
    if (auto p = pass(f, me, offside_x, 5.0)) return *p;
  return dribble(f, me, goal);
}

sim::Command set_play_kick(const OwnFrame& f, const PlayerView& me, double offside_x) {
  const sim::Vec2 goal{kPitchHalfLength, 0.0};
  // Set plays may go back: a kick-off has nobody ahead of the ball.
  if (auto p = pass(f, me, offside_x, 25.0)) return *p;
  const double dir = open_direction(f, (goal - f.ball).th(), sim::deg2rad(15.0), 5, 20.0);
  return kick_to_velocity(f, me, sim::Vec2::polar(ball_speed_for(20.0, 0.5, f.sp().ball_decay), dir));
}

}  // namespace agents::chaser
