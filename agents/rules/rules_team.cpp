#include "agents/rules/rules_team.hpp"

#include "agents/rules/rules_agent.hpp"

namespace agents::rules {

std::unique_ptr<Agent> RulesTeam::make_agent(const AgentSetup& setup) const { return std::make_unique<RulesAgent>(setup); }

}  // namespace agents::rules
