#include "agents/chaser/goalie.hpp"

#include <algorithm>
#include <cmath>

namespace agents::chaser {

sim::Vec2 guard_position(sim::Vec2 goal, sim::Vec2 ball) {
  const sim::Vec2 to_ball = ball - goal;
  const double d = std::clamp(0.25 * to_ball.r(), 1.5, 10.0);
  sim::Vec2 p = goal + to_ball.normalized(d);
  p.x = goal.x < 0.0 ? std::max(p.x, goal.x + 1.0) : std::min(p.x, goal.x - 1.0);
  return p;
}

std::optional<sim::Command> sure_catch(const OwnFrame& f, const PlayerView& me) {
  const sim::ServerParams& sp = f.sp();
  if (f.catch_ban > 0) return std::nullopt;
  const sim::Vec2 rel = f.ball - me.pos;
  const double stretch = me.type->catchable_area_l_stretch;
  const double sure_length = sp.catchable_area_l * (2.0 - stretch);
  if (rel.r() > sure_length) return std::nullopt;
  const double dir = sim::rad2deg(sim::normalize_angle(rel.th() - me.body));
  if (dir < sp.min_catch_angle || dir > sp.max_catch_angle) return std::nullopt;
  return sim::Command::catch_ball(dir);
}

}  // namespace agents::chaser
