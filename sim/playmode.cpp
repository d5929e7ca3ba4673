#include "sim/playmode.hpp"

#include <array>

namespace sim {
namespace {

constexpr std::array<std::string_view, static_cast<std::size_t>(PlayMode::Count)> kNames = {
    "before_kick_off", "time_over", "play_on", "kick_off_l", "kick_off_r", "kick_in_l", "kick_in_r",
    "free_kick_l", "free_kick_r", "corner_kick_l", "corner_kick_r", "goal_kick_l", "goal_kick_r",
    "goal_l", "goal_r", "drop_ball", "offside_l", "offside_r", "penalty_kick_l", "penalty_kick_r",
    "first_half_over", "pause", "human_judge", "foul_charge_l", "foul_charge_r", "foul_push_l",
    "foul_push_r", "foul_multiple_attack_l", "foul_multiple_attack_r", "foul_ballout_l",
    "foul_ballout_r", "back_pass_l", "back_pass_r", "free_kick_fault_l", "free_kick_fault_r",
    "catch_fault_l", "catch_fault_r", "indirect_free_kick_l", "indirect_free_kick_r",
    "penalty_setup_l", "penalty_setup_r", "penalty_ready_l", "penalty_ready_r", "penalty_taken_l",
    "penalty_taken_r", "penalty_miss_l", "penalty_miss_r", "penalty_score_l", "penalty_score_r",
    "illegal_defense_l", "illegal_defense_r",
};

}  // namespace

std::string_view playmode_name(PlayMode m) {
  const auto i = static_cast<std::size_t>(m);
  return i < kNames.size() ? kNames[i] : std::string_view("unknown_playmode");
}

std::optional<PlayMode> playmode_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == name) return static_cast<PlayMode>(i);
  return std::nullopt;
}

bool is_stoppage_mode(PlayMode m) {
  switch (m) {
    case PlayMode::AfterGoal_Left: case PlayMode::AfterGoal_Right:
    case PlayMode::OffSide_Left: case PlayMode::OffSide_Right:
    case PlayMode::IllegalDefense_Left: case PlayMode::IllegalDefense_Right:
    case PlayMode::Foul_Charge_Left: case PlayMode::Foul_Charge_Right:
    case PlayMode::Foul_Push_Left: case PlayMode::Foul_Push_Right:
    case PlayMode::Back_Pass_Left: case PlayMode::Back_Pass_Right:
    case PlayMode::Free_Kick_Fault_Left: case PlayMode::Free_Kick_Fault_Right:
    case PlayMode::CatchFault_Left: case PlayMode::CatchFault_Right:
      return true;
    default:
      return false;
  }
}

}  // namespace sim
