#include "agents/chaser/formation.hpp"

#include <gtest/gtest.h>

namespace {

using agents::chaser::formation_position;
using agents::chaser::kick_off_position;

TEST(Formation, KickOffPositionsAreInTheOwnHalfAndOutOfTheCircle) {
  for (int unum = 1; unum <= 11; ++unum) {
    const sim::Vec2 p = kick_off_position(unum);
    // A move to x >= -player_size draws the server's warning (spec §4.8).
    EXPECT_LT(p.x, -0.3) << unum;
    if (unum != 10) {
      EXPECT_GT(p.r(), 9.15 + 0.3) << unum;  // only the kick-off taker stands in it
    }
  }
  EXPECT_LT(kick_off_position(10).r(), 1.0);
}

TEST(Formation, FollowsTheBallAndStaysOnside) {
  // Home (-7, 8) shifted by 0.55·ball.x and 0.3·ball.y.
  const sim::Vec2 p = formation_position(8, {20.0, 10.0}, 52.5);
  EXPECT_DOUBLE_EQ(p.x, -7.0 + 11.0);
  EXPECT_DOUBLE_EQ(p.y, 8.0 + 3.0);
  // A forward is held half a metre behind the offside line.
  EXPECT_DOUBLE_EQ(formation_position(11, {20.0, 0.0}, 15.0).x, 14.5);
  // Kept on the pitch.
  EXPECT_DOUBLE_EQ(formation_position(2, {-52.0, -34.0}, 0.0).x, -47.0);
  EXPECT_DOUBLE_EQ(formation_position(9, {0.0, 40.0}, 52.5).y, 32.0);
}

}  // namespace
