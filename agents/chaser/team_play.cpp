#include "agents/chaser/team_play.hpp"

#include <algorithm>
#include <cmath>

#include "agents/chaser/intercept.hpp"
#include "agents/chaser/situation.hpp"

namespace agents::chaser {

bool in_own_penalty_area(sim::Vec2 p, double margin) {
  return p.x <= -36.0 - margin && p.x >= -52.5 && std::abs(p.y) <= 20.16 - margin;
}

int team_chaser(const OwnFrame& f, int excluded) {
  int best = 0;
  int best_cycles = 0;
  for (const PlayerView& p : f.mates) {
    if (!p.enabled || p.unum == excluded) continue;
    const Interception it = intercept(f, p);
    if (p.goalie && !in_own_penalty_area(it.point, 0.5)) continue;
    if (best == 0 || it.cycles < best_cycles) {
      best = p.unum;
      best_cycles = it.cycles;
    }
  }
  return best;
}

bool is_team_chaser(const OwnFrame& f, int excluded) {
  const PlayerView& me = f.me();
  if (!me.enabled || me.unum == excluded) return false;
  const Interception mine = intercept(f, me);
  if (me.goalie && !in_own_penalty_area(mine.point, 0.5)) return false;
  for (const PlayerView& p : f.mates) {
    if (!p.enabled || p.unum == excluded || p.unum == me.unum) continue;
    // Only an earlier interception, or an equal one by a lower unum, beats mine.
    const auto theirs = intercept_within(f, p, mine.cycles);
    if (!theirs) continue;
    if (p.goalie && !in_own_penalty_area(theirs->point, 0.5)) continue;
    if (theirs->cycles < mine.cycles || p.unum < me.unum) return false;
  }
  return true;
}

int set_play_taker(const OwnFrame& f) {
  const sim::World& w = f.input->world();
  const PlayerView& goalie = f.mates[0];
  const int goalie_slot = sim::slot_of(f.side, 1);
  if (goalie.enabled && (is_goal_kick(w.mode) || w.ball_holder == goalie_slot)) return 1;
  int best = 0;
  double best_d2 = 0.0;
  for (const PlayerView& p : f.mates) {
    if (!p.enabled || p.goalie) continue;
    const double d2 = (p.pos - f.ball).r2();
    if (best == 0 || d2 < best_d2) {
      best = p.unum;
      best_d2 = d2;
    }
  }
  return best != 0 ? best : (goalie.enabled ? 1 : 0);
}

double offside_line(const OwnFrame& f) {
  // The two largest opponent x, starting from 0 as the referee does.
  double first = 0.0, second = 0.0;
  for (const PlayerView& p : f.opps) {
    if (!p.enabled) continue;
    if (p.pos.x > first) {
      second = first;
      first = p.pos.x;
    } else if (p.pos.x > second) {
      second = p.pos.x;
    }
  }
  return std::max(second, f.ball.x);
}

}  // namespace agents::chaser
