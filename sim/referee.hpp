// The referees of rcssserver (spec §7) bundled in one object: TimeRef, BallStuckRef,
// OffsideRef, FreeKickRef, TouchRef, CatchRef, FoulRef, IllegalDefenseRef, KeepawayRef
// and PenaltyRef, with the play-mode changes and set-play placements they make.
// The simulator calls the event hooks as rcss's Stadium does; analyse() runs once per step.
#pragma once

#include "sim/playmode.hpp"
#include "sim/world.hpp"

namespace sim {

class Simulator;

class Referee {
 public:
  explicit Referee(Simulator& sim);
  ~Referee();
  Referee(const Referee&) = delete;
  Referee& operator=(const Referee&) = delete;

  /// All referees' analyse() in registration order (spec §3.3 step 5).
  void analyse();

  /// Stadium::change_play_mode: sets the mode, announces it, notifies every referee.
  void change_mode(PlayMode mode);

  // Event hooks (called immediately, from commands or collisions).
  void kick_taken(int slot, double accel);
  void failed_kick_taken(int slot);
  void tackle_taken(int slot, double accel, bool foul);
  void failed_tackle_taken(int slot);
  void ball_touched(int slot);
  void ball_caught(int slot);
  void ball_punched(int slot);

  /// Stadium::kickOff (spec §7.2).
  void kick_off();
  /// Called at the start of the movement phase, before objects move (remembers the ball position).
  void before_move();

 private:
  struct State;
  Simulator& sim_;
  State* s_;
};

}  // namespace sim
