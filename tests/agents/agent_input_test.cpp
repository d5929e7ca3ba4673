// What an agent is given each cycle (agents/agent_input.hpp): the connection facts, its
// percepts, and fullstate only where the server sends it.
#include "agents/agent_input.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "sim/perceive.hpp"

namespace {

// A stadium as run_match sets it up: 2×11 connected, unum 1 the goalie, the left team's types fixed.
std::unique_ptr<sim::Simulator> connected_stadium(const sim::Params& params) {
  auto sim = std::make_unique<sim::Simulator>(params, 5);
  for (sim::Side side : {sim::Side::Left, sim::Side::Right})
    for (int unum = 1; unum <= sim::kTeamSize; ++unum) sim->connect(side, unum, unum == 1);
  sim->fix_team_types(sim::Side::Left, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  return sim;
}

TEST(AgentInput, PerceptsOnlyAndNoFullstateUnlessTheServerSendsIt) {
  const sim::Params params;
  auto sim = connected_stadium(params);
  // Before the first step only the connection messages have arrived.
  const agents::AgentInput first = agents::make_agent_input(*sim, nullptr, 3);
  EXPECT_EQ(first.percept, nullptr);
  EXPECT_EQ(first.fullstate, nullptr);
  EXPECT_EQ(first.side, sim::Side::Left);
  EXPECT_EQ(first.unum, 4);
  EXPECT_FALSE(first.goalie);
  sim::Perception perception(5);
  sim->step();
  perception.sense(*sim);
  for (int slot = 0; slot < sim::kNumPlayers; ++slot) {
    const agents::AgentInput in = agents::make_agent_input(*sim, &perception, slot);
    EXPECT_EQ(in.percept, &perception.percept(slot));
    EXPECT_EQ(in.fullstate, nullptr) << slot;
    EXPECT_EQ(in.goalie, slot % sim::kTeamSize == 0);
    EXPECT_EQ(in.side, slot < sim::kTeamSize ? sim::Side::Left : sim::Side::Right);
    // Its own team's types (change_player_type), not the other team's.
    const int first_mate = slot < sim::kTeamSize ? 0 : sim::kTeamSize;
    for (int u = 0; u < sim::kTeamSize; ++u)
      EXPECT_EQ(in.team_types[static_cast<std::size_t>(u)], sim->world().at(first_mate + u).type);
    EXPECT_EQ(in.own_type(), sim->world().at(slot).type);
  }
  EXPECT_EQ(agents::make_agent_input(*sim, &perception, 7).own_type(), 7);
}

TEST(AgentInput, FullstateOnlyForTheSideThatHasItOn) {
  sim::Params params;
  params.server.fullstate_l = true;
  auto sim = connected_stadium(params);
  sim::Perception perception(5);
  sim->step();
  perception.sense(*sim);
  for (int slot = 0; slot < sim::kNumPlayers; ++slot) {
    const agents::AgentInput in = agents::make_agent_input(*sim, &perception, slot);
    if (slot < sim::kTeamSize) {
      ASSERT_NE(in.fullstate, nullptr) << slot;
      EXPECT_EQ(in.fullstate, &*perception.percept(slot).fullstate);
    } else {
      EXPECT_EQ(in.fullstate, nullptr) << slot;
    }
  }
}
}  // namespace
