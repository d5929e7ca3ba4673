// The chaser team: eleven ChaserAgents under the name "chaser".
#pragma once
#include "agents/team.hpp"

namespace agents::chaser {

class ChaserTeam final : public Team {
 public:
  std::string name() const override { return "chaser"; }
  std::unique_ptr<Agent> make_agent(const AgentSetup& setup) const override;
};

}  // namespace agents::chaser
