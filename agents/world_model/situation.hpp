// The play mode as one team reads it: whose set play, whose offence, whose penalty.
#pragma once
#include "sim/playmode.hpp"

namespace agents::world_model {

enum class Situation {
  BeforeKickOff,  ///< before_kick_off: players may move
  AfterGoal,      ///< goal_l/r: players may move until the kick-off
  PlayOn,         ///< play_on and drop_ball
  OurSetPlay,     ///< kick_off, kick_in, free_kick, corner_kick, goal_kick, indirect_free_kick of our side
  TheirSetPlay,   ///< the same modes of the other side
  OurOffence,     ///< offside, foul_*, back_pass, free_kick_fault, catch_fault, illegal_defense by us
  TheirOffence,   ///< the same, by them: our free kick follows
  OurPenalty,     ///< penalty_setup/ready/taken/miss/score, our kick
  TheirPenalty,   ///< the same, their kick
  Idle,           ///< time_over and the modes only a human or trainer sets
};

/// How `side` reads `mode`.
Situation situation_of(sim::PlayMode mode, sim::Side side);

/// True for goal_kick_l/r.
bool is_goal_kick(sim::PlayMode mode);
/// True for kick_off_l/r.
bool is_kick_off(sim::PlayMode mode);

}  // namespace agents::world_model
