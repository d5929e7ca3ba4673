// FreeKickRef (spec §7.6, §7.9): set plays turn into play_on on a kick or a moving ball,
// players are kept clear, goal kicks, drop-ball timers and free-kick faults.
#include "sim/referee/components.hpp"

namespace sim::referee {
namespace {

constexpr int kAfterFreeKickFaultWait = 30;
constexpr int kClearPlayerTime = 5;

bool is_goal_kick(PlayMode pm) { return pm == PlayMode::GoalKick_Left || pm == PlayMode::GoalKick_Right; }

/// Set plays with a drop-ball timer and a play_on switch by kick (goal kicks excluded).
bool is_free_kick(PlayMode pm) {
  switch (pm) {
    case PlayMode::KickOff_Left: case PlayMode::KickOff_Right: case PlayMode::KickIn_Left:
    case PlayMode::KickIn_Right: case PlayMode::FreeKick_Left: case PlayMode::FreeKick_Right:
    case PlayMode::CornerKick_Left: case PlayMode::CornerKick_Right: case PlayMode::IndFreeKick_Left:
    case PlayMode::IndFreeKick_Right:
      return true;
    default:
      return false;
  }
}

/// True when the opponents of the goal-kick side play the ball during a goal kick.
bool opponent_in_goal_kick(PlayMode pm, Side side) {
  return (pm == PlayMode::GoalKick_Left && side != Side::Left) ||
         (pm == PlayMode::GoalKick_Right && side != Side::Right);
}

}  // namespace

void FreeKickRef::kick_taken(int slot, double /*accel*/) {
  const PlayMode pm = core_.mode();
  if (is_penalty_shootout(pm)) return;
  const Player& kicker = core_.player(slot);
  const bool faults = core_.sp().free_kick_faults;
  const bool proper = core_.sp().proper_goal_kicks;

  if (is_goal_kick(pm)) {
    if (opponent_in_goal_kick(pm, kicker.side)) {
      // An opponent kicked the ball inside the area: the goal kick is taken again.
      core_.award_goal_kick(opposite(kicker.side), core_.world().ball.pos);
      goal_kick_count_ = -1;
      kick_taken_ = false;
      return;
    }
    if (kick_taken_) {
      const Player& taker = core_.player(kick_taker_);
      if (slot != kick_taker_) {
        // The ball was not kicked straight out of the area.
        if (proper) core_.award_goal_kick(taker.side, core_.world().ball.pos);
      } else if (kick_taker_dashes_ != taker.count.dash) {
        if (faults) {
          core_.set_player_state(kick_taker_, FREE_KICK_FAULT);
          call_free_kick_fault(kicker.side, core_.world().ball.pos);
        } else if (proper) {
          core_.award_goal_kick(taker.side, core_.world().ball.pos);
        }
      }
      // otherwise: a compound kick
    }
    kick_taken_ = true;
    kick_taker_ = slot;
    kick_taker_dashes_ = kicker.count.dash;
  } else if (pm == PlayMode::OffSide_Left || pm == PlayMode::OffSide_Right) {
    // nothing
  } else if (pm != PlayMode::PlayOn) {
    kick_taken_ = true;
    kick_taker_ = slot;
    kick_taker_dashes_ = kicker.count.dash;
    core_.change_mode(PlayMode::PlayOn);
  } else if (kick_taken_) {
    if (kick_taker_ == slot && faults) {
      const Player& taker = core_.player(kick_taker_);
      if (taker.count.dash > kick_taker_dashes_) {
        core_.set_player_state(kick_taker_, FREE_KICK_FAULT);
        call_free_kick_fault(taker.side, core_.world().ball.pos);
      }
    } else {
      kick_taken_ = false;
    }
  }
}

void FreeKickRef::ball_touched(int slot) {
  const Player& p = core_.player(slot);
  if (opponent_in_goal_kick(core_.mode(), p.side)) {
    core_.award_goal_kick(opposite(p.side), core_.world().ball.pos);
    goal_kick_count_ = -1;
    kick_taken_ = false;
    return;
  }
  if (!kick_taken_) return;
  if (kick_taker_ == slot && core_.sp().free_kick_faults) {
    const Player& taker = core_.player(kick_taker_);
    // A touch without a dash since the kick is the ball rolling into the taker: no fault.
    if (taker.count.dash > kick_taker_dashes_) {
      core_.set_player_state(kick_taker_, FREE_KICK_FAULT);
      call_free_kick_fault(taker.side, core_.world().ball.pos);
    }
  } else {
    kick_taken_ = false;
  }
}

void FreeKickRef::analyse() {
  const PlayMode pm = core_.mode();
  if (is_penalty_shootout(pm)) return;

  if (pm == PlayMode::Free_Kick_Fault_Left || pm == PlayMode::Free_Kick_Fault_Right) {
    const Side offender = pm == PlayMode::Free_Kick_Fault_Left ? Side::Left : Side::Right;
    ++after_free_kick_fault_time_;
    if (after_free_kick_fault_time_ > kAfterFreeKickFaultWait - kClearPlayerTime)
      core_.clear_players_from_ball(offender);
    if (after_free_kick_fault_time_ > kAfterFreeKickFaultWait)
      core_.change_mode(offender == Side::Left ? PlayMode::FreeKick_Right : PlayMode::FreeKick_Left);
    return;
  }
  if (pm == PlayMode::Back_Pass_Left || pm == PlayMode::Back_Pass_Right || pm == PlayMode::CatchFault_Left ||
      pm == PlayMode::CatchFault_Right)
    return;  // CatchRef's business

  const double ball_size = core_.sp().ball_size;
  if (is_goal_kick(pm)) {
    place_players_for_goal_kick();
    core_.place_players_in_field();
    if (!in_penalty_area(Side::Neutral, core_.world().ball.pos, ball_size)) {
      core_.change_mode(PlayMode::PlayOn);
    } else if (kick_taken_ && core_.sp().proper_goal_kicks) {
      if (ball_stopped()) {
        const Side taker_side = core_.player(kick_taker_).side;
        if (too_many_goal_kicks()) core_.award_free_kick(opposite(taker_side), core_.world().ball.pos);
        else core_.award_goal_kick(taker_side, core_.world().ball.pos);
      }
    } else {
      if (timer_ > -1) --timer_;
      if (timer_ == 0) core_.award_drop_ball(core_.world().ball.pos);
    }
    return;
  }

  // `pm` is the mode this step started the analysis with: the checks below keep using it
  // after a switch to play_on, as rcss does.
  const bool stopped_mode = pm == PlayMode::PlayOn || pm == PlayMode::BeforeKickOff ||
                            pm == PlayMode::TimeOver || is_stoppage_mode(pm);
  if (!stopped_mode) {
    const Vec2 v = core_.world().ball.vel;
    if (v.x != 0.0 || v.y != 0.0) core_.change_mode(PlayMode::PlayOn);
  }
  core_.place_players_in_field();
  // Every mode but these keeps the non-kicking side clear, before_kick_off and (as in rcss)
  // the after-goal pause included.
  const bool after_goal = pm == PlayMode::AfterGoal_Left || pm == PlayMode::AfterGoal_Right;
  const bool clearing_mode = pm != PlayMode::PlayOn && pm != PlayMode::TimeOver && !is_goal_kick(pm) &&
                             (after_goal || !is_stoppage_mode(pm));
  if (clearing_mode) core_.clear_players_from_ball(opposite(core_.kick_off_side()));
  if (is_free_kick(pm)) {
    if (timer_ > -1) --timer_;
    if (timer_ == 0) core_.award_drop_ball(core_.world().ball.pos);
  }
}

void FreeKickRef::play_mode_change(PlayMode pm) {
  if (pm != PlayMode::PlayOn) kick_taken_ = false;

  switch (pm) {
    case PlayMode::KickOff_Left: case PlayMode::KickIn_Left: case PlayMode::FreeKick_Left:
    case PlayMode::IndFreeKick_Left: case PlayMode::CornerKick_Left: case PlayMode::GoalKick_Left:
      core_.clear_players_from_ball(Side::Right);
      break;
    case PlayMode::KickOff_Right: case PlayMode::KickIn_Right: case PlayMode::FreeKick_Right:
    case PlayMode::IndFreeKick_Right: case PlayMode::CornerKick_Right: case PlayMode::GoalKick_Right:
      core_.clear_players_from_ball(Side::Left);
      break;
    case PlayMode::Drop_Ball:
      core_.clear_players_from_ball(Side::Neutral);
      break;
    default:
      break;
  }

  if (is_goal_kick(pm)) {
    timer_ = core_.sp().drop_ball_time;
    // rcss tests the stadium's mode, which is already the new one: the count always grows.
    if (!is_goal_kick(core_.mode())) goal_kick_count_ = 0;
    else ++goal_kick_count_;
  } else {
    goal_kick_count_ = 0;
  }
  if (is_free_kick(pm)) timer_ = core_.sp().drop_ball_time;
  if (!is_free_kick(pm) && !is_goal_kick(pm)) timer_ = -1;

  if (pm == PlayMode::Free_Kick_Fault_Left || pm == PlayMode::Free_Kick_Fault_Right) {
    core_.clear_ball_catcher();
    after_free_kick_fault_time_ = 0;
  }
}

void FreeKickRef::call_free_kick_fault(Side side, Vec2 pos) {
  pos = truncate_to_pitch(pos);
  pos = move_out_of_penalty(side, pos);
  core_.clear_ball_catcher();
  if (side == Side::Left) core_.place_ball(PlayMode::Free_Kick_Fault_Left, Side::Right, pos);
  else if (side == Side::Right) core_.place_ball(PlayMode::Free_Kick_Fault_Right, Side::Left, pos);
  after_free_kick_fault_time_ = 0;
}

bool FreeKickRef::ball_stopped() { return core_.world().ball.vel.r() < core_.sp().stopped_ball_vel; }

bool FreeKickRef::too_many_goal_kicks() const { return goal_kick_count_ >= core_.sp().max_goal_kicks; }

void FreeKickRef::place_players_for_goal_kick() {
  const PlayMode pm = core_.mode();
  const Side opponents = pm == PlayMode::GoalKick_Left ? Side::Right : Side::Left;
  const double sgn = side_sign(opponents);  // the area is at the opponents' attacking end
  const double cx = kPitchLength / 2.0 - kPenaltyAreaLength / 2.0;
  const Rect area = Rect::from_center({pm == PlayMode::GoalKick_Left ? -cx : cx, 0.0},
                                      {kPenaltyAreaLength, kPenaltyAreaWidth});
  for (Player& p : core_.world().players) {
    if (!p.enabled || p.side != opponents) continue;
    const double size = core_.player_size(p);
    const Rect grown{area.left - size, area.right + size, area.top - size, area.bottom + size};
    if (!grown.contains(p.pos)) continue;
    Vec2 np = grown.nearest_edge(p.pos);
    // An edge behind the goal line is no way out: go to the front of the area instead.
    if (np.x * sgn >= kPitchLength / 2.0) np.x = (kPitchLength / 2.0 - kPenaltyAreaLength - size) * sgn;
    p.pos = np;
  }
}

}  // namespace sim::referee
