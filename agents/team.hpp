// The interface through which every team plays: a per-player Agent that turns what
// the player knows into commands, and a Team that makes its 11 agents.
//
// An agent knows what a real rcss client knows: what the connection told it (side, unum,
// goalie, the server and player parameters, the player types, its team's type ids) and the
// messages it received this cycle (a sim::Percept). It never sees the true world; only when
// the server's fullstate is on for its side (server::fullstate_l / fullstate_r) does it get
// the fullstate message, as an rcss client would.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "agents/decision_times.hpp"
#include "agents/plan_view.hpp"
#include "sim/command.hpp"
#include "sim/params.hpp"
#include "sim/percept.hpp"
#include "sim/player_type.hpp"
#include "sim/world.hpp"

namespace agents {

namespace world_model {
class WorldModel;
}

/// What one agent knows when it decides, once per cycle.
struct AgentInput {
  /// What this player received after the last step (referee hears, sense_body, hears, see);
  /// nullptr before the first step, when only the connection messages have arrived.
  const sim::Percept* percept = nullptr;
  /// The fullstate message (global frame), only when the server's fullstate is on for this
  /// side; nullptr otherwise. It points into *percept.
  const sim::FullState* fullstate = nullptr;
  const sim::Params* params = nullptr;                  ///< server and player parameters (server_param, player_param)
  const std::vector<sim::PlayerType>* types = nullptr;  ///< player types, indexed by type id (player_type messages)
  sim::Side side = sim::Side::Left;                     ///< own side (init)
  int unum = 1;                                         ///< own uniform number, 1..11 (init)
  bool goalie = false;                                  ///< connected as the goalie
  /// Type ids of the own team, index unum-1 (change_player_type UNUM TYPE, sent to teammates;
  /// the opponents' types are not told).
  std::array<int, sim::kTeamSize> team_types{};

  const sim::ServerParams& sp() const { return params->server; }
  int own_type() const { return team_types[static_cast<std::size_t>(unum - 1)]; }
  const sim::PlayerType& type(int id) const { return (*types)[static_cast<std::size_t>(id)]; }
  /// The type of teammate `unum` (the own team's types are known from connection).
  const sim::PlayerType& teammate_type(int mate) const { return type(team_types[static_cast<std::size_t>(mate - 1)]); }
};

/// One player's decision maker. Agents only produce commands; they never change the world.
class Agent {
 public:
  virtual ~Agent() = default;
  /// Appends this cycle's commands (at most one body command, as rcss accepts) to `out`.
  virtual void act(const AgentInput& input, sim::Commands& out) = 0;
  /// A copy of this agent, belief and memory included (branching a match copies its agents).
  virtual std::unique_ptr<Agent> clone() const = 0;
  /// The agent's belief about the match (agents/world_model), read-only, for tools that
  /// measure it against the true world; nullptr for an agent that keeps none.
  virtual const world_model::WorldModel* belief() const { return nullptr; }
  /// The CPU times of the agent's planned decisions (nullptr for an agent that plans none).
  virtual const DecisionTimes* decision_times() const { return nullptr; }
  /// What the agent's last planned decision valued (nullptr: it plans none, or has not yet).
  virtual const PlanView* plan_view() const { return nullptr; }
};

/// How one agent is made.
struct AgentSetup {
  sim::Side side = sim::Side::Left;
  int unum = 1;             ///< unum 1 is the goalie
  std::uint64_t seed = 0;   ///< match seed; an agent that samples seeds sim::StreamId::AgentBase + slot from it
};

/// A team: a name and a factory of agents.
class Team {
 public:
  virtual ~Team() = default;
  /// The team name written to logs (rcss rules: at most 15 of [+-_a-zA-Z0-9]).
  virtual std::string name() const = 0;
  /// Makes the agent of one player.
  virtual std::unique_ptr<Agent> make_agent(const AgentSetup& setup) const = 0;

  /// Makes all 11 agents of one side, index unum-1 (index 0 is the goalie).
  std::vector<std::unique_ptr<Agent>> make_squad(sim::Side side, std::uint64_t seed) const {
    std::vector<std::unique_ptr<Agent>> squad;
    for (int unum = 1; unum <= sim::kTeamSize; ++unum) squad.push_back(make_agent({side, unum, seed}));
    return squad;
  }
};

}  // namespace agents
