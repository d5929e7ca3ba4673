#include "agents/chaser/team_play.hpp"

#include <algorithm>
#include <cmath>

#include "agents/chaser/intercept.hpp"
#include "agents/chaser/views.hpp"
#include "sim/field.hpp"

namespace agents::chaser {

bool in_own_penalty_area(sim::Vec2 p, double margin) {
  namespace field = sim::field;
  return p.x <= -field::kPenaltyAreaFrontX - margin && p.x >= -field::kPitchHalfLength &&
         std::abs(p.y) <= field::kPenaltyAreaHalfWidth - margin;
}

int stale_cycles(const PlayerView& p) { return p.age / 2; }

int team_chaser(const OwnFrame& f, int excluded) {
  int best = 0;
  int best_cycles = 0;
  for (const PlayerView& p : f.mates) {
    if (!p.enabled || p.unum == excluded) continue;
    const Interception it = intercept(f, p);
    if (p.goalie && !in_own_penalty_area(it.point, 0.5)) continue;
    const int cycles = it.cycles + stale_cycles(p);
    if (best == 0 || cycles < best_cycles) {
      best = p.unum;
      best_cycles = cycles;
    }
  }
  return best;
}

bool is_team_chaser(const OwnFrame& f, int excluded) {
  const PlayerView& me = f.me();
  if (!me.enabled || me.unum == excluded) return false;
  const Interception mine = intercept(f, me);
  if (me.goalie && !in_own_penalty_area(mine.point, 0.5)) return false;
  const int my_cycles = mine.cycles + stale_cycles(me);
  for (const PlayerView& p : f.mates) {
    if (!p.enabled || p.unum == excluded || p.unum == me.unum) continue;
    // Only an earlier interception, or an equal one by a lower unum, beats mine.
    const int stale = stale_cycles(p);
    if (stale > my_cycles) continue;
    const auto theirs = intercept_within(f, p, my_cycles - stale);
    if (!theirs) continue;
    if (p.goalie && !in_own_penalty_area(theirs->point, 0.5)) continue;
    if (theirs->cycles + stale < my_cycles || p.unum < me.unum) return false;
  }
  return true;
}

namespace {

// A field player's claim on our set play: its distance to the ball, plus what it may have
// moved since this player last saw it.
double taker_distance(const OwnFrame& f, const PlayerView& p) {
  return (p.pos - f.ball).r() + 0.5 * std::min(p.age, 20);
}

bool goalie_takes(const OwnFrame& f) {
  return f.mates[0].enabled && (is_goal_kick(f.mode()) || f.our_goalie_holds);
}

}  // namespace

int set_play_taker(const OwnFrame& f) {
  const PlayerView& goalie = f.mates[0];
  if (goalie_takes(f)) return 1;
  int best = 0;
  double best_d = 0.0;
  for (const PlayerView& p : f.mates) {
    if (!p.enabled || p.goalie) continue;
    const double d = taker_distance(f, p);
    if (best == 0 || d < best_d) {
      best = p.unum;
      best_d = d;
    }
  }
  return best != 0 ? best : (goalie.enabled ? 1 : 0);
}

bool is_set_play_taker(const OwnFrame& f, double margin) {
  const PlayerView& me = f.me();
  if (goalie_takes(f)) return me.unum == 1;
  const int taker = set_play_taker(f);
  if (taker == me.unum) return true;
  if (me.goalie || taker == 0 || taker == 1) return false;
  return taker_distance(f, me) <= taker_distance(f, f.mates[static_cast<std::size_t>(taker - 1)]) + margin;
}

}  // namespace agents::chaser
