#include "agents/maxq/maxq_team.hpp"

#include "agents/maxq/maxq_play.hpp"

namespace agents::maxq {

std::unique_ptr<Agent> MaxqTeam::make_agent(const AgentSetup& setup) const {
  return std::make_unique<rules::RulesAgent>(setup, std::make_unique<MaxqChooser>(options_));
}

}  // namespace agents::maxq
