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
using sim::PlayMode;

bool is_goal_kick(PlayMode m) { return m == PlayMode::GoalKick_Left || m == PlayMode::GoalKick_Right; }
bool is_kick_off(PlayMode m) { return m == PlayMode::KickOff_Left || m == PlayMode::KickOff_Right; }
bool is_penalty_setup(PlayMode m) { return m == PlayMode::PenaltySetup_Left || m == PlayMode::PenaltySetup_Right; }
bool is_penalty_ready(PlayMode m) { return m == PlayMode::PenaltyReady_Left || m == PlayMode::PenaltyReady_Right; }
bool is_penalty_taken(PlayMode m) { return m == PlayMode::PenaltyTaken_Left || m == PlayMode::PenaltyTaken_Right; }

/// Where the goalie takes its free kick from: its area's front corner on the emptier side.
constexpr double kGoalieKickX = -field::kPenaltyAreaFrontX - 2.0;
constexpr double kGoalieKickY = 12.0;

std::optional<sim::Command> take_place(const Context& c, sim::Vec2 place) {
  const double dist = (place - c.me().pos).r();
  const double power = dist > kHomeFarDistance ? kHomePowerFar : kHomePowerNear;
  if (auto cmd = c.go_to(place, kHomePrecision, power)) return cmd;
  return c.face(c.f.ball, 30.0);
}

// To the ball, stopping inside the kickable area (clear of the ball: no collision).
std::optional<sim::Command> approach_ball(const Context& c) {
  const double area = c.me().kickable_area(c.sp().ball_size);
  if (auto cmd = c.go_to(c.f.ball, std::max(0.4, area - 0.3), c.sp().max_dash_power)) return cmd;
  return c.face(c.f.ball, 20.0);
}

// The side of our half with fewer opponents in it (+1 or -1).
double emptier_side(const Context& c) {
  int up = 0, down = 0;
  for (const PlayerView& o : c.f.opps) {
    if (!o.enabled || o.pos.x > 0.0) continue;
    (o.pos.y < 0.0 ? up : down) += 1;
  }
  return up < down ? -1.0 : 1.0;
}

std::optional<sim::Command> goalie_free_kick(const Context& c) {
  if (c.memory.goalie_moves == 0 && c.memory.mode_age >= 1) {
    // The goalie may move with the ball in its hands (goalie_max_moves): to its kicking spot.
    return sim::Command::move(kGoalieKickX, kGoalieKickY * emptier_side(c));
  }
  if (c.memory.mode_age < kGoalieHoldCycles) return c.face({0.0, 0.0}, 20.0);
  return set_play_kick(c);
}

bool am_taker(const Context& c) {
  std::array<int, sim::kTeamSize> cycles{};
  for (int unum = 1; unum <= sim::kTeamSize; ++unum) {
    const PlayerView& m = c.f.mates[static_cast<std::size_t>(unum - 1)];
    const int cy = c.mate_cycles(unum);
    cycles[static_cast<std::size_t>(unum - 1)] = m.enabled && cy != skills::kUnreachable ? cy + m.age / 2 : -1;
  }
  const int taker = team_play::set_play_taker(cycles, c.f.mode(), c.f.our_goalie_holds);
  if (taker == c.me().unum) return true;
  // A field player whose belief puts it as near as the taker goes too: two at the ball are
  // better than none.
  if (taker <= 1 || c.me().goalie) return false;
  return cycles[static_cast<std::size_t>(c.me().unum - 1)] <= cycles[static_cast<std::size_t>(taker - 1)] + 1;
}

int penalty_taker(const Context& c) {
  // Every player kicks once before anyone kicks again (spec §7.12): 11, 10, ..., 2, then the goalie.
  if (c.memory.penalty_kicks <= 0) return 0;
  return sim::kTeamSize - (c.memory.penalty_kicks - 1) % sim::kTeamSize;
}

sim::Vec2 penalty_goal(const Context& c) {
  double x = c.memory.penalty_goal_x;
  if (x == 0.0) x = c.f.shootout_goal_x;
  if (x == 0.0) x = c.f.to_global(c.f.ball).x < 0.0 ? -field::kPitchHalfLength : field::kPitchHalfLength;
  return c.f.to_own({x, 0.0});
}

}  // namespace

