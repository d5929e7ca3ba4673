#include "agents/agent_input.hpp"

#include "sim/fullstate.hpp"

namespace agents {

AgentInput make_agent_input(const sim::Simulator& sim, const sim::Perception* perception, int slot) {
  const sim::World& world = sim.world();
  AgentInput input;
  input.params = &sim.params();
  input.types = &sim.types();
  input.side = slot < sim::kTeamSize ? sim::Side::Left : sim::Side::Right;
  input.unum = slot % sim::kTeamSize + 1;
  // (init SIDE UNUM MODE) after connecting as the goalie or not.
  input.goalie = world.at(slot).goalie;
  // change_player_type tells a player its teammates' types (spec §8.10), not the opponents'.
  const int first_mate = input.side == sim::Side::Right ? sim::kTeamSize : 0;
  for (int u = 0; u < sim::kTeamSize; ++u)
    input.team_types[static_cast<std::size_t>(u)] = world.at(first_mate + u).type;
  if (perception != nullptr) {
    const sim::Percept& percept = perception->percept(slot);
    input.percept = &percept;
    if (sim::fullstate_on(sim.sp(), input.side) && percept.fullstate) input.fullstate = &*percept.fullstate;
  }
  return input;
}

}  // namespace agents
