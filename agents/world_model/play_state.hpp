// The match state a client learns from the referee's (hear T referee MSG) messages
// (spec §7.1, §7.13): play mode, score, who holds the ball in the hands, the shoot-out's goal.
#pragma once
#include <string_view>

#include "sim/playmode.hpp"

namespace agents::world_model {

/// What one referee message was, beyond a new play mode.
enum class RefereeEvent {
  None,        ///< not understood, or a message with no effect here (cards, half_time, ...)
  Mode,        ///< a new play mode (its protocol name, or goal_X_N)
  GoalieCatch, ///< goalie_catch_ball_l|r
  Onfield,     ///< penalty_onfield_l|r: the shoot-out's goal is chosen
};

/// The referee's view, kept from the messages heard so far.
struct PlayState {
  sim::PlayMode mode = sim::PlayMode::BeforeKickOff;  ///< the mode at connection, until told otherwise
  int score_left = 0, score_right = 0;
  /// Side whose goalie holds the ball (goalie_catch_ball_X, then its free kick); Neutral: nobody.
  sim::Side holder = sim::Side::Neutral;
  /// Global x of the goal the shoot-out is played on (penalty_onfield_l: the left goal); 0 unknown.
  double shootout_goal_x = 0.0;

  /// Takes one referee message and says what it was.
  RefereeEvent hear(std::string_view message);

  int score(sim::Side side) const { return side == sim::Side::Right ? score_right : score_left; }
};

}  // namespace agents::world_model
