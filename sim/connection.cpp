#include "sim/connection.hpp"

namespace sim {

Connection connection_of(const Simulator& sim, int slot) {
  const World& world = sim.world();
  Connection c;
  c.side = slot < kTeamSize ? Side::Left : Side::Right;
  c.unum = slot % kTeamSize + 1;
  c.goalie = world.at(slot).goalie;
  const int first_mate = c.side == Side::Right ? kTeamSize : 0;
  for (int u = 0; u < kTeamSize; ++u) c.team_types[static_cast<std::size_t>(u)] = world.at(first_mate + u).type;
  return c;
}

}  // namespace sim
