#include "agents/skills/opponent_reach.hpp"

#include <algorithm>

#include "agents/skills/kick_area.hpp"

namespace agents::skills {

double run_distance(const sim::ServerParams& sp, const Mover& m, int cycles) {
  const sim::PlayerType& t = *m.type;
  const double accel = std::min(sp.player_accel_max, sp.max_dash_power * t.dash_power_rate * m.effort);
  double speed = 0.0, dist = 0.0;
  for (int k = m.idle_cycles; k < cycles; ++k) {
    speed = std::min(speed + accel, t.player_speed_max);
    dist += speed;
    speed *= t.player_decay;
  }
  return dist;
}

double reach_margin(const sim::ServerParams& sp, const Mover& m, sim::Vec2 ball, int cycles) {
  const double dist = (ball - drifted(m, cycles)).r();
  return dist - m.type->kickable_area(sp.ball_size) - run_distance(sp, m, cycles);
}

}  // namespace agents::skills
