#include "agents/skills/clear.hpp"

#include <algorithm>
#include <cmath>

#include "agents/skills/opponent_reach.hpp"
#include "sim/field.hpp"

namespace agents::skills {
namespace {

/// A longer kick sequence is tried in a direction only while the shorter one falls this
/// far short of ball_speed_max (m/cycle): a kick more for less gains nothing.
constexpr double kLongerKickGain = 0.1;

/// The first cycle after the last kick in which a ball leaving `from` at `vel` is beyond a
/// line of the pitch; `max_cycles` + 1 if not within `max_cycles`.
int out_of_pitch_cycle(const sim::ServerParams& sp, sim::Vec2 from, sim::Vec2 vel, int max_cycles) {
  sim::Vec2 b = from, v = vel;
  for (int k = 1; k <= max_cycles; ++k) {
    b += v;
    v *= sp.ball_decay;
    if (std::fabs(b.x) > sim::field::kPitchHalfLength || std::fabs(b.y) > sim::field::kPitchHalfWidth) return k;
  }
  return max_cycles + 1;
}

}  // namespace

int first_reach_cycle(const sim::ServerParams& sp, const Mover& opponent, sim::Vec2 from, sim::Vec2 vel, int delay,
                      int max_cycles) {
  ReachTrack track(sp, opponent);
  for (int k = 0; k < delay; ++k) track.next();
  sim::Vec2 b = from, v = vel;
  for (int k = 1; k <= max_cycles; ++k) {
    b += v;
    v *= sp.ball_decay;
    if (track.next().margin(b) <= 0.0) return k;
  }
  return max_cycles + 1;
}

ClearPlan clear_ball(const KickArea& area, const Mover& me, const BallState& ball, std::span<const Mover> opponents,
                     double base_dir, double half_width, int steps, const ReachEstimate& reach) {
  const sim::ServerParams& sp = area.sp();
  ClearPlan best;
  double best_off = 0.0;
  steps = std::max(steps, 1);
  const KickPlanner planner(area, me, ball, opponents);
  for (int k = 0; k < steps; ++k) {
    const double off = steps == 1 ? 0.0 : -half_width + 2.0 * half_width * k / (steps - 1);
    const double dir = sim::normalize_angle(base_dir + off);
    double shorter_speed = 0.0;
    for (int max_kicks = 1; max_kicks <= kMaxKicks; ++max_kicks) {
      if (shorter_speed >= sp.ball_speed_max - kLongerKickGain) break;
      const KickPlan plan = planner.plan(KickTarget::toward(dir), sp.ball_speed_max, max_kicks);
      if (plan.kicks == 0) return best;
      shorter_speed = std::max(shorter_speed, plan.speed);
      if (plan.kicks < max_kicks) continue;  // the same plan as with fewer kicks
      // The ball leaves from where the last kick finds it, kicks - 1 cycles from now.
      const sim::Vec2 from = plan.kicks == 1 ? ball.pos : plan.via[static_cast<std::size_t>(plan.kicks - 2)];
      const int delay = plan.kicks - 1;
      int safe = out_of_pitch_cycle(sp, from, plan.ball_vel, kClearHorizon);
      for (const Mover& o : opponents)
        safe = std::min(safe, reach ? reach(o, from, plan.ball_vel, delay, kClearHorizon)
                                    : first_reach_cycle(sp, o, from, plan.ball_vel, delay, kClearHorizon));
      const ClearPlan c{plan, dir, safe};
      const bool better = best.kick.kicks == 0 || c.free_cycles() > best.free_cycles() ||
                          (c.free_cycles() == best.free_cycles() &&
                           (c.kick.kicks < best.kick.kicks ||
                            (c.kick.kicks == best.kick.kicks && std::fabs(off) < std::fabs(best_off))));
      if (better) {
        best = c;
        best_off = off;
      }
    }
  }
  return best;
}

}  // namespace agents::skills
