#include "agents/agent_input.hpp"

#include "sim/connection.hpp"
#include "sim/fullstate.hpp"

namespace agents {

AgentInput make_agent_input(const sim::Simulator& sim, const sim::Perception* perception, int slot) {
  // The facts the server told this client ((init ...), (change_player_type ...)), its
  // parameter and type messages, and what it received after the last step: nothing else.
  const sim::Connection connection = sim::connection_of(sim, slot);
  AgentInput input;
  input.params = &sim.params();
  input.types = &sim.types();
  input.side = connection.side;
  input.unum = connection.unum;
  input.goalie = connection.goalie;
  input.team_types = connection.team_types;
  if (perception != nullptr) {
    const sim::Percept& percept = perception->percept(slot);
    input.percept = &percept;
    if (sim::fullstate_on(sim.sp(), input.side) && percept.fullstate) input.fullstate = &*percept.fullstate;
  }
  return input;
}

}  // namespace agents
