// What the server has told a player about itself at connection and since: its side and
// uniform number and whether it is the goalie ((init SIDE UNUM MODE)), and its own team's
// player types ((change_player_type UNUM TYPE), sent to teammates only, spec §8.10). This is
// the server's side of the connection: agents get these facts from here, never from the World.
#pragma once
#include <array>

#include "sim/simulator.hpp"

namespace sim {

struct Connection {
  Side side = Side::Left;
  int unum = 1;                          ///< 1..11
  bool goalie = false;
  std::array<int, kTeamSize> team_types{};  ///< the own team's type ids, index unum-1
};

/// The connection facts of player `slot` (0..21).
Connection connection_of(const Simulator& sim, int slot);

}  // namespace sim
