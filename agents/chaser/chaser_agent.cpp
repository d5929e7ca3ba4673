#include "agents/chaser/chaser_agent.hpp"

#include <algorithm>
#include <cmath>

#include "agents/chaser/body_control.hpp"
#include "agents/chaser/formation.hpp"
#include "agents/chaser/goalie.hpp"
#include "agents/chaser/intercept.hpp"
#include "agents/chaser/kick_choice.hpp"
#include "agents/chaser/look.hpp"
#include "agents/chaser/team_play.hpp"
#include "sim/field.hpp"

namespace agents::chaser {
namespace {

using sim::PlayMode;

using sim::field::kPitchHalfLength;

constexpr double kOwnGoalX = -kPitchHalfLength;
/// Cycles a released set-play taker stays off the ball at most.
constexpr int kTakerLockCycles = 60;
/// Radius our players keep from the ball in the other side's set plays (rcss clears to 9.15).
constexpr double kSetPlayClearance = 10.0;
/// A field player within this many metres of the believed set-play taker goes for the ball too.
constexpr double kTakerMargin = 1.5;
/// A ball unseen for longer than this is searched for.
constexpr int kBallForgetCycles = 20;

bool ball_missing(const OwnFrame& f) { return !f.ball_known || f.ball_lost || f.ball_age > kBallForgetCycles; }

// Looking for a ball it has lost: turn on the spot; with the neck sweeping as well, the view
// cone comes round in a few cycles.
sim::Command search_ball() { return sim::Command::turn(60.0); }

// A player believed near the ball now: recently seen within its kickable area (plus the
// belief's slack), or seen kicking this cycle close to it.
bool plays_ball(const OwnFrame& f, const PlayerView& p) {
  if (!p.enabled || p.age > 3) return false;
  const double area = p.kickable_area(f.sp().ball_size);
  const double d = (p.pos - f.ball).r();
  if (d <= area + 0.3) return true;
  return p.age == 0 && p.action == 'k' && d <= area + 1.5;
}

bool is_penalty_setup(PlayMode m) { return m == PlayMode::PenaltySetup_Left || m == PlayMode::PenaltySetup_Right; }
bool is_penalty_ready(PlayMode m) { return m == PlayMode::PenaltyReady_Left || m == PlayMode::PenaltyReady_Right; }
bool is_penalty_taken(PlayMode m) { return m == PlayMode::PenaltyTaken_Left || m == PlayMode::PenaltyTaken_Right; }

// Go toward the predicted interception point at full power; wait there facing the ball.
std::optional<sim::Command> run_to_intercept(const OwnFrame& f, const PlayerView& me) {
  const Interception it = intercept(f, me);
  const double arrive = 0.4 * me.kickable_area(f.sp().ball_size);
  if (auto c = go_to(me, it.point, arrive, f.sp().max_dash_power)) return c;
  return face(me, f.ball, sim::deg2rad(10.0));
}

// The goalie's guard of `goal`: to its guard point, then face the ball.
std::optional<sim::Command> guard(const OwnFrame& f, const PlayerView& me, sim::Vec2 goal) {
  const sim::Vec2 target = guard_position(goal, f.ball);
  const double dist = (target - me.pos).r();
  // Near the guard point the goalie steps there facing the ball instead of turning its back on it.
  if (auto c = dist > 4.0 ? go_to(me, target, 0.7, 100.0) : step_to(me, target, 0.7, dist > 2.0 ? 100.0 : 60.0)) return c;
  return face(me, f.ball, sim::deg2rad(15.0));
}

}  // namespace

void ChaserAgent::act(const AgentInput& input, sim::Commands& out) {
  const std::size_t first = out.size();
  wm_.update(input);
  const OwnFrame f = make_own_frame(input, wm_);
  if (f.me().enabled) {
    remember(f);
    const std::optional<sim::Command> body = decide(f);
    if (body) out.push_back(*body);
    if (situation_of(f.mode(), f.side) != Situation::Idle) {
      if (auto neck = look_at_ball(f, body)) out.push_back(*neck);
      if (auto view = choose_view(f)) out.push_back(*view);
    }
  }
  // The world model dead-reckons from what was sent (only this agent's own commands).
  sent_.assign(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
  wm_.sent(sent_);
}

void ChaserAgent::remember(const OwnFrame& f) {
  ChaserMemory& m = memory_;
  const PlayMode mode = f.mode();
  const Situation now = situation_of(mode, f.side);
  const bool was_ours = m.mode != PlayMode::Count && situation_of(m.mode, f.side) == Situation::OurSetPlay;
  // The kick sent last cycle, in our set play, reached the ball: this player took it.
  if (was_ours && f.wm->kicked()) m.took_set_play = true;
  if (mode != m.mode) {
    // A set play of ours that turned into play_on was ended by its taker's kick: the
    // taker must not touch the ball again before someone else does (free-kick fault, §7.9).
    // Each player knows whether it kicked; of the others it can only guess.
    if (was_ours && now == Situation::PlayOn) {
      m.locked_taker = m.took_set_play ? f.self_unum : (m.last_taker == f.self_unum ? 0 : m.last_taker);
      for (const PlayerView& p : f.mates)
        if (!m.took_set_play && p.unum != f.self_unum && p.age == 0 && p.action == 'k') m.locked_taker = p.unum;
      m.lock_age = 0;
    } else if (now != Situation::PlayOn) {
      m.locked_taker = 0;
    }
    m.took_set_play = false;
    m.mode = mode;
    m.mode_age = 0;
  } else {
    ++m.mode_age;
  }

  // Who plays the ball now, as far as this player can tell. Our goalie's own touches do not
  // count: only a teammate's kick makes a catch a back pass.
  bool ours = false, theirs = false;
  for (const PlayerView& p : f.mates) ours = ours || (!p.goalie && p.unum != f.self_unum && plays_ball(f, p));
  if (!f.me().goalie) ours = ours || f.kickable(f.me());
  for (const PlayerView& p : f.opps) theirs = theirs || plays_ball(f, p);

  if (m.locked_taker != 0) {
    // Released once someone else has played the ball: seen on it, or the ball changed course
    // away from the taker (not the taker's own kick noise, in the first cycles).
    bool someone_else = theirs;
    for (const PlayerView& p : f.mates) someone_else = someone_else || (p.unum != m.locked_taker && plays_ball(f, p));
    const PlayerView& taker = f.mates[static_cast<std::size_t>(m.locked_taker - 1)];
    if (f.wm->ball().surprised && m.lock_age > 2 && (f.ball - taker.pos).r() > 3.0) someone_else = true;
    if (++m.lock_age > kTakerLockCycles || someone_else) m.locked_taker = 0;
  }

  if (now == Situation::OurSetPlay) m.last_touch = f.side;
  else if (now == Situation::TheirSetPlay) m.last_touch = sim::opposite(f.side);
  else if (ours && theirs) m.last_touch = sim::Side::Neutral;
  else if (ours) m.last_touch = f.side;
  else if (theirs) m.last_touch = sim::opposite(f.side);

  if (is_penalty_setup(mode)) {
    m.penalty_goal_x = f.shootout_goal_x != 0.0 ? f.shootout_goal_x
                                                : (f.to_global(f.ball).x < 0.0 ? -kPitchHalfLength : kPitchHalfLength);
    if (m.mode_age == 0 && now == Situation::OurPenalty) ++m.penalty_kicks;
  }
  m.last_taker = now == Situation::OurSetPlay ? set_play_taker(f) : 0;
}

std::optional<sim::Command> ChaserAgent::decide(const OwnFrame& f) const {
  const PlayerView& me = f.me();
  const sim::Vec2 own_goal{kOwnGoalX, 0.0};
  const Situation situation = situation_of(f.mode(), f.side);
  const bool positioning = situation == Situation::BeforeKickOff || situation == Situation::AfterGoal;
  if (!positioning && situation != Situation::Idle && ball_missing(f)) return search_ball();
  switch (situation) {
    case Situation::Idle:
      return std::nullopt;
    case Situation::BeforeKickOff:
    case Situation::AfterGoal:
      return position_for_kick_off(f);
    case Situation::PlayOn:
      return me.goalie ? goalie_play_on(f) : play_on(f);
    case Situation::OurSetPlay:
      return our_set_play(f);
    case Situation::TheirSetPlay:
      if (is_kick_off(f.mode())) return face(me, f.ball, sim::deg2rad(20.0));
      return me.goalie ? guard(f, me, own_goal) : keep_formation(f, true);
    case Situation::OurOffence:
      return me.goalie ? guard(f, me, own_goal) : keep_formation(f, true);
    case Situation::TheirOffence:
      // Our free kick follows: its taker gets ready at the ball (kicks would be faults now).
      if (is_set_play_taker(f, kTakerMargin)) return approach_ball(f);
      return me.goalie ? guard(f, me, own_goal) : keep_formation(f, false);
    case Situation::OurPenalty:
      return our_penalty(f);
    case Situation::TheirPenalty:
      return their_penalty(f);
  }
  return std::nullopt;
}

std::optional<sim::Command> ChaserAgent::position_for_kick_off(const OwnFrame& f) const {
  const PlayerView& me = f.me();
  const sim::Vec2 target = kick_off_position(me.unum);
  // The server mirrors a right player's move, so the own-frame target is what we send.
  if (!f.located || (me.pos - target).r() > 0.5) return sim::Command::move(target.x, target.y);
  return face(me, f.ball, sim::deg2rad(20.0));
}

std::optional<sim::Command> ChaserAgent::play_on(const OwnFrame& f) const {
  const PlayerView& me = f.me();
  const bool kickable = f.kickable(me);
  if (memory_.locked_taker == me.unum) {
    // Standing still keeps a lingering ball from counting as a second touch after a dash.
    if (kickable) return std::nullopt;
    return keep_formation(f, false);
  }
  if (kickable) return play_on_kick(f, me, offside_line(f));
  if (is_team_chaser(f, memory_.locked_taker)) return run_to_intercept(f, me);
  return keep_formation(f, false);
}

std::optional<sim::Command> ChaserAgent::goalie_play_on(const OwnFrame& f) const {
  const PlayerView& me = f.me();
  // A catch outside the area is a catch fault and one after a teammate's kick a back pass
  // (spec §7.8): catch only a ball in the area that the opponents played last.
  const bool may_catch = f.mode() == PlayMode::PlayOn && in_own_penalty_area(f.ball, 0.3) &&
                         memory_.last_touch != f.side;
  if (may_catch)
    if (auto c = sure_catch(f, me)) return c;
  if (f.kickable(me)) return clear(f, me);
  if (is_team_chaser(f, memory_.locked_taker))
    return run_to_intercept(f, me);
  return guard(f, me, {kOwnGoalX, 0.0});
}

std::optional<sim::Command> ChaserAgent::our_set_play(const OwnFrame& f) const {
  const PlayerView& me = f.me();
  const PlayMode mode = f.mode();
  const bool taker = is_set_play_taker(f, kTakerMargin);
  if (!taker) {
    if (is_kick_off(mode)) return face(me, f.ball, sim::deg2rad(20.0));
    return me.goalie ? guard(f, me, {kOwnGoalX, 0.0}) : keep_formation(f, false);
  }
  // A goal kick stays a goal kick until the ball leaves the area: once kicked, let it go.
  if (is_goal_kick(mode) && f.ball_vel.r() > 0.05) return guard(f, me, {kOwnGoalX, 0.0});
  if (!f.kickable(me)) return approach_ball(f);
  const bool holding = f.our_goalie_holds && me.goalie;
  // Give the others a moment to take their places (well inside the 100-cycle drop-ball timer).
  const int wait = is_kick_off(mode) ? 0 : (holding ? 15 : 5);
  if (memory_.mode_age < wait) return std::nullopt;
  if (holding || is_goal_kick(mode)) return clear(f, me);
  return set_play_kick(f, me, offside_line(f));
}

std::optional<sim::Command> ChaserAgent::keep_formation(const OwnFrame& f, bool clear_of_ball) const {
  const PlayerView& me = f.me();
  sim::Vec2 target = formation_position(me.unum, f.ball, offside_line(f));
  if (clear_of_ball) {
    // The referee keeps us 9.15 m from the ball and out of the area at their goal
    // kick; standing there already saves the stamina of being pushed back every cycle.
    const sim::Vec2 from_ball = target - f.ball;
    if (from_ball.r() < kSetPlayClearance)
      target = f.ball + (from_ball.is_zero() ? sim::Vec2{-1.0, 0.0} : from_ball).normalized(kSetPlayClearance);
    if (is_goal_kick(f.mode()) && target.x > 35.0 && std::fabs(target.y) < 21.0) target.x = 35.0;
  }
  const double power = (target - me.pos).r() > 10.0 ? 80.0 : 50.0;
  if (auto c = go_to(me, target, 1.5, power)) return c;
  return face(me, f.ball, sim::deg2rad(30.0));
}

std::optional<sim::Command> ChaserAgent::approach_ball(const OwnFrame& f) const {
  const PlayerView& me = f.me();
  const double arrive = std::max(0.5, me.kickable_area(f.sp().ball_size) - 0.35);
  if (auto c = go_to(me, f.ball, arrive, f.sp().max_dash_power)) return c;
  return face(me, f.ball, sim::deg2rad(20.0));
}

sim::Vec2 ChaserAgent::penalty_goal(const OwnFrame& f) const {
  double x = memory_.penalty_goal_x;
  if (x == 0.0) x = f.shootout_goal_x;
  if (x == 0.0) x = f.to_global(f.ball).x < 0.0 ? -kPitchHalfLength : kPitchHalfLength;
  return f.to_own({x, 0.0});
}

int ChaserAgent::penalty_taker() const {
  // Every player may kick once until all eleven have (spec §7.12): 11, 10, ... 2, then the goalie.
  if (memory_.penalty_kicks <= 0) return 0;
  return sim::kTeamSize - (memory_.penalty_kicks - 1) % sim::kTeamSize;
}

std::optional<sim::Command> ChaserAgent::our_penalty(const OwnFrame& f) const {
  const PlayerView& me = f.me();
  const PlayMode mode = f.mode();
  if (penalty_taker() != me.unum) return std::nullopt;
  const sim::Vec2 goal = penalty_goal(f);
  if (is_penalty_setup(mode)) {
    if (auto c = go_to(me, f.ball, 1.0, 50.0)) return c;
    return face(me, f.ball, sim::deg2rad(20.0));
  }
  if (!is_penalty_ready(mode) && !is_penalty_taken(mode)) return std::nullopt;
  if (f.kickable(me)) {
    if ((goal - f.ball).r() < 20.0) return shoot(f, me, goal);
    return kick_to_velocity(f, me, (goal - f.ball).normalized(1.2));
  }
  return run_to_intercept(f, me);
}

std::optional<sim::Command> ChaserAgent::their_penalty(const OwnFrame& f) const {
  const PlayerView& me = f.me();
  if (!me.goalie) return std::nullopt;
  const PlayMode mode = f.mode();
  const sim::Vec2 goal = penalty_goal(f);
  if (is_penalty_taken(mode)) {
    if (auto c = sure_catch(f, me)) return c;
    // Away from the goal: +x when it is ours (-52.5), -x when it is the other one.
    if (f.kickable(me)) return clear(f, me, goal.x < 0.0 ? 0.0 : sim::kPi);
    if (std::fabs(intercept(f, me).point.x - goal.x) < 16.0) return run_to_intercept(f, me);
  }
  if (is_penalty_setup(mode) || is_penalty_ready(mode) || is_penalty_taken(mode)) {
    // Near the line until the kick: the shoot-out keeps the goalie within 14 m of it.
    const sim::Vec2 target = goal + (f.ball - goal).normalized(1.5);
    if (auto c = go_to(me, target, 0.5, 100.0)) return c;
    return face(me, f.ball, sim::deg2rad(15.0));
  }
  return std::nullopt;
}

}  // namespace agents::chaser