std::optional<sim::Command> kick_off_positioning(const Context& c) {
  const PlayMode m = c.f.mode();
  // After their goal we kick off; before the first kick-off (and the second half's) the
  // referee moves whoever is in the wrong half, so both sides stand as if they kicked off.
  const bool ours = m == PlayMode::BeforeKickOff || m == sim::sided(PlayMode::AfterGoal_Left, sim::opposite(c.f.side));
  const sim::Vec2 place = team_play::kick_off_position(c.me().unum, ours);
  if (!c.f.located || (c.me().pos - place).r() > 0.5) return sim::Command::move(place.x, place.y);
  return c.face(c.f.ball, 20.0);
}

std::optional<sim::Command> our_set_play(const Context& c) {
  const PlayMode mode = c.f.mode();
  if (!am_taker(c)) {
    if (is_kick_off(mode)) return c.face(c.f.ball, 20.0);
    if (c.me().goalie) return goalie_guard(c);
    return take_place(c, team_play::set_play_position(c.me().unum, mode, c.f.side, c.f.ball, c.offside_x()));
  }
  if (c.me().goalie && c.f.our_goalie_holds) return goalie_free_kick(c);
  // A goal kick stays a goal kick until the ball leaves the area: once kicked, let it go.
  if (is_goal_kick(mode) && c.f.ball_vel.r() > 0.05) return goalie_guard(c);
  if (!c.f.kickable(c.me())) return approach_ball(c);
  const int wait = is_kick_off(mode) ? 0 : kSetPlayWait;
  if (c.memory.mode_age < wait) return c.face({field::kPitchHalfLength, 0.0}, 20.0);
  return set_play_kick(c);
}

std::optional<sim::Command> their_set_play(const Context& c) {
  const PlayMode mode = c.f.mode();
  if (is_kick_off(mode)) return c.face(c.f.ball, 20.0);
  // Our free kick follows their offence: its taker gets ready at the ball (a kick now would be a fault).
  if (world_model::situation_of(mode, c.f.side) == Situation::TheirOffence && am_taker(c) &&
      !c.f.kickable(c.me()))
    return approach_ball(c);
  if (c.me().goalie) return goalie_guard(c);
  return take_place(c, team_play::set_play_position(c.me().unum, mode, c.f.side, c.f.ball, c.offside_x()));
}

std::optional<sim::Command> our_penalty(const Context& c) {
  const PlayMode mode = c.f.mode();
  if (penalty_taker(c) != c.me().unum) return std::nullopt;
  const sim::Vec2 goal = penalty_goal(c);
  if (is_penalty_setup(mode)) return approach_ball(c);
  if (!is_penalty_ready(mode) && !is_penalty_taken(mode)) return std::nullopt;
  if (!c.f.kickable(c.me())) return c.intercept();
  if ((goal - c.f.ball).r() < kPenaltyShootRange) {
    // The corner away from the goalie.
    const PlayerView* keeper = nullptr;
    for (const PlayerView& o : c.f.opps)
      if (o.enabled && o.goalie) keeper = &o;
    const double side = keeper != nullptr && keeper->pos.y > goal.y ? -1.0 : 1.0;
    const sim::Vec2 target{goal.x, goal.y + side * (c.sp().goal_width / 2.0 - 1.0)};
    return c.kick_to(target, c.max_speed(target, 2));
  }
  // Run the ball towards the goal: a short kick ahead, then catch up.
  const sim::Vec2 ahead = c.f.ball + (goal - c.f.ball).normalized(4.0);
  return c.kick_to(ahead, 0.9);
}

std::optional<sim::Command> their_penalty(const Context& c) {
  if (!c.me().goalie) return std::nullopt;
  const PlayMode mode = c.f.mode();
  const sim::Vec2 goal = penalty_goal(c);
  if (is_penalty_taken(mode)) {
    const skills::CatchChance chance = skills::catch_chance(c.sp(), c.mover(0), c.f.ball);
    if (c.f.catch_ban == 0 && chance.probability >= 0.5) return sim::Command::catch_ball(chance.dir_deg);
    if (c.f.kickable(c.me())) {
      const sim::Vec2 away{goal.x + (goal.x > 0.0 ? -30.0 : 30.0), 20.0};
      return c.kick_to(away, c.max_speed(away, 1));
    }
    if (std::fabs(c.self_intercept().point.x - goal.x) < 16.0) return c.intercept();
  }
  if (is_penalty_setup(mode) || is_penalty_ready(mode) || is_penalty_taken(mode)) {
    const sim::Vec2 target = goal + (c.f.ball - goal).normalized(1.5);
    if (auto cmd = c.go_to(target, 0.5, c.sp().max_dash_power)) return cmd;
    return c.face(c.f.ball, 15.0);
  }
  return std::nullopt;
}

}  // namespace agents::rules
