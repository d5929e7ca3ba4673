// The chaser playing from its percepts only (no fullstate): kick-offs, set plays, shots and
// catches still happen, on both sides, through the same runner-fed inputs.
#include <gtest/gtest.h>

#include <cmath>

#include "chaser_fixture.hpp"

namespace {

using namespace chaser_test;

class ChaserPerceptTest : public ChaserFixture {
 protected:
  void SetUp() override { params = quiet_params(false); }
  void park_others(Side side, int keep) {
    for (int unum = 1; unum <= sim::kTeamSize; ++unum)
      if (unum != keep) place(slot(side, unum), {-40.0 + 3.0 * unum, side == Side::Left ? 36.0 : -36.0});
  }
  // Cycles until the mode is no longer `mode` (at most `limit`).
  int run_while(PlayMode mode, int limit) {
    int cycles = 0;
    while (w().mode == mode && cycles < limit) {
      cycle();
      ++cycles;
    }
    return cycles;
  }
};

TEST_F(ChaserPerceptTest, NoAgentIsGivenTheFullstate) {
  make(PlayMode::PlayOn);
  for (int s = 0; s < sim::kNumPlayers; ++s) {
    EXPECT_EQ(input(s).fullstate, nullptr);
    EXPECT_FALSE(input(s).percept->fullstate.has_value());
  }
}

TEST_F(ChaserPerceptTest, KickOffsAreTakenOnBothSides) {
  // After a goal the players walk back (move), the referee calls the other side's kick-off.
  for (Side scorer : {Side::Left, Side::Right}) {
    make(PlayMode::PlayOn);
    for (int c = 0; c < 3; ++c) cycle();
    // A ball rolling into the goal the scorer attacks.
    const double sign = scorer == Side::Left ? 1.0 : -1.0;
    place(slot(sim::opposite(scorer), 1), Vec2{45.0, 30.0} * sign);  // the goalie out of the way
    ball(Vec2{51.0, 0.0} * sign, Vec2{2.0, 0.0} * sign);
    run_while(PlayMode::PlayOn, 5);
    ASSERT_EQ(w().mode, sim::sided(PlayMode::AfterGoal_Left, scorer));
    run_while(sim::sided(PlayMode::AfterGoal_Left, scorer), 60);
    const Side kicker = sim::opposite(scorer);
    ASSERT_EQ(w().mode, sim::sided(PlayMode::KickOff_Left, kicker));
    const int cycles = run_while(w().mode, 50);
    EXPECT_EQ(w().mode, PlayMode::PlayOn) << sim::side_char(kicker);
    EXPECT_LE(cycles, 3) << sim::side_char(kicker);
    // Taken by the centre forward, who stands at the ball.
    EXPECT_TRUE(pl(slot(kicker, 10)).state & sim::KICK) << sim::side_char(kicker);
  }
}

TEST_F(ChaserPerceptTest, SetPlaysAreTakenWithoutFaults) {
  const PlayMode modes[] = {PlayMode::KickIn_Left,    PlayMode::KickIn_Right,    PlayMode::CornerKick_Left,
                            PlayMode::CornerKick_Right, PlayMode::GoalKick_Left, PlayMode::GoalKick_Right,
                            PlayMode::FreeKick_Left,  PlayMode::FreeKick_Right};
  const Vec2 spots[] = {{10.0, -34.0}, {-20.0, 34.0}, {51.5, 33.0}, {-51.5, -33.0},
                        {-47.0, 9.16}, {47.0, -9.16}, {-20.0, 5.0}, {25.0, -12.0}};
  for (int i = 0; i < 8; ++i) {
    make(PlayMode::PlayOn);
    for (int c = 0; c < 3; ++c) cycle();
    ball(spots[i]);
    sim->trainer_change_mode(modes[i]);
    const int cycles = run_while(modes[i], 200);
    EXPECT_EQ(w().mode, PlayMode::PlayOn) << sim::playmode_name(modes[i]);
    EXPECT_LT(cycles, params.server.drop_ball_time) << sim::playmode_name(modes[i]);
    for (int k = 0; k < 40; ++k) {
      cycle();
      EXPECT_NE(w().mode, PlayMode::Free_Kick_Fault_Left) << sim::playmode_name(modes[i]);
      EXPECT_NE(w().mode, PlayMode::Free_Kick_Fault_Right) << sim::playmode_name(modes[i]);
    }
  }
}

TEST_F(ChaserPerceptTest, ABallNearTheGoalIsScoredOnBothSides) {
  for (Side side : {Side::Left, Side::Right}) {
    make(PlayMode::PlayOn);
    const double sign = side == Side::Left ? 1.0 : -1.0;
    park_others(side, 10);
    park_others(sim::opposite(side), 0);  // the goalie too: an empty goal
    place(slot(side, 10), Vec2{36.0, 5.0} * sign, side == Side::Left ? 0.0 : 180.0);
    ball(Vec2{38.0, 5.0} * sign);
    const int cycles = run_while(PlayMode::PlayOn, 60);
    EXPECT_EQ(w().mode, sim::sided(PlayMode::AfterGoal_Left, side)) << sim::side_char(side) << " after " << cycles;
  }
}

TEST_F(ChaserPerceptTest, TheGoalieCatchesAShotOnBothSides) {
  for (Side side : {Side::Left, Side::Right}) {
    make(PlayMode::PlayOn);
    const double sign = side == Side::Left ? 1.0 : -1.0;
    park_others(side, 1);
    park_others(sim::opposite(side), 0);
    const int goalie = slot(side, 1);
    place(goalie, Vec2{-48.0, 0.0} * sign, side == Side::Left ? 0.0 : 180.0);
    for (int c = 0; c < 3; ++c) cycle();  // the goalie places itself and finds the ball
    ball(Vec2{-38.0, 2.0} * sign, Vec2{-1.6, -0.15} * sign);
    const int cycles = run_while(PlayMode::PlayOn, 40);
    EXPECT_EQ(w().mode, sim::sided(PlayMode::FreeKick_Left, side)) << sim::side_char(side) << " after " << cycles;
    EXPECT_EQ(w().ball_holder, goalie) << sim::side_char(side);
  }
}

}  // namespace
