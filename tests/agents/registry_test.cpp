#include "agents/registry.hpp"

#include <gtest/gtest.h>

namespace {

TEST(Registry, MakesTheChaserTeam) {
  const auto team = agents::make_team("chaser");
  ASSERT_NE(team, nullptr);
  EXPECT_EQ(team->name(), "chaser");
}

TEST(Registry, ListsTheKnownTeams) {
  const auto names = agents::team_names();
  ASSERT_FALSE(names.empty());
  EXPECT_NE(std::find(names.begin(), names.end(), "chaser"), names.end());
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
}

TEST(Registry, UnknownTeamNamesItAndTheKnownOnes) {
  try {
    agents::make_team("helios");
    FAIL() << "no error";
  } catch (const agents::UnknownTeam& e) {
    EXPECT_EQ(std::string(e.what()), "unknown team 'helios' (known teams: chaser, maxq, rules)");
  }
}

TEST(Team, MakesElevenAgents) {
  const auto team = agents::make_team("chaser");
  const auto squad = team->make_squad(sim::Side::Right, 5);
  ASSERT_EQ(squad.size(), 11u);
  for (const auto& a : squad) EXPECT_NE(a, nullptr);
}

}  // namespace
