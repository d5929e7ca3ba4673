// The referees of rcssserver (spec §7) bundled in one object: TimeRef, BallStuckRef,
// OffsideRef, FreeKickRef, TouchRef, CatchRef, FoulRef, IllegalDefenseRef and PenaltyRef
// (KeepawayRef is left out: `keepaway` is off by default and ignored), with the play-mode
// changes and set-play placements they make.
// The simulator calls the event hooks as rcss's Stadium does; analyse() runs once per step.
// The machinery lives in sim/referee/core.hpp and sim/referee/components.hpp.
#pragma once
#include <memory>
#include <vector>

#include "sim/playmode.hpp"
#include "sim/world.hpp"

namespace sim {

class Simulator;

namespace referee {
class Core;

/// A type change made by the referee (the first kick-off's assignment), to be told to the
/// clients as (change_player_type UNUM TYPE) to teammates and (change_player_type UNUM) to opponents.
struct Substitution {
  int slot = 0;
  int type = 0;
};
}  // namespace referee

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
  /// The side that takes the current set play (Neutral after a drop ball).
  Side kick_off_side() const;
  /// The winner of a shoot-out decided by coin toss (pen_random_winner), Neutral otherwise.
  Side penalty_winner() const;
  /// The type changes of the first kick-off's automatic assignment (spec §2.4) made since the
  /// last call: the simulator owes (change_player_type ...) messages for them.
  std::vector<referee::Substitution> take_substitutions();
  /// The same changes, left in place (the perception delivers each once, sim/perceive.hpp).
  const std::vector<referee::Substitution>& substitutions() const;

  /// The machinery, for tests and tools that inspect referee state.
  referee::Core& core() { return *core_; }
  const referee::Core& core() const { return *core_; }

 private:
  class Adapter;
  std::unique_ptr<Adapter> adapter_;
  std::unique_ptr<referee::Core> core_;
};

}  // namespace sim
