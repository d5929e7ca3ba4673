// What a match hands one agent each cycle: the connection facts and the percept
// the player received after the last step, and the fullstate message only where the server
// sends it (server::fullstate_l / fullstate_r). Nothing here points into the true world.
#pragma once
#include "agents/team.hpp"
#include "sim/perceive.hpp"
#include "sim/simulator.hpp"

namespace agents {

/// The input of player `slot`. `perception` holds the percepts of the last step, or is
/// nullptr before the first step (only the connection messages have arrived then).
AgentInput make_agent_input(const sim::Simulator& sim, const sim::Perception* perception, int slot);

}  // namespace agents
