// The MAXQ-OP team: eleven RulesAgents whose field players choose in play with the planner
// (maxq_play.hpp), under the name "maxq" and the options of its team name.
#pragma once
#include "agents/maxq/maxq_options.hpp"
#include "agents/team.hpp"

namespace agents::maxq {

class MaxqTeam final : public Team {
 public:
  explicit MaxqTeam(const MaxqOptions& options = {}) : options_(options) {}
  std::string name() const override { return "maxq"; }
  std::unique_ptr<Agent> make_agent(const AgentSetup& setup) const override;
  const MaxqOptions& options() const { return options_; }

 private:
  MaxqOptions options_;
};

}  // namespace agents::maxq
