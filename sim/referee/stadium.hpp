// What the referees need from the simulator they judge: the world, the parameters,
// the player types, the physics random stream and a few stadium services. The
// Simulator is its only implementation (sim/referee/referee.cpp); the referee tests drive the
// referees through a real Simulator too.
#pragma once
#include <string>

#include "sim/params.hpp"
#include "sim/player_type.hpp"
#include "sim/rng.hpp"
#include "sim/world.hpp"

namespace sim::referee {

class Stadium {
 public:
  virtual ~Stadium() = default;

  virtual World& world() = 0;
  virtual const Params& params() const = 0;
  virtual const PlayerType& type_of(const Player& p) const = 0;
  /// Number of player types available (ids 0 .. n-1).
  virtual int num_types() const = 0;
  /// The physics stream: every referee draw comes from it.
  virtual Rng& rng() = 0;
  /// Stadium::collisions (spec §6.2); calls back into the referee's ball_touched.
  virtual void collisions() = 0;
  /// Records `(referee TEXT)` at the current time.
  virtual void announce(std::string text) = 0;
  /// recoverAll for one player (spec §5).
  virtual void recover(Player& p) = 0;
  /// Sets a player's type (setPlayerType; the referee does the rest of the substitution).
  virtual void set_player_type(int slot, int type) = 0;
  /// True when a team's types were fixed by its configuration: the first kick-off's
  /// automatic assignment leaves that team alone.
  virtual bool types_fixed(Side side) const = 0;
};

}  // namespace sim::referee
