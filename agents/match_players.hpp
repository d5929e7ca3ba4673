// The 22 agents of a match as the sim::CycleDriver that decides their commands: each agent
// acts on the input its player received (agents/agent_input.hpp), nothing more.
#pragma once
#include <memory>
#include <vector>

#include "agents/team.hpp"
#include "sim/match.hpp"

namespace agents {

class MatchPlayers : public sim::CycleDriver {
 public:
  /// The agents by slot: index 0..10 the left team's unums 1..11, 11..21 the right team's.
  explicit MatchPlayers(std::vector<std::unique_ptr<Agent>> by_slot);
  /// Makes both squads: `left` and `right` seeded from the match seed.
  MatchPlayers(const Team& left, const Team& right, std::uint64_t seed);
  /// A copy clones every agent, belief and memory included.
  MatchPlayers(const MatchPlayers& other);
  MatchPlayers& operator=(const MatchPlayers& other);
  MatchPlayers(MatchPlayers&&) = default;
  MatchPlayers& operator=(MatchPlayers&&) = default;

  void decide(const sim::Match& match, int slot, sim::Commands& out) override;

  Agent& agent(int slot) { return *by_slot_[static_cast<std::size_t>(slot)]; }
  const Agent& agent(int slot) const { return *by_slot_[static_cast<std::size_t>(slot)]; }

 private:
  std::vector<std::unique_ptr<Agent>> by_slot_;
};

}  // namespace agents
