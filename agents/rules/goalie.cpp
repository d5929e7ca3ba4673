#include <algorithm>
#include <cmath>

#include "agents/rules/plays.hpp"
#include "agents/rules/thresholds.hpp"
#include "agents/skills/catch.hpp"
#include "agents/team_play/set_play.hpp"
#include "sim/field.hpp"

namespace agents::rules {
namespace {

namespace field = sim::field;

/// A catch is tried when it succeeds with at least this probability.
constexpr double kMinCatchProbability = 0.6;
/// The goalie stands this far out of the goal per metre of ball distance, within the bounds.
constexpr double kGuardShare = 0.2;
constexpr double kGuardMin = 1.5, kGuardMax = 8.0;

/// The opponents' touch the goalie saw counts for a catch this many cycles; after that a
/// teammate may have played the ball unseen (a long pass back rolls for 15 cycles and more).
constexpr int kTouchMemoryCycles = 10;

bool may_catch(const Context& c) {
  // A catch outside the area is a catch fault, one after a teammate's kick a back pass
  // (spec §7.8): only a ball in the area that the opponents are known to have played last,
  // and lately (not when unsure: a back pass the goalie did not see is still a back pass).
  return c.f.mode() == sim::PlayMode::PlayOn && c.f.catch_ban == 0 && c.memory.last_touch == sim::opposite(c.f.side) &&
         c.memory.last_touch_age <= kTouchMemoryCycles && team_play::in_own_penalty_area(c.f.ball, 0.5);
}

}  // namespace

std::optional<sim::Command> goalie_guard(const Context& c) {
  const sim::Vec2 goal{-field::kPitchHalfLength, 0.0};
  const sim::Vec2 to_ball = c.f.ball - goal;
  const double d = std::clamp(kGuardShare * to_ball.r(), kGuardMin, kGuardMax);
  sim::Vec2 target = goal + to_ball.normalized(d);
  target.x = std::max(target.x, goal.x + 1.0);
  if (auto cmd = c.go_to(target, 0.6, c.sp().max_dash_power)) return cmd;
  return c.face(c.f.ball, 15.0);
}

std::optional<sim::Command> goalie_play_on(const Context& c) {
  if (may_catch(c)) {
    const skills::CatchChance chance = skills::catch_chance(c.sp(), c.mover(0), c.f.ball);
    if (chance.probability >= kMinCatchProbability) return sim::Command::catch_ball(chance.dir_deg);
  }
  if (c.f.kickable(c.me())) {
    if (auto p = best_pass(c, true)) return p;
    return c.clear();
  }
  if (c.fastest_mate() == 1) return c.intercept();
  return goalie_guard(c);
}

}  // namespace agents::rules
