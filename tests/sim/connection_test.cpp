// The connection facts the server gives a player: side, unum, goalie, its own team's types.
#include "sim/connection.hpp"

#include <gtest/gtest.h>

namespace sim {
namespace {

TEST(Connection, OwnTeamsTypesOnly) {
  Params params;
  params.player.allow_mult_default_type = true;
  Simulator s(params, 3);
  for (Side side : {Side::Left, Side::Right})
    for (int unum = 1; unum <= kTeamSize; ++unum) s.connect(side, unum, unum == 1);
  s.fix_team_types(Side::Left, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  s.fix_team_types(Side::Right, {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 11});
  const Connection left = connection_of(s, 4);
  EXPECT_EQ(left.side, Side::Left);
  EXPECT_EQ(left.unum, 5);
  EXPECT_FALSE(left.goalie);
  EXPECT_EQ(left.team_types, (std::array<int, kTeamSize>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
  const Connection keeper = connection_of(s, slot_of(Side::Right, 1));
  EXPECT_EQ(keeper.side, Side::Right);
  EXPECT_EQ(keeper.unum, 1);
  EXPECT_TRUE(keeper.goalie);
  EXPECT_EQ(keeper.team_types, (std::array<int, kTeamSize>{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 11}));
}

}  // namespace
}  // namespace sim
