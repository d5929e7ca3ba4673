#include "agents/chaser/chaser_team.hpp"

#include "agents/chaser/chaser_agent.hpp"

namespace agents::chaser {

std::unique_ptr<Agent> ChaserTeam::make_agent(const AgentSetup& setup) const {
  return std::make_unique<ChaserAgent>(setup);
}

}  // namespace agents::chaser
