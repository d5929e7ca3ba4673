// The `maxq` player's choice in play: the soccer hierarchy (soccer_domain.hpp) searched from
// the state its belief gives, by best-first MAXQ-OP or plain MAXQ-OP, and the chosen
// behaviour turned into this cycle's body command by the shared skills (through the rules
// team's Context, so that both teams act alike and differ in how they choose).
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "agents/maxq/maxq_options.hpp"
#include "agents/maxq/soccer_domain.hpp"
#include "agents/rules/rules_agent.hpp"
#include "planner/best_first.hpp"
#include "planner/maxq_op.hpp"

namespace agents::maxq {

/// The planner's input built from one player's view: the decision's constants and the root
/// state (exposed for tests).
struct PlannedSituation {
  DomainSetup setup;
  SoccerState root;
};
PlannedSituation plan_input(const rules::Context& c, int depth);

/// The root's choice and the values behind it (for the plan overlay and tests).
struct Plan {
  int behaviour = -1;  ///< the chosen behaviour id
  double value = 0.0;
  std::int64_t models = 0;  ///< macro models computed
  /// Best-first only: the options valued at the top of the Attack (or Defense) search, with
  /// their Q values, in the domain's order.
  std::vector<std::pair<int, double>> choices;
};

/// A behaviour's name for people ("pass 11", "shot", "dribble 30°", "hold", ...).
std::string behaviour_name(int b);

/// The planners of one player, kept from one decision to the next for their storage only
/// (every decision starts from empty caches, so a decision does not depend on the last).
class Planners {
 public:
  Planners() = default;
  Planners(const Planners&) {}  // a copy makes its own (they refer to their domain)
  Planners& operator=(const Planners&) = delete;
  /// Runs the planner of `options` on `situation`.
  Plan plan(const PlannedSituation& situation, const MaxqOptions& options);
  const SoccerDomain& domain() const { return domain_; }

 private:
  SoccerDomain domain_;
  std::unique_ptr<planner::SplitMix64Source> rng_;
  std::unique_ptr<planner::BestFirst<SoccerDomain>> best_first_;
  std::unique_ptr<planner::MaxqOp<SoccerDomain>> maxq_op_;
  MaxqOptions made_for_;
};


/// The body command that carries out behaviour `b` (its model `m` from the root state).
std::optional<sim::Command> carry_out(const rules::Context& c, int b, const Macro& m);

class MaxqChooser final : public rules::PlayOnChooser {
 public:
  explicit MaxqChooser(const MaxqOptions& options) : options_(options) {}
  MaxqChooser(const MaxqChooser& o) = default;
  std::optional<sim::Command> play_on(const rules::Context& c) override;
  std::unique_ptr<rules::PlayOnChooser> clone() const override { return std::make_unique<MaxqChooser>(*this); }
  const DecisionTimes* decision_times() const override { return &times_; }
  const PlanView* plan_view() const override { return view_.unum == 0 ? nullptr : &view_; }
  const Plan& last_plan() const { return last_; }

 private:
  std::optional<sim::Command> decide(const rules::Context& c);
  void record_view(const rules::Context& c, const PlannedSituation& ps);

  MaxqOptions options_;
  Planners planners_;
  DecisionTimes times_;
  Plan last_;
  PlanView view_;
};

}  // namespace agents::maxq
