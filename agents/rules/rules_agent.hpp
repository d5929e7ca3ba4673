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

/// What chooses a field player's body command in play_on in place of the rules (the `maxq`
/// team plans there; set plays, the goalie, vision and the say stay the rules' own).
class PlayOnChooser {
 public:
  virtual ~PlayOnChooser() = default;
  virtual std::optional<sim::Command> play_on(const Context& c) = 0;
  virtual std::unique_ptr<PlayOnChooser> clone() const = 0;
  /// Decision statistics for the reports (nullptr: none kept).
  virtual const DecisionTimes* decision_times() const { return nullptr; }
  virtual const PlanView* plan_view() const { return nullptr; }
};

class RulesAgent final : public Agent {
 public:
  explicit RulesAgent(const AgentSetup& setup, std::unique_ptr<PlayOnChooser> chooser = nullptr)
      : setup_(setup), wm_(setup.side, setup.unum), chooser_(std::move(chooser)) {}
  RulesAgent(const RulesAgent& o)
      : setup_(o.setup_), wm_(o.wm_), memory_(o.memory_), area_(o.area_), sent_(o.sent_),
        chooser_(o.chooser_ ? o.chooser_->clone() : nullptr) {}
  RulesAgent& operator=(const RulesAgent&) = delete;
  void act(const AgentInput& input, sim::Commands& out) override;
  std::unique_ptr<Agent> clone() const override { return std::make_unique<RulesAgent>(*this); }
  const world_model::WorldModel* belief() const override { return &wm_; }
  const DecisionTimes* decision_times() const override { return chooser_ ? chooser_->decision_times() : nullptr; }
  const PlanView* plan_view() const override { return chooser_ ? chooser_->plan_view() : nullptr; }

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
  std::unique_ptr<PlayOnChooser> chooser_;
};

/// The body command of one decision (exposed for tests): what `RulesAgent` sends as its body
/// command for `c`.
std::optional<sim::Command> rules_decision(const Context& c, PlayOnChooser* chooser = nullptr);

}  // namespace agents::rules
