#include <cmath>

#include "agents/rules/plays.hpp"
#include "agents/rules/thresholds.hpp"
#include "agents/team_play/formation.hpp"
#include "sim/field.hpp"

namespace agents::rules {
namespace {

namespace field = sim::field;
using team_play::Layout;
using team_play::Line;

const sim::Vec2 kOwnGoal{-field::kPitchHalfLength, 0.0};

}  // namespace

// Our second-fastest field player (0 when none), the locked taker left out.
int second_fastest_mate(const Context& c) {
  int best = 0, best_cycles = skills::kUnreachable;
  for (int unum = 2; unum <= sim::kTeamSize; ++unum) {
    if (unum == c.fastest_mate() || unum == c.memory.locked_taker) continue;
    const int cy = c.mate_cycles(unum);
    if (cy < best_cycles) {
      best = unum;
      best_cycles = cy;
    }
  }
  return best;
}

std::optional<sim::Command> go_home(const Context& c) {
  const Layout layout = c.we_control() ? Layout::Attack : Layout::Defend;
  const sim::Vec2 home = team_play::strategic_position(c.me().unum, c.lighthouse(), layout, c.offside_x());
  const double dist = (home - c.me().pos).r();
  const double power = dist > kHomeFarDistance ? kHomePowerFar : kHomePowerNear;
  if (auto cmd = c.go_to(home, kHomePrecision, power)) return cmd;
  return c.face(c.f.ball, 30.0);
}

sim::Vec2 block_point(const Context& c) {
  const sim::Vec2 at = c.lighthouse();
  return at + (kOwnGoal - at).normalized(std::min(2.0, (kOwnGoal - at).r()));
}

// Between the opponent's ball and our goal, close to where they will have it.
std::optional<sim::Command> block(const Context& c) {
  const sim::Vec2 target = block_point(c);
  if (auto cmd = c.go_to(target, 0.5, c.sp().max_dash_power)) return cmd;
  return c.face(c.f.ball, 20.0);
}

std::optional<Marking> marking(const Context& c) {
  const sim::Vec2 home = team_play::strategic_position(c.me().unum, c.lighthouse(), Layout::Defend, c.offside_x());
  const PlayerView* man = nullptr;
  double best = kMarkRadius;
  for (const PlayerView& o : c.f.opps) {
    if (!o.enabled || o.goalie || o.age > 10 || o.pos.x > 0.0) continue;
    if ((o.pos - c.f.ball).r() < 3.0) continue;
    const double d = (o.pos - home).r();
    if (d < best) {
      best = d;
      man = &o;
    }
  }
  if (man == nullptr) return std::nullopt;
  // Goal-side, leaning towards the ball so that a pass to the man can be cut.
  const sim::Vec2 to_goal = (kOwnGoal - man->pos).normalized(1.0);
  const sim::Vec2 to_ball = (c.f.ball - man->pos).normalized(1.0);
  return Marking{man->pos, man->pos + (to_goal * 0.7 + to_ball * 0.3).normalized(kMarkDistance)};
}

std::optional<sim::Command> mark(const Context& c) {
  const std::optional<Marking> m = marking(c);
  if (!m) return std::nullopt;
  if (auto cmd = c.go_to(m->place, 0.7, kHomePowerFar)) return cmd;
  return c.face(c.f.ball, 30.0);
}

std::optional<sim::Command> play_without_ball(const Context& c) {
  const int unum = c.me().unum;
  if (c.memory.locked_taker == unum) return go_home(c);
  if (c.fastest_mate() == unum) return c.intercept();
  if (!c.we_control()) {
    const sim::Vec2 at = c.lighthouse();
    if (at.x < kBlockZoneX && second_fastest_mate(c) == unum) return block(c);
    if (team_play::role_of(unum).line == Line::Defender && at.x < kMarkZoneX)
      if (auto m = mark(c)) return m;
  }
  return go_home(c);
}

}  // namespace agents::rules
