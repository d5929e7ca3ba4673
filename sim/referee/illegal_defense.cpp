// IllegalDefenseRef (spec §7.11): too many defenders in front of their own goal while the
// opponents attack, for illegal_defense_duration steps. Off while illegal_defense_number = 0.
#include <cmath>

#include "sim/referee/components.hpp"

namespace sim::referee {

void IllegalDefenseRef::kick_taken(int slot, double /*accel*/) {
  if (!enabled()) return;
  const Side side = core_.player(slot).side;
  const int t = core_.world().time;
  // Simultaneous kicks by both sides leave no attacking side.
  if (last_kick_time_ == t && (side != last_kicker_side_ || last_kicker_side_ == Side::Neutral)) {
    last_kicker_side_ = Side::Neutral;
    return;
  }
  last_kick_time_ = t;
  last_kicker_side_ = side;
}

void IllegalDefenseRef::analyse() {
  if (!enabled()) return;
  const PlayMode pm = core_.mode();
  if (is_penalty_shootout(pm)) return;
  if (pm != PlayMode::PlayOn && pm != PlayMode::IllegalDefense_Left && pm != PlayMode::IllegalDefense_Right)
    return;

  constexpr int kAfterIllegalDefenseWait = 30;
  constexpr int kClearPlayerTime = 5;
  if (pm == PlayMode::IllegalDefense_Left || pm == PlayMode::IllegalDefense_Right) {
    const Side offender = pm == PlayMode::IllegalDefense_Left ? Side::Left : Side::Right;
    ++after_illegal_defense_time_;
    if (after_illegal_defense_time_ > kAfterIllegalDefenseWait - kClearPlayerTime)
      core_.clear_players_from_ball(offender);
    if (after_illegal_defense_time_ > kAfterIllegalDefenseWait)
      core_.change_mode(offender == Side::Left ? PlayMode::FreeKick_Right : PlayMode::FreeKick_Left);
    return;
  }

  const ServerParams& sp = core_.sp();
  World& w = core_.world();
  const double zone_x = kPitchLength / 2.0 - sp.illegal_defense_dist_x;  // 36 by default
  const double half_width = sp.illegal_defense_width / 2.0;
  int left_illegal = 0;
  int right_illegal = 0;
  for (Player& p : w.players) {
    if (!p.enabled) continue;
    if (w.ball.pos.x < 0.0 && last_kicker_side_ == Side::Right && p.side == Side::Left) {
      if (p.pos.x < -zone_x && std::fabs(p.pos.y) < half_width) {
        ++left_illegal;
        p.state |= ILLEGAL_DEFENSE;
      }
    } else if (w.ball.pos.x > 0.0 && last_kicker_side_ == Side::Left && p.side == Side::Right) {
      if (p.pos.x > zone_x && std::fabs(p.pos.y) < half_width) {
        ++right_illegal;
        p.state |= ILLEGAL_DEFENSE;
      }
    }
  }
  left_counter_ = left_illegal >= sp.illegal_defense_number ? left_counter_ + 1 : 0;
  right_counter_ = right_illegal >= sp.illegal_defense_number ? right_counter_ + 1 : 0;

  // The restart is a free kick in front of the offender's goal.
  if (left_counter_ >= sp.illegal_defense_duration) {
    core_.clear_ball_catcher();
    core_.place_ball(PlayMode::IllegalDefense_Left, Side::Right, {-41.5, 0.0});
    left_counter_ = 0;
    after_illegal_defense_time_ = 0;
  }
  if (right_counter_ >= sp.illegal_defense_duration) {
    core_.clear_ball_catcher();
    core_.place_ball(PlayMode::IllegalDefense_Right, Side::Left, {41.5, 0.0});
    right_counter_ = 0;
    after_illegal_defense_time_ = 0;
  }
}

void IllegalDefenseRef::play_mode_change(PlayMode pm) {
  if (pm == PlayMode::IllegalDefense_Left || pm == PlayMode::IllegalDefense_Right) after_illegal_defense_time_ = 0;
}

}  // namespace sim::referee
