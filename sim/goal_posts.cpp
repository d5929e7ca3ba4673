// Goal-post bounces of the ball and the players inside the integrator (spec §6.3, Q9).
#include <cmath>

#include "sim/field.hpp"
#include "sim/simulator.hpp"

namespace sim {
namespace {

using field::kGoalPostRadius;
using field::kPitchHalfLength;

/// The post nearest to `p`, chosen by the signs of x and y.
Vec2 nearest_post(Vec2 p, double goal_width) {
  return {(p.x >= 0.0 ? 1.0 : -1.0) * (kPitchHalfLength - kGoalPostRadius),
          (p.y >= 0.0 ? 1.0 : -1.0) * (goal_width * 0.5 + kGoalPostRadius)};
}

/// Parameter t in [0, 1] where the segment p + t*d enters the circle (c, r); < 0 if none.
double entry_time(Vec2 p, Vec2 d, Vec2 c, double r) {
  const Vec2 f = p - c;
  const double a = d.dot(d);
  const double b = 2.0 * f.dot(d);
  if (a <= 0.0 || b >= 0.0) return -1.0;  // not moving toward the post
  const double cc = f.dot(f) - r * r;
  const double disc = b * b - 4.0 * a * cc;
  if (disc < 0.0) return -1.0;
  const double t = (-b - std::sqrt(disc)) / (2.0 * a);
  return (t >= 0.0 && t <= 1.0) ? t : -1.0;
}

}  // namespace

void Simulator::goal_posts(Vec2& pos, Vec2& vel, Vec2& disp, double size, Player* player) {
  const double goal_width = model_->params.server.goal_width;
  const double radius = kGoalPostRadius + size;
  // Far from both goal lines over the whole step: no post can be touched (exact early out).
  const double reach_x = kPitchHalfLength - kGoalPostRadius - radius;
  if (std::fabs(pos.x) < reach_x && std::fabs(pos.x + disp.x) < reach_x) return;
  auto record = [&]() {
    if (player) {
      player->state |= POST_COLLIDE;
      player->collided_post = true;
    }
  };

  // 1. Overlap: push out radially and reflect the velocity's radial component.
  for (int guard = 0; guard < 4; ++guard) {
    const Vec2 c = nearest_post(pos, goal_width);
    Vec2 off = pos - c;
    if (off.r2() >= radius * radius) break;
    if (off.r() <= 0.0) off = Vec2::polar(1.0, rng_.drand(-kPi, kPi));
    Vec2 pushed = off.normalized(radius);
    while ((pushed).r2() < radius * radius) pushed *= 1.01;
    pos = c + pushed;
    if (!vel.is_zero()) {
      const double theta = (c - pos).th();
      Vec2 v = vel.rotated(-theta);
      v.x = -v.x;
      vel = v.rotated(theta);
    }
    disp = vel;
    record();
  }

  // 2. Sweep the step's displacement against the posts; bounce specularly at each hit.
  for (int guard = 0; guard < 8; ++guard) {
    const Vec2 c1 = nearest_post(pos, goal_width);
    const Vec2 c2 = nearest_post(pos + disp, goal_width);
    double t = entry_time(pos, disp, c1, radius);
    Vec2 c = c1;
    if (!(c2 == c1)) {
      const double t2 = entry_time(pos, disp, c2, radius);
      if (t2 >= 0.0 && (t < 0.0 || t2 < t)) {
        t = t2;
        c = c2;
      }
    }
    if (t < 0.0) break;
    const Vec2 hit = pos + disp * t;
    const Vec2 rem = disp * (1.0 - t);
    const Vec2 n = (hit - c).normalized(1.0);
    const Vec2 rem_reflected = rem - n * (2.0 * rem.dot(n));
    // Q9: 180 is added to an angle in radians, as rcssserver does.
    const Vec2 nudge = Vec2::polar(kEps, (c - hit).th() + 180.0);
    const double speed = vel.r();
    vel = rem_reflected.is_zero() ? (vel - n * (2.0 * vel.dot(n))) : rem_reflected.normalized(speed);
    pos = hit + nudge;
    disp = rem_reflected;
    record();
  }
}

}  // namespace sim
