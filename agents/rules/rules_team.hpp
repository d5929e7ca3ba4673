// The rule-based team: eleven RulesAgents under the name "rules".
#pragma once
#include "agents/team.hpp"

namespace agents::rules {

class RulesTeam final : public Team {
 public:
  std::string name() const override { return "rules"; }
  std::unique_ptr<Agent> make_agent(const AgentSetup& setup) const override;
};

}  // namespace agents::rules
