// TouchRef (spec §7.4, §7.5): goals, the after-goal pause and kick-off, and the ball out
// of play (kick-in, corner kick, goal kick), judged by the last player to touch the ball.
#include <cmath>
#include <string>

#include "sim/referee/components.hpp"

namespace sim::referee {

bool cross_goal_line(Core& core, Side side, Vec2 prev) {
  const Vec2 ball = core.world().ball.pos;
  const double line = kPitchLength * 0.5 + core.sp().ball_size;
  const double mouth = core.sp().goal_width * 0.5 + kGoalPostRadius;
  if (prev.x == ball.x) return false;                    // no movement along x
  if (std::fabs(ball.x) <= line) return false;           // not over the line yet
  if (std::fabs(prev.x) > line) return false;            // already over it before
  if (side_sign(side) * ball.x >= 0.0) return false;     // the other half
  if (std::fabs(prev.y) > mouth && std::fabs(prev.x) > kPitchLength * 0.5) return false;
  const double gradient = (ball.y - prev.y) / (ball.x - prev.x);
  const double offset = prev.y - gradient * prev.x;
  const double x = line * -side_sign(side);
  return std::fabs(gradient * x + offset) <= mouth;
}

void TouchRef::analyse() {
  analyse_impl();
  prev_ball_pos_ = core_.world().ball.pos;
}

void TouchRef::analyse_impl() {
  const PlayMode pm = core_.mode();
  if (is_penalty_shootout(pm)) return;
  constexpr int kAfterGoalWait = 50;
  if (pm == PlayMode::AfterGoal_Left) {
    if (++after_goal_time_ > kAfterGoalWait) {
      core_.place_ball(PlayMode::KickOff_Right, Side::Right, {0.0, 0.0});
      core_.place_players_in_their_field();
    }
    return;
  }
  if (pm == PlayMode::AfterGoal_Right) {
    if (++after_goal_time_ > kAfterGoalWait) {
      core_.place_ball(PlayMode::KickOff_Left, Side::Left, {0.0, 0.0});
      core_.place_players_in_their_field();
    }
    return;
  }
  if (check_goal()) return;
  if (pm == PlayMode::TimeOver) return;

  const Ball& ball = core_.world().ball;
  const double ball_size = core_.sp().ball_size;
  const Side toucher = last_touched_ >= 0 ? core_.player(last_touched_).side : Side::Neutral;
  if (std::fabs(ball.pos.x) > kPitchLength * 0.5 + ball_size) {
    // Over a goal line: the defenders' own touch gives a corner, anything else a goal kick.
    const Side defender = ball.pos.x > 0.0 ? Side::Right : Side::Left;
    if (toucher == defender) {
      core_.award_corner_kick(opposite(defender), ball.pos);
    } else if (core_.world().ball_holder < 0) {
      core_.award_goal_kick(defender, ball.pos);
    }
    // else: a goalie holding the ball walked over the line; CatchRef deals with it.
  } else if (std::fabs(ball.pos.y) > kPitchWidth * 0.5 + ball_size) {
    if (toucher == Side::Neutral) core_.award_drop_ball(ball.pos);
    else core_.award_kick_in(opposite(toucher), ball.pos);
  }
}

void TouchRef::kick_taken(int slot, double accel) {
  // rcss's ballTouched is kickTaken with zero acceleration.
  const World& w = core_.world();
  if (std::fabs(w.ball.pos.x) > kPitchLength * 0.5 + core_.sp().ball_size) return;
  if (w.mode == PlayMode::PlayOn && last_indirect_kicker_ >= 0 && last_indirect_kicker_ != slot) {
    // Someone other than the indirect kicker played the ball: a goal may count again.
    last_indirect_kicker_ = -1;
    indirect_mode_ = false;
  }
  if (indirect_mode_) last_indirect_kicker_ = slot;
  // The strongest kick of a cycle decides the last toucher.
  if (last_touched_time_ == w.time && last_touched_accel_ <= accel) {
    last_touched_ = slot;
    last_touched_accel_ = accel;
  } else if (last_touched_time_ < w.time) {
    last_touched_ = slot;
    last_touched_time_ = w.time;
    last_touched_accel_ = accel;
  }
}

void TouchRef::play_mode_change(PlayMode pm) {
  if (pm != PlayMode::PlayOn) last_touched_ = -1;
  if (pm == PlayMode::IndFreeKick_Left || pm == PlayMode::IndFreeKick_Right) {
    last_indirect_kicker_ = -1;
    indirect_mode_ = true;
  } else if (pm != PlayMode::PlayOn && pm != PlayMode::Drop_Ball) {
    last_indirect_kicker_ = -1;
    indirect_mode_ = false;
  }
}

bool TouchRef::check_goal() {
  const PlayMode pm = core_.mode();
  if (pm == PlayMode::AfterGoal_Left || pm == PlayMode::AfterGoal_Right || pm == PlayMode::TimeOver) return false;
  if (indirect_mode_) return false;
  World& w = core_.world();
  if (std::fabs(w.ball.pos.x) <= kPitchLength * 0.5 + core_.sp().ball_size) return false;

  const ServerParams& sp = core_.sp();
  const int holder = w.ball_holder;
  const Side holder_side = holder >= 0 ? core_.player(holder).side : Side::Neutral;
  const bool golden = core_.half_time() >= 0 && sp.golden_goal && w.time >= core_.half_time() * sp.nr_normal_halfs;
  for (Side defender : {Side::Left, Side::Right}) {
    if (holder >= 0 && holder_side != defender) continue;
    if (!cross_goal_line(core_, defender, prev_ball_pos_) || is_penalty_shootout(pm)) continue;
    const Side scorer = opposite(defender);
    core_.score(scorer);
    core_.announce(std::string("goal_") + side_char(scorer) + "_" + std::to_string(core_.point(scorer)));
    after_goal_time_ = 0;
    core_.place_ball(defender, w.ball.pos);  // frozen where it is; the conceding side kicks off
    if (golden) core_.change_mode(PlayMode::TimeOver);
    else core_.change_mode(scorer == Side::Left ? PlayMode::AfterGoal_Left : PlayMode::AfterGoal_Right);
    return true;
  }
  return false;
}

}  // namespace sim::referee
