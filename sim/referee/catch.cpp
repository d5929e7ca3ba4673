// CatchRef (spec §7.8): a goalie's catch becomes a free kick, or a catch fault outside the
// area, or a back pass after a teammate's kick; the restarts after those offences.
#include "sim/referee/components.hpp"

namespace sim::referee {
namespace {

constexpr int kAfterBackPassWait = 30;
constexpr int kAfterCatchFaultWait = 30;
constexpr int kClearPlayerTime = 5;

bool goal_or_time_over(PlayMode pm) {
  return pm == PlayMode::AfterGoal_Left || pm == PlayMode::AfterGoal_Right || pm == PlayMode::TimeOver;
}

}  // namespace

void CatchRef::kick_taken(int slot, double /*accel*/) {
  const Side side = core_.player(slot).side;
  if (side == Side::Left) team_l_touched_ = true;
  else if (side == Side::Right) team_r_touched_ = true;
  if (team_l_touched_ && team_r_touched_) {
    // Both teams played the ball within this step: no back pass can follow.
    last_back_passer_ = -1;
    before_last_back_passer_ = -1;
    return;
  }
  if (last_back_passer_ != slot) {
    before_last_back_passer_ = last_back_passer_;
    last_back_passer_ = slot;
  }
  last_back_passer_time_ = core_.world().time;
}

void CatchRef::ball_touched(int slot) {
  // A touch is no back pass by itself; it only tells that a team played the ball.
  const Side side = core_.player(slot).side;
  if (side == Side::Left) team_l_touched_ = true;
  else if (side == Side::Right) team_r_touched_ = true;
  if (team_l_touched_ && team_r_touched_) {
    before_last_back_passer_ = -1;
    last_back_passer_ = -1;
  }
}

void CatchRef::ball_caught(int slot) {
  const PlayMode pm = core_.mode();
  if (is_penalty_shootout(pm)) return;
  const Player& catcher = core_.player(slot);
  const Vec2 ball = core_.world().ball.pos;
  if (!goal_or_time_over(pm) && !in_penalty_area(catcher.side, ball, core_.sp().ball_size)) {
    call_catch_fault(catcher.side, ball);
    return;
  }
  if (core_.sp().back_passes && !goal_or_time_over(pm) && last_back_passer_ >= 0 &&
      core_.player(last_back_passer_).side == catcher.side) {
    const bool before_is_opponent =
        before_last_back_passer_ >= 0 && core_.player(before_last_back_passer_).side != catcher.side;
    if (last_back_passer_ == slot && before_is_opponent) {
      // the goalie's own kick after an opponent's: no back pass
    } else if (core_.world().time == last_back_passer_time_ &&
               (before_last_back_passer_ < 0 || before_is_opponent)) {
      // kick and catch in the same cycle: no back pass
    } else {
      core_.set_player_state(last_back_passer_, BACK_PASS);
      call_back_pass(catcher.side);
      return;
    }
  }
  last_back_passer_ = -1;
  before_last_back_passer_ = -1;
  core_.award_free_kick(catcher.side, ball);
}

void CatchRef::ball_punched(int slot) {
  const PlayMode pm = core_.mode();
  if (is_penalty_shootout(pm)) return;
  const Player& catcher = core_.player(slot);
  const Vec2 ball = core_.world().ball.pos;
  if (!goal_or_time_over(pm) && !in_penalty_area(catcher.side, ball, core_.sp().ball_size)) {
    call_catch_fault(catcher.side, ball);
    return;
  }
  if (!goal_or_time_over(pm) && core_.world().time != last_back_passer_time_ && last_back_passer_ >= 0 &&
      core_.player(last_back_passer_).side == catcher.side && core_.sp().back_passes) {
    const bool before_is_opponent =
        before_last_back_passer_ >= 0 && core_.player(before_last_back_passer_).side != catcher.side;
    if (!(last_back_passer_ == slot && before_is_opponent)) {
      core_.set_player_state(last_back_passer_, BACK_PASS);
      call_back_pass(catcher.side);
    }
    return;
  }
  last_back_passer_ = -1;
  before_last_back_passer_ = -1;
}

void CatchRef::analyse() {
  const PlayMode pm = core_.mode();
  team_l_touched_ = false;
  team_r_touched_ = false;
  if (is_penalty_shootout(pm)) return;

  if (pm == PlayMode::Back_Pass_Left || pm == PlayMode::Back_Pass_Right) {
    const Side offender = pm == PlayMode::Back_Pass_Left ? Side::Left : Side::Right;
    ++after_back_pass_time_;
    if (after_back_pass_time_ > kAfterBackPassWait - kClearPlayerTime) core_.clear_players_from_ball(offender);
    if (after_back_pass_time_ > kAfterBackPassWait)
      core_.change_mode(offender == Side::Left ? PlayMode::IndFreeKick_Right : PlayMode::IndFreeKick_Left);
    return;
  }
  if (pm == PlayMode::CatchFault_Left || pm == PlayMode::CatchFault_Right) {
    const Side offender = pm == PlayMode::CatchFault_Left ? Side::Left : Side::Right;
    ++after_catch_fault_time_;
    if (after_catch_fault_time_ > kAfterCatchFaultWait - kClearPlayerTime) core_.clear_players_from_ball(offender);
    if (after_catch_fault_time_ > kAfterCatchFaultWait)
      core_.change_mode(offender == Side::Left ? PlayMode::FreeKick_Right : PlayMode::FreeKick_Left);
    return;
  }
  // A held ball that leaves the holder's penalty area (the goalie moved it out).
  const int holder = core_.world().ball_holder;
  if (holder >= 0 && !goal_or_time_over(pm)) {
    const Side side = core_.player(holder).side;
    if (!in_penalty_area(side, core_.world().ball.pos, core_.sp().ball_size))
      call_catch_fault(side, core_.world().ball.pos);
  }
}

void CatchRef::play_mode_change(PlayMode pm) {
  if (pm != PlayMode::PlayOn) {
    before_last_back_passer_ = -1;
    last_back_passer_ = -1;
  }
  // rcss tests the left mode twice here, so only the left variants reset; callBackPass and
  // callCatchFault reset the counters themselves.
  if (pm == PlayMode::Back_Pass_Left) {
    core_.clear_ball_catcher();
    after_back_pass_time_ = 0;
  } else if (pm == PlayMode::CatchFault_Left) {
    core_.clear_ball_catcher();
    after_catch_fault_time_ = 0;
  }
}

void CatchRef::call_back_pass(Side side) {
  Vec2 pos = truncate_to_pitch(core_.world().ball.pos);
  pos = move_out_of_goal_area(side, pos);
  core_.clear_ball_catcher();
  if (side == Side::Left) core_.place_ball(PlayMode::Back_Pass_Left, Side::Right, pos);
  else core_.place_ball(PlayMode::Back_Pass_Right, Side::Left, pos);
  last_back_passer_ = -1;
  after_back_pass_time_ = 0;
}

void CatchRef::call_catch_fault(Side side, Vec2 pos) {
  pos = truncate_to_pitch(pos);
  pos = move_out_of_penalty(side, pos);
  core_.clear_ball_catcher();
  if (side == Side::Left) core_.place_ball(PlayMode::CatchFault_Left, Side::Right, pos);
  else if (side == Side::Right) core_.place_ball(PlayMode::CatchFault_Right, Side::Left, pos);
  after_catch_fault_time_ = 0;
}

}  // namespace sim::referee
