// The chaser player: the teammate nearest the ball intercepts it and kicks toward the
// opponent goal, the others keep a 4-4-2 formation, the goalie guards and catches, and
// set plays are taken by the player nearest the ball. A stand-in team that plays a
// sensible full match through the Agent interface. It decides from its own world model
// (agents/world_model), built from its percepts only, and keeps its head on the ball.
#pragma once
#include <optional>

#include "agents/chaser/views.hpp"
#include "agents/team.hpp"
#include "agents/world_model/world_model.hpp"

namespace agents::chaser {

/// What a chaser remembers between cycles. Every field is deduced from the player's own
/// beliefs the same way by every teammate, so the team mostly agrees without communicating.
struct ChaserMemory {
  sim::PlayMode mode = sim::PlayMode::Count;  ///< mode believed last cycle
  int mode_age = 0;                           ///< cycles in the current mode (0 on entry)
  int last_taker = 0;                         ///< taker of our set play believed last cycle
  bool took_set_play = false;                 ///< this player kicked the ball in the current set play of ours
  int locked_taker = 0;                       ///< set-play taker kept off the ball (free-kick fault rule)
  int lock_age = 0;
  sim::Side last_touch = sim::Side::Neutral;  ///< side that last played the ball (our goalie aside); Neutral: unsure
  double penalty_goal_x = 0.0;                ///< global x of the goal the shoot-out uses (0: unknown)
  int penalty_kicks = 0;                      ///< our shoot-out kicks so far (setups entered)
};

class ChaserAgent final : public Agent {
 public:
  explicit ChaserAgent(const AgentSetup& setup) : setup_(setup), wm_(setup.side, setup.unum) {}
  void act(const AgentInput& input, sim::Commands& out) override;
  std::unique_ptr<Agent> clone() const override { return std::make_unique<ChaserAgent>(*this); }
  const world_model::WorldModel* belief() const override { return &wm_; }

  const ChaserMemory& memory() const { return memory_; }
  const world_model::WorldModel& world_model() const { return wm_; }

 private:
  void remember(const OwnFrame& f);
  std::optional<sim::Command> decide(const OwnFrame& f) const;
  std::optional<sim::Command> position_for_kick_off(const OwnFrame& f) const;
  std::optional<sim::Command> play_on(const OwnFrame& f) const;
  std::optional<sim::Command> goalie_play_on(const OwnFrame& f) const;
  std::optional<sim::Command> our_set_play(const OwnFrame& f) const;
  std::optional<sim::Command> keep_formation(const OwnFrame& f, bool clear_of_ball) const;
  std::optional<sim::Command> approach_ball(const OwnFrame& f) const;
  std::optional<sim::Command> our_penalty(const OwnFrame& f) const;
  std::optional<sim::Command> their_penalty(const OwnFrame& f) const;
  sim::Vec2 penalty_goal(const OwnFrame& f) const;
  int penalty_taker() const;

  AgentSetup setup_;
  world_model::WorldModel wm_;
  ChaserMemory memory_;
  sim::Commands sent_;  ///< this cycle's own commands (a reused buffer)
};

}  // namespace agents::chaser
