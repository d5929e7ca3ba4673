#include <algorithm>
#include <cmath>
#include <vector>

#include "agents/rules/plays.hpp"
#include "agents/rules/thresholds.hpp"
#include "sim/field.hpp"

namespace agents::rules {
namespace {

namespace field = sim::field;

/// Shot targets across the goal mouth: this far inside each post, and the spots between.
constexpr double kShotPostMargin = 0.8;
constexpr int kShotTargets = 7;

/// Cycles a ball from `from` at `vel` needs to cross x = goal line (kUnreachable: never).
int cycles_to_goal_line(sim::Vec2 from, sim::Vec2 vel, double decay) {
  sim::Vec2 p = from, v = vel;
  for (int t = 1; t <= 60; ++t) {
    p += v;
    v *= decay;
    if (p.x >= field::kPitchHalfLength) return t;
    if (v.r() < 0.05) break;
  }
  return skills::kUnreachable;
}

std::optional<sim::Command> shoot(const Context& c, bool pressed) {
  const sim::Vec2 ball = c.f.ball;
  const sim::Vec2 goal{field::kPitchHalfLength, 0.0};
  const double dist = (goal - ball).r();
  if (dist > kShootRange) return std::nullopt;
  const double half = c.sp().goal_width / 2.0 - kShotPostMargin;
  const int kicks = pressed ? 1 : 2;
  int best_margin = -1000;
  sim::Vec2 best_target;
  double best_speed = 0.0;
  // The reachable speed hardly differs across the mouth: one search, for its middle.
  const double speed = c.max_speed(goal, kicks);
  if (speed <= 0.5) return std::nullopt;
  for (int i = 0; i < kShotTargets; ++i) {
    const sim::Vec2 target{field::kPitchHalfLength, -half + 2.0 * half * i / (kShotTargets - 1)};
    const sim::Vec2 vel = (target - ball).normalized(speed);
    const int arrive = cycles_to_goal_line(ball, vel, c.sp().ball_decay);
    if (arrive == skills::kUnreachable) continue;
    const Race r = c.race(ball, vel, 0);
    const int margin = r.opp == skills::kUnreachable ? 100 : r.opp - arrive;
    // Prefer the bigger margin, then the target further from the middle (away from the goalie).
    if (margin > best_margin) {
      best_margin = margin;
      best_target = target;
      best_speed = speed;
    }
  }
  const int needed = dist < kCloseShotRange ? -1000 : (dist < kMidShotRange ? kMidShotMargin : kShotMargin);
  if (best_margin < needed) return std::nullopt;
  return c.kick_to(best_target, best_speed);
}

}  // namespace

double value_of(sim::Vec2 p) {
  const double wide = std::max(0.0, std::fabs(p.y) - field::kPenaltyAreaHalfWidth);
  const double in_front = p.x > field::kPenaltyAreaFrontX - 10.0 ? 0.5 * (field::kPenaltyAreaHalfWidth - std::fabs(p.y)) : 0.0;
  return p.x - 0.5 * wide + std::max(0.0, in_front);
}

std::optional<sim::Command> best_pass(const Context& c, bool pressed) {
  const sim::Vec2 ball = c.f.ball;
  const double decay = c.sp().ball_decay;
  const double floor = pressed ? value_of(ball) - 15.0 : value_of(ball) + kPassGain;
  struct Candidate {
    double value;
    sim::Vec2 target;
    int receiver;
  };
  std::vector<Candidate> candidates;
  // Lead the receiver: at its place, and a few metres ahead of it or to either side.
  static constexpr sim::Vec2 kLeads[] = {{0.0, 0.0}, {4.0, 0.0}, {8.0, 0.0}, {2.5, 3.0}, {2.5, -3.0}, {6.0, 5.0}, {6.0, -5.0}};
  for (const PlayerView& m : c.f.mates) {
    if (!m.enabled || m.unum == c.me().unum || m.goalie || m.age > kMaxReceiverAge) continue;
    // Offside is judged where the receiver stands at the kick: a ball led beyond the line
    // to an onside receiver (a through ball) is fair.
    if (m.pos.x > c.offside_x() && m.pos.x > ball.x) continue;
    for (const sim::Vec2 lead : kLeads) {
      const sim::Vec2 target = m.pos + lead;
      if (std::fabs(target.x) > field::kPitchHalfLength - 1.0 || std::fabs(target.y) > field::kPitchHalfWidth - 1.0)
        continue;
      const double dist = (target - ball).r();
      if (dist < kMinPassDistance || dist > kMaxPassDistance) continue;
      const double value = value_of(target);
      if (value > floor) candidates.push_back({value, target, m.unum});
    }
  }
  // The most valuable first; the first safe one that a kick can send is the pass.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.value > b.value; });
  for (const Candidate& k : candidates) {
    const double dist = (k.target - ball).r();
    const double wanted = kPassEndSpeed + dist * (1.0 - decay);
    const sim::Vec2 vel = (k.target - ball).normalized(wanted);
    const Race r = c.race(ball, vel, k.receiver);
    if (r.mate == skills::kUnreachable || r.opp - r.mate < kPassSafety) continue;
    const double speed = std::min(wanted, c.max_speed(k.target, 2));
    if (speed < 0.9 * wanted) continue;
    return c.kick_to(k.target, speed);
  }
  return std::nullopt;
}

std::optional<sim::Command> play_with_ball(const Context& c) {
  const bool pressed = c.fastest_opp_cycles() <= kPressedCycles;
  if (auto s = shoot(c, pressed)) return s;
  const sim::Vec2 goal{field::kPitchHalfLength, 0.0};
  const double to_goal = (goal - c.me().pos).th();
  auto dribble_within = [&](std::initializer_list<double> offsets) -> std::optional<sim::Command> {
    for (const double off : offsets)
      if (auto d = c.dribble(sim::normalize_angle(to_goal + sim::deg2rad(off)))) return d;
    return std::nullopt;
  };
  // Unpressed, carry the ball on towards the goal while the way is open; else pass it on.
  if (!pressed)
    if (auto d = dribble_within({0.0, 20.0, -20.0})) return d;
  if (auto p = best_pass(c, pressed)) return p;
  if (pressed && c.f.ball.x < kClearZoneX) return c.clear();
  if (auto d = dribble_within({40.0, -40.0, 60.0, -60.0})) return d;
  if (c.memory.hold_cycles < kMaxHoldCycles) return c.hold();
  return c.clear();
}

sim::Command set_play_kick(const Context& c) {
  if (auto p = best_pass(c, true)) return *p;
  return c.clear();
}

}  // namespace agents::rules
