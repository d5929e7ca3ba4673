// The rule-based player (team `rules`). With the ball: "if it should shoot then shoot, else if
// it should pass then pass, else dribble (or hold, or clear when pressed)". Without it: intercept
// when first of the team to the ball by the interception table, else block the carrier, mark,
// or go to its strategic position. The goalie guards, catches what it may and kicks out; every
// set play of the referee has its taker (chosen by the table) and positions (agents/team_play).
// It tells the team what it sees (agents/world_model/say_policy) and hears what they tell.
// It decides from its own belief (agents/world_model), through the shared skills
// (agents/skills), so that a planning team on the same belief and skills differs only in how it
// chooses.
#pragma once
#include <optional>

#include "agents/skills/kick_area.hpp"

#include "agents/rules/context.hpp"
#include "agents/team.hpp"
#include "agents/world_model/world_model.hpp"

namespace agents::rules {

class RulesAgent final : public Agent {
 public:
  explicit RulesAgent(const AgentSetup& setup) : setup_(setup), wm_(setup.side, setup.unum) {}
  void act(const AgentInput& input, sim::Commands& out) override;
  std::unique_ptr<Agent> clone() const override { return std::make_unique<RulesAgent>(*this); }
  const world_model::WorldModel* belief() const override { return &wm_; }

  const Memory& memory() const { return memory_; }
  const world_model::WorldModel& world_model() const { return wm_; }

 private:
  void remember(const OwnFrame& f);
  std::optional<sim::Command> decide(const Context& c) const;

  AgentSetup setup_;
  world_model::WorldModel wm_;
  Memory memory_;
  std::optional<skills::KickArea> area_;  ///< this player's kick grid (its type's), made at the first cycle
  sim::Commands sent_;
};

/// The body command of one decision (exposed for tests): what `RulesAgent` sends as its body
/// command for `c`.
std::optional<sim::Command> rules_decision(const Context& c);

}  // namespace agents::rules
