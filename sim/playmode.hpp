// Play modes with their rcss protocol names (spec §7.1) and sides.
#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

namespace sim {

/// Team side. rcss values: LEFT = +1, RIGHT = -1, NEUTRAL = 0.
enum class Side : int { Left = 1, Neutral = 0, Right = -1 };

inline constexpr int side_sign(Side s) { return static_cast<int>(s); }
inline constexpr Side opposite(Side s) {
  return s == Side::Left ? Side::Right : (s == Side::Right ? Side::Left : Side::Neutral);
}
/// 0 for left, 1 for right (array index).
inline constexpr int side_index(Side s) { return s == Side::Right ? 1 : 0; }
inline constexpr char side_char(Side s) { return s == Side::Right ? 'r' : 'l'; }

/// rcss PlayMode, in the enum order of src/types.h (PM_Null omitted).
enum class PlayMode : std::uint8_t {
  BeforeKickOff, TimeOver, PlayOn, KickOff_Left, KickOff_Right, KickIn_Left, KickIn_Right,
  FreeKick_Left, FreeKick_Right, CornerKick_Left, CornerKick_Right, GoalKick_Left, GoalKick_Right,
  AfterGoal_Left, AfterGoal_Right, Drop_Ball, OffSide_Left, OffSide_Right, PK_Left, PK_Right,
  FirstHalfOver, Pause, Human, Foul_Charge_Left, Foul_Charge_Right, Foul_Push_Left, Foul_Push_Right,
  Foul_MultipleAttacker_Left, Foul_MultipleAttacker_Right, Foul_BallOut_Left, Foul_BallOut_Right,
  Back_Pass_Left, Back_Pass_Right, Free_Kick_Fault_Left, Free_Kick_Fault_Right, CatchFault_Left,
  CatchFault_Right, IndFreeKick_Left, IndFreeKick_Right, PenaltySetup_Left, PenaltySetup_Right,
  PenaltyReady_Left, PenaltyReady_Right, PenaltyTaken_Left, PenaltyTaken_Right, PenaltyMiss_Left,
  PenaltyMiss_Right, PenaltyScore_Left, PenaltyScore_Right, IllegalDefense_Left,
  IllegalDefense_Right, Count
};

/// Protocol name, e.g. "kick_off_l".
std::string_view playmode_name(PlayMode m);
/// Inverse of playmode_name.
std::optional<PlayMode> playmode_from_name(std::string_view name);

/// The _l/_r variant of a sided mode family: sided(PlayMode::KickOff_Left, Side::Right) == KickOff_Right.
inline constexpr PlayMode sided(PlayMode left_variant, Side s) {
  return static_cast<PlayMode>(static_cast<int>(left_variant) + (s == Side::Right ? 1 : 0));
}

/// True for goal_*, offside_*, illegal_defense_*, foul_*, back_pass_*, free_kick_fault_*,
/// catch_fault_*: modes in which time does not advance (spec §3.1).
bool is_stoppage_mode(PlayMode m);

}  // namespace sim
