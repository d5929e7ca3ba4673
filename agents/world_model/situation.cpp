#include "agents/world_model/situation.hpp"

#include <string_view>

namespace agents::world_model {
namespace {

using sim::PlayMode;

// The side a sided mode names: every sided rcss mode name ends in _l or _r.
sim::Side suffix_side(PlayMode m) {
  const std::string_view name = sim::playmode_name(m);
  if (name.size() > 2 && name[name.size() - 2] == '_') {
    if (name.back() == 'l') return sim::Side::Left;
    if (name.back() == 'r') return sim::Side::Right;
  }
  return sim::Side::Neutral;
}

bool is_set_play(PlayMode m) {
  switch (m) {
    case PlayMode::KickOff_Left: case PlayMode::KickOff_Right:
    case PlayMode::KickIn_Left: case PlayMode::KickIn_Right:
    case PlayMode::FreeKick_Left: case PlayMode::FreeKick_Right:
    case PlayMode::CornerKick_Left: case PlayMode::CornerKick_Right:
    case PlayMode::GoalKick_Left: case PlayMode::GoalKick_Right:
    case PlayMode::IndFreeKick_Left: case PlayMode::IndFreeKick_Right:
      return true;
    default:
      return false;
  }
}

bool is_offence(PlayMode m) {
  switch (m) {
    case PlayMode::OffSide_Left: case PlayMode::OffSide_Right:
    case PlayMode::Foul_Charge_Left: case PlayMode::Foul_Charge_Right:
    case PlayMode::Foul_Push_Left: case PlayMode::Foul_Push_Right:
    case PlayMode::Foul_MultipleAttacker_Left: case PlayMode::Foul_MultipleAttacker_Right:
    case PlayMode::Foul_BallOut_Left: case PlayMode::Foul_BallOut_Right:
    case PlayMode::Back_Pass_Left: case PlayMode::Back_Pass_Right:
    case PlayMode::Free_Kick_Fault_Left: case PlayMode::Free_Kick_Fault_Right:
    case PlayMode::CatchFault_Left: case PlayMode::CatchFault_Right:
    case PlayMode::IllegalDefense_Left: case PlayMode::IllegalDefense_Right:
      return true;
    default:
      return false;
  }
}

bool is_penalty(PlayMode m) {
  switch (m) {
    case PlayMode::PenaltySetup_Left: case PlayMode::PenaltySetup_Right:
    case PlayMode::PenaltyReady_Left: case PlayMode::PenaltyReady_Right:
    case PlayMode::PenaltyTaken_Left: case PlayMode::PenaltyTaken_Right:
    case PlayMode::PenaltyMiss_Left: case PlayMode::PenaltyMiss_Right:
    case PlayMode::PenaltyScore_Left: case PlayMode::PenaltyScore_Right:
      return true;
    default:
      return false;
  }
}

}  // namespace

Situation situation_of(PlayMode mode, sim::Side side) {
  switch (mode) {
    case PlayMode::BeforeKickOff: return Situation::BeforeKickOff;
    case PlayMode::AfterGoal_Left: case PlayMode::AfterGoal_Right: return Situation::AfterGoal;
    case PlayMode::PlayOn: case PlayMode::Drop_Ball: return Situation::PlayOn;
    default: break;
  }
  const bool ours = suffix_side(mode) == side;
  if (is_set_play(mode)) return ours ? Situation::OurSetPlay : Situation::TheirSetPlay;
  if (is_offence(mode)) return ours ? Situation::OurOffence : Situation::TheirOffence;
  if (is_penalty(mode)) return ours ? Situation::OurPenalty : Situation::TheirPenalty;
  return Situation::Idle;
}

bool is_goal_kick(PlayMode mode) { return mode == PlayMode::GoalKick_Left || mode == PlayMode::GoalKick_Right; }
bool is_kick_off(PlayMode mode) { return mode == PlayMode::KickOff_Left || mode == PlayMode::KickOff_Right; }

}  // namespace agents::world_model
