// The interface through which every team plays: a per-player Agent that turns what
// the player knows into commands, and a Team that makes its 11 agents.
//
// For now an agent is given the full world state (like rcss fullstate). A later issue
// replaces AgentInput::fullstate with a Percept; agents read the world only through
// AgentInput, so that change stays inside this struct and the agents' own code.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/command.hpp"
#include "sim/params.hpp"
#include "sim/player_type.hpp"
#include "sim/world.hpp"

namespace agents {

/// What one agent knows when it decides, once per cycle.
struct AgentInput {
  const sim::World* fullstate = nullptr;                ///< the true world, global frame (read only)
  const sim::Params* params = nullptr;                  ///< server and player parameters
  const std::vector<sim::PlayerType>* types = nullptr;  ///< player types, indexed by type id
  sim::Side side = sim::Side::Left;                     ///< own side
  int unum = 1;                                         ///< own uniform number, 1..11

  const sim::World& world() const { return *fullstate; }
  const sim::ServerParams& sp() const { return params->server; }
  const sim::Player& self() const { return fullstate->player(side, unum); }
  const sim::PlayerType& type_of(const sim::Player& p) const {
    return (*types)[static_cast<std::size_t>(p.type)];
  }
};

/// One player's decision maker. Agents only produce commands; they never change the world.
class Agent {
 public:
  virtual ~Agent() = default;
  /// Appends this cycle's commands (at most one body command, as rcss accepts) to `out`.
  virtual void act(const AgentInput& input, sim::Commands& out) = 0;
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
