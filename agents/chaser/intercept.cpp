#include "agents/chaser/intercept.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace agents::chaser {

sim::Vec2 predict_ball(sim::Vec2 pos, sim::Vec2 vel, double ball_decay, int t) {
  // Step by step, in the server's order (move, then decay), so that the prediction is
  // exactly the noise-free motion.
  for (int i = 0; i < t; ++i) {
    pos += vel;
    vel *= ball_decay;
  }
  return pos;
}

namespace {

// Top speed reachable by dashing: accel·effort/(1-decay), capped by the type's maximum.
double top_speed(const PlayerView& p, const sim::ServerParams& sp) {
  const sim::PlayerType& t = *p.type;
  return std::min(t.player_speed_max, sp.max_dash_power * t.dash_power_rate * p.effort / (1.0 - t.player_decay));
}

// Running cycles for `dist` (> reach) at `speed`, one more for the acceleration phase.
int run_cycles(double dist, double reach, double speed) {
  return static_cast<int>(std::ceil((dist - reach) / speed)) + 1;
}

// Turns needed before running along `to` (length dist > reach): none when the target lies
// within the reach cone of the body line (or 10 degrees), one when a turn at the current
// speed covers the angle, else two.
int turn_cycles(const PlayerView& p, sim::Vec2 to, double dist, double reach, const sim::ServerParams& sp) {
  const double off = std::fabs(sim::normalize_angle(to.th() - p.body));
  if (off <= std::max(sim::deg2rad(10.0), std::asin(std::min(1.0, reach / dist)))) return 0;
  const double turnable = sim::deg2rad(sp.maxmoment) / (1.0 + p.type->inertia_moment * p.vel.r());
  return off > turnable + 1e-9 ? 2 : 1;  // the margin keeps an exact half turn to one turn
}

}  // namespace

int reach_cycles(const PlayerView& p, sim::Vec2 target, double reach, const sim::ServerParams& sp) {
  // The player drifts by its (already decayed) velocity before it can act again.
  const sim::Vec2 to = target - (p.pos + p.vel);
  const double dist = to.r();
  if (dist <= reach) return 0;
  return turn_cycles(p, to, dist, reach, sp) + run_cycles(dist, reach, top_speed(p, sp));
}

std::optional<Interception> intercept_within(const OwnFrame& f, const PlayerView& p, int limit) {
  const sim::ServerParams& sp = f.sp();
  const double reach = p.kickable_area(sp.ball_size) * 0.8;
  const double speed = top_speed(p, sp);
  const sim::Vec2 start = p.pos + p.vel;
  sim::Vec2 ball = f.ball;
  sim::Vec2 vel = f.ball_vel;
  for (int t = 0; t <= kInterceptHorizon; ++t) {
    if (t > limit) return std::nullopt;
    // reach_cycles, with the turn (the costly part) worked out only when running alone fits.
    const sim::Vec2 to = ball - start;
    const double d2 = to.r2();
    if (d2 <= reach * reach) return Interception{t, ball};
    const double dist = std::sqrt(d2);
    const int run = run_cycles(dist, reach, speed);
    if (run <= t && run + turn_cycles(p, to, dist, reach, sp) <= t) return Interception{t, ball};
    ball += vel;
    vel *= sp.ball_decay;
  }
  // Beyond the horizon the ball has as good as stopped: run to where it lies.
  const int cycles = kInterceptHorizon + reach_cycles(p, ball, reach, sp);
  if (cycles > limit) return std::nullopt;
  return Interception{cycles, ball};
}

Interception intercept(const OwnFrame& f, const PlayerView& p) {
  return *intercept_within(f, p, std::numeric_limits<int>::max());
}

}  // namespace agents::chaser
