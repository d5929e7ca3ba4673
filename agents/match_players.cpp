#include "agents/match_players.hpp"

#include <stdexcept>

#include "agents/agent_input.hpp"

namespace agents {

MatchPlayers::MatchPlayers(std::vector<std::unique_ptr<Agent>> by_slot) : by_slot_(std::move(by_slot)) {
  if (by_slot_.size() != static_cast<std::size_t>(sim::kNumPlayers))
    throw std::invalid_argument("MatchPlayers: 22 agents expected");
}

MatchPlayers::MatchPlayers(const Team& left, const Team& right, std::uint64_t seed) {
  for (auto& a : left.make_squad(sim::Side::Left, seed)) by_slot_.push_back(std::move(a));
  for (auto& a : right.make_squad(sim::Side::Right, seed)) by_slot_.push_back(std::move(a));
}

MatchPlayers::MatchPlayers(const MatchPlayers& other) {
  for (const auto& a : other.by_slot_) by_slot_.push_back(a->clone());
}

MatchPlayers& MatchPlayers::operator=(const MatchPlayers& other) {
  if (this != &other) *this = MatchPlayers(other);
  return *this;
}

void MatchPlayers::decide(const sim::Match& match, int slot, sim::Commands& out) {
  by_slot_[static_cast<std::size_t>(slot)]->act(make_agent_input(match.sim(), match.percepts(), slot), out);
}

}  // namespace agents
