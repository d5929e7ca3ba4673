#include "agents/skills/catch.hpp"

#include <algorithm>
#include <cmath>

namespace agents::skills {

CatchChance catch_chance(const sim::ServerParams& sp, const Mover& goalie, sim::Vec2 ball) {
  const sim::Vec2 rel = ball - goalie.pos;
  const double want = sim::rad2deg(sim::normalize_angle(rel.th() - goalie.body));
  CatchChance c;
  c.dir_deg = std::clamp(want, sp.min_catch_angle, sp.max_catch_angle);
  // The ball in the frame of the catch direction: x along it, y across.
  const sim::Vec2 q = rel.rotated(-(goalie.body + sim::deg2rad(c.dir_deg)));
  const double stretch = goalie.type->catchable_area_l_stretch;
  const double delta = sp.catchable_area_l * (stretch - 1.0);
  const double l_max = sp.catchable_area_l + delta, l_min = sp.catchable_area_l - delta;
  if (q.x < 0.0 || q.x > l_max || std::fabs(q.y) > 0.5 * sp.catchable_area_w) return c;
  if (q.x <= l_min) c.probability = sp.catch_probability;
  else c.probability = std::clamp(sp.catch_probability * (1.0 - (q.x - l_min) / (l_max - l_min)), 0.0, 1.0);
  return c;
}

}  // namespace agents::skills
