// OffsideRef (spec §7.7): offside candidates marked at every kick, tackle and touch, the
// call when a candidate plays the ball, and the offside restart; plus the kick-off half rule
// (spec §7.3) that rcss keeps in this referee.
#include <cmath>

#include "sim/referee/components.hpp"

namespace sim::referee {

void OffsideRef::check_intentional_action(int slot) {
  if (!core_.sp().use_offside) return;
  const double area = core_.sp().offside_active_area_size;
  // Indexing: a call clears the candidate list.
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    const Candidate c = candidates_[i];
    if (c.slot != slot) continue;
    if ((core_.player(slot).pos - core_.world().ball.pos).r2() < area * area) {
      offside_pos_ = c.mark;
      call_offside();
    }
  }
}

void OffsideRef::analyse() {
  if (!core_.sp().use_offside) return;
  const PlayMode pm = core_.mode();
  if (is_penalty_shootout(pm)) return;
  if (pm == PlayMode::BeforeKickOff || pm == PlayMode::KickOff_Left || pm == PlayMode::KickOff_Right) {
    if (core_.sp().forbid_kick_off_offside) core_.place_players_in_their_field();
    return;
  }
  constexpr int kAfterOffsideWait = 30;
  constexpr int kClearPlayerTime = 5;
  if (pm == PlayMode::OffSide_Left || pm == PlayMode::OffSide_Right) {
    const Side offender = pm == PlayMode::OffSide_Left ? Side::Left : Side::Right;
    ++after_offside_time_;
    if (after_offside_time_ > kAfterOffsideWait - kClearPlayerTime) core_.clear_players_from_ball(offender);
    check_player_after_offside();
    if (after_offside_time_ > kAfterOffsideWait)
      core_.change_mode(offender == Side::Left ? PlayMode::FreeKick_Right : PlayMode::FreeKick_Left);
    return;
  }
  if (pm != PlayMode::PlayOn) candidates_.clear();
}

void OffsideRef::play_mode_change(PlayMode pm) {
  if (pm != PlayMode::PlayOn) candidates_.clear();
}

void OffsideRef::set_offside_mark(int slot, double accel) {
  if (!core_.sp().use_offside) return;
  const World& w = core_.world();
  // A second kick or touch in the same (time, stoppage) cancels the offside state.
  if (last_kick_time_ == w.time && last_kick_stoppage_time_ == w.stoppage) {
    last_kicker_side_ = Side::Neutral;
    candidates_.clear();
    return;
  }
  if (last_kick_time_ != w.time) last_kick_accel_ = 0.0;
  last_kick_time_ = w.time;
  last_kick_stoppage_time_ = w.stoppage;
  const Player& kicker = core_.player(slot);
  if (last_kick_accel_ < accel) {
    last_kicker_side_ = kicker.side;
    last_kick_accel_ = accel;
  }

  for (const Candidate& c : candidates_) {
    if (c.slot == slot) {
      offside_pos_ = c.mark;
      call_offside();
      return;
    }
  }
  candidates_.clear();

  const PlayMode pm = core_.mode();
  if (pm == PlayMode::GoalKick_Left || pm == PlayMode::GoalKick_Right || pm == PlayMode::KickIn_Left ||
      pm == PlayMode::KickIn_Right || pm == PlayMode::CornerKick_Left || pm == PlayMode::CornerKick_Right)
    return;

  if (kicker.side != Side::Left && kicker.side != Side::Right) return;
  // sgn maps the right team's kick onto the left team's: the defenders' second-largest
  // (sign-adjusted) x, searched from 0 so the line never lies in the attackers' own half.
  const double sgn = kicker.side == Side::Left ? 1.0 : -1.0;
  double first = 0.0;
  double second = 0.0;
  for (const Player& p : w.players) {
    if (!p.enabled || p.side == kicker.side) continue;
    const double x = sgn * p.pos.x;
    if (x > second) {
      second = x;
      if (second > first) std::swap(first, second);
    }
  }
  const double ball_x = sgn * w.ball.pos.x;
  const double line = second > ball_x ? second : ball_x;
  for (int s = 0; s < kNumPlayers; ++s) {
    const Player& p = w.at(s);
    if (!p.enabled || p.side != kicker.side || p.unum == kicker.unum) continue;
    if (sgn * p.pos.x > line) candidates_.push_back({s, {sgn * line, p.pos.y}});
  }
}

void OffsideRef::call_offside() {
  if (is_penalty_shootout(core_.mode())) return;
  if (last_kicker_side_ == Side::Neutral) return;
  const double margin = core_.sp().ckick_margin;
  const Rect pitch = Rect::from_center({0.0, 0.0}, {kPitchLength - 2.0 * margin, kPitchWidth - 2.0 * margin});
  const double gx = kPitchLength / 2.0 - kGoalAreaLength / 2.0;
  const Rect goal_l = Rect::from_center({-gx, 0.0}, {kGoalAreaLength, kGoalAreaWidth});
  const Rect goal_r = Rect::from_center({gx, 0.0}, {kGoalAreaLength, kGoalAreaWidth});

  const Vec2 m = offside_pos_;
  Vec2 pos = m;
  const double y_goal = (m.y > 0.0 ? 1.0 : -1.0) * kGoalAreaWidth / 2.0;
  if (m.x > kPitchLength / 2.0 || goal_r.contains(m)) {
    pos = {kPitchLength / 2.0 - kGoalAreaLength, y_goal};
  } else if (m.x < -kPitchLength / 2.0 || goal_l.contains(m)) {
    pos = {-kPitchLength / 2.0 + kGoalAreaLength, y_goal};
  } else if (!pitch.contains(m)) {
    pos = pitch.nearest_edge(m);
  }

  if (last_kicker_side_ == Side::Left) core_.place_ball(PlayMode::OffSide_Left, Side::Right, pos);
  else core_.place_ball(PlayMode::OffSide_Right, Side::Left, pos);
  core_.clear_ball_catcher();
  candidates_.clear();
  core_.place_players_in_field();
  after_offside_time_ = 0;
}

void OffsideRef::check_player_after_offside() {
  const PlayMode pm = core_.mode();
  Side offender;
  Rect allowed;  // the offender's side of the mark
  if (pm == PlayMode::OffSide_Right) {
    offender = Side::Right;
    allowed = Rect::from_center({kPitchLength / 4.0 + offside_pos_.x / 2.0, 0.0},
                                {kPitchLength / 2.0 - offside_pos_.x, kPitchWidth});
  } else if (pm == PlayMode::OffSide_Left) {
    offender = Side::Left;
    allowed = Rect::from_center({-kPitchLength / 4.0 + offside_pos_.x / 2.0, 0.0},
                                {kPitchLength / 2.0 + offside_pos_.x, kPitchWidth});
  } else {
    return;
  }
  const Circle near_mark{offside_pos_, 2.5};  // rcss hard-codes 2.5 here
  const double kick_margin = core_.sp().offside_kick_margin;
  for (Player& p : core_.world().players) {
    if (!p.enabled || p.side != offender) continue;
    if (near_mark.contains(p.pos)) p.pos = near_mark.nearest_edge(p.pos);
    if (!allowed.contains(p.pos)) {
      p.pos = allowed.nearest_v_edge(p.pos) +
              Vec2(offender == Side::Right ? kick_margin : -kick_margin, 0.0);
    }
  }
}

}  // namespace sim::referee
