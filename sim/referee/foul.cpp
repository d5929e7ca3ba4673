// FoulRef and Referee::checkFoul (spec §7.10): a successful tackle that charges a dashing
// opponent, or an intentional foul, is judged with the physics stream; the call, the cards
// and the restart.
#include <cmath>

#include "sim/referee/components.hpp"

namespace sim::referee {

FoulCheck check_foul(Core& core, int tackler_slot, bool foul) {
  FoulCheck out;
  World& w = core.world();
  const Player& tackler = core.player(tackler_slot);
  const double detect_p = core.type_of(tackler).foul_detect_probability;
  const double red_p = core.sp().red_card_probability;
  const double ball_dist2 = (tackler.pos - w.ball.pos).r2();
  const double ball_angle = (w.ball.pos - tackler.pos).th();
  const double tackler_size = core.player_size(tackler);

  for (int slot = 0; slot < kNumPlayers; ++slot) {
    Player& p = core.player(slot);
    if (!p.enabled || p.side == tackler.side) continue;
    if (!core.ball_kickable(p)) continue;

    bool detected = false;
    if (foul) {
      // Player::setFoulCharged: the victim is frozen for foul_cycles.
      p.foul_cycles = core.sp().foul_cycles;
      p.command_done = true;
      p.state |= FOUL_CHARGED;
      if (core.rng().bernoulli(detect_p)) {
        detected = true;
        out.charge = true;
      }
    }
    if (p.dash_cycles < 0) continue;  // not dashing: no charge
    Vec2 rel = p.pos - tackler.pos;
    if (rel.r2() > ball_dist2) continue;  // farther away than the ball
    rel = rel.rotated(-ball_angle);
    if (rel.x < 0.0 || std::fabs(rel.y) > core.player_size(p) + tackler_size) continue;  // not in the way
    if (std::fabs(normalize_angle(p.body - ball_angle)) > kPi * 0.5) continue;  // not facing the ball

    if (foul) {
      if (detected) {
        out.yellow = true;
        if (core.rng().bernoulli(red_p)) {
          out.yellow = false;
          out.red = true;
        }
      }
    } else if (core.rng().bernoulli(detect_p)) {
      out.charge = true;
      if (core.rng().bernoulli(red_p)) out.yellow = true;
    }
  }
  return out;
}

void FoulRef::tackle_taken(int slot, double /*accel*/, bool foul) {
  if (is_penalty_shootout(core_.mode())) return;
  const FoulCheck c = check_foul(core_, slot, foul);
  if (c.red) {
    call_foul(slot);
    core_.red_card(slot);
  } else if (c.yellow) {
    call_foul(slot);
    core_.yellow_card(slot);
  } else if (c.charge) {
    call_foul(slot);
  }
}

void FoulRef::call_foul(int tackler_slot) {
  const Player& tackler = core_.player(tackler_slot);
  Vec2 pos = truncate_to_pitch(tackler.pos);
  pos = move_out_of_goal_area(Side::Neutral, pos);
  core_.clear_ball_catcher();
  if (tackler.side == Side::Left) {
    pos = move_out_of_penalty(Side::Right, pos);
    core_.place_ball(PlayMode::Foul_Charge_Left, Side::Right, pos);
  } else if (tackler.side == Side::Right) {
    pos = move_out_of_penalty(Side::Left, pos);
    core_.place_ball(PlayMode::Foul_Charge_Right, Side::Left, pos);
  }
  core_.punish_foul_play(tackler_slot);
  after_foul_time_ = 0;
}

void FoulRef::analyse() {
  const PlayMode pm = core_.mode();
  if (is_penalty_shootout(pm)) return;
  constexpr int kAfterFoulWait = 30;
  constexpr int kClearPlayerTime = 5;
  Side offender = Side::Neutral;
  if (pm == PlayMode::Foul_Charge_Left || pm == PlayMode::Foul_Push_Left) offender = Side::Left;
  if (pm == PlayMode::Foul_Charge_Right || pm == PlayMode::Foul_Push_Right) offender = Side::Right;
  if (offender == Side::Neutral) return;

  ++after_foul_time_;
  if (after_foul_time_ > kAfterFoulWait - kClearPlayerTime) core_.clear_players_from_ball(offender);
  if (after_foul_time_ > kAfterFoulWait) {
    const Side victim = opposite(offender);
    // In the offender's own penalty area the restart is indirect.
    const bool in_area = in_penalty_area(offender, core_.world().ball.pos, core_.sp().ball_size);
    if (victim == Side::Left)
      core_.change_mode(in_area ? PlayMode::IndFreeKick_Left : PlayMode::FreeKick_Left);
    else
      core_.change_mode(in_area ? PlayMode::IndFreeKick_Right : PlayMode::FreeKick_Right);
  }
}

void FoulRef::play_mode_change(PlayMode pm) {
  if (pm == PlayMode::Foul_Charge_Left || pm == PlayMode::Foul_Charge_Right || pm == PlayMode::Foul_Push_Left ||
      pm == PlayMode::Foul_Push_Right)
    after_foul_time_ = 0;
}

}  // namespace sim::referee
