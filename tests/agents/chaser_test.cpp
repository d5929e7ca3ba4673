// Seeded (noise-off) scenarios for the chaser's decisions, checked through the simulator.
// The agents get the fullstate message here, so the expected values are exact; the
// percept-only scenarios are in chaser_percept_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "agents/chaser/team_play.hpp"
#include "chaser_fixture.hpp"

namespace {

using namespace chaser_test;

class ChaserTest : public ChaserFixture {
 protected:
  // Moves every player of `side` except `keep` far from the centre of the action.
  void park_others(Side side, int keep) {
    for (int unum = 1; unum <= sim::kTeamSize; ++unum)
      if (unum != keep) place(slot(side, unum), {-40.0 + 3.0 * unum, side == Side::Left ? 36.0 : -36.0});
  }
};

TEST_F(ChaserTest, BeforeKickOffEveryoneMovesToItsOwnHalf) {
  make(PlayMode::BeforeKickOff);
  // Start from the connection parking row, as a real match does.
  for (int s = 0; s < sim::kNumPlayers; ++s) place(s, {s < 11 ? -3.0 * (s + 1) : 3.0 * (s - 10), -37.0});
  for (int s = 0; s < sim::kNumPlayers; ++s) {
    const sim::Commands c = act(s);
    const sim::Command* move = body_command(c);
    ASSERT_NE(move, nullptr) << s;
    ASSERT_EQ(move->type, sim::CommandType::Move) << s;
    const Vec2 target = agents::chaser::kick_off_position(s % 11 + 1);
    EXPECT_EQ(Vec2(move->a, move->b), target);
    sim->execute(s, c);
  }
  // The server mirrors the right team's moves into its half (x > 0).
  for (int s = 0; s < sim::kNumPlayers; ++s) {
    const double own_x = s < 11 ? pl(s).pos.x : -pl(s).pos.x;
    EXPECT_LT(own_x, 0.0) << s;
  }
}

TEST_F(ChaserTest, KickableBallNearTheGoalIsShotIntoIt) {
  for (Side side : {Side::Left, Side::Right}) {
    make(PlayMode::PlayOn);
    const double sign = side == Side::Left ? 1.0 : -1.0;
    const int shooter = slot(side, 10);
    park_others(side, 10);
    park_others(sim::opposite(side), 1);
    place(shooter, Vec2{38.0, 5.0} * sign, side == Side::Left ? 0.0 : 180.0);
    ball(Vec2{38.6, 5.0} * sign);
    const sim::Command c = act_body(shooter);
    ASSERT_EQ(c.type, sim::CommandType::Kick);
    sim->execute(shooter, c);
    sim->step();
    // Straight on to the goal line this side attacks, inside the posts.
    const Vec2 p = w().ball.pos, v = w().ball.vel;
    ASSERT_GT(v.x * sign, 0.0);
    const double y_at_line = p.y + v.y * (52.5 * sign - p.x) / v.x;
    EXPECT_LT(std::fabs(y_at_line), 7.01) << "side " << sim::side_char(side);
  }
}

TEST_F(ChaserTest, OnlyTheFastestTeammateChasesAFreeBall) {
  make(PlayMode::PlayOn);
  ball({12.0, 10.0});
  // Left 10 stands at (-0.5, 0), 16 m from (12, 10); left 11 at (-8, 6) is 20.4 m away.
  const int chaser = slot(Side::Left, 10);
  EXPECT_EQ(agents::chaser::team_chaser(frame(0), 0), 10);
  const sim::Command c = act_body(chaser);
  // Facing +x with the ball 38.7 degrees off: the chaser turns toward it, then runs.
  EXPECT_EQ(c.type, sim::CommandType::Turn);
  EXPECT_NEAR(c.a, sim::rad2deg(std::atan2(10.0, 12.5)), 1e-9);
  sim->execute(chaser, c);
  sim->step();
  changed();
  const Vec2 to_ball = w().ball.pos - pl(chaser).pos;
  EXPECT_NEAR(pl(chaser).body, to_ball.th(), 1e-12);
  EXPECT_EQ(act_body(chaser).type, sim::CommandType::Dash);
}

TEST_F(ChaserTest, GoalieCatchesABallTheOpponentsPlayedInItsArea) {
  for (Side side : {Side::Left, Side::Right}) {
    make(PlayMode::PlayOn);
    const double sign = side == Side::Left ? 1.0 : -1.0;
    const int goalie = slot(side, 1);
    place(goalie, Vec2{-48.0, 0.0} * sign, side == Side::Left ? 0.0 : 180.0);
    ball(Vec2{-47.2, 0.3} * sign, Vec2{-0.5, 0.0} * sign);
    const sim::Command c = act_body(goalie);
    ASSERT_EQ(c.type, sim::CommandType::Catch);
    EXPECT_NEAR(c.a, sim::rad2deg(std::atan2(0.3, 0.8)), 1e-9);
    sim->execute(goalie, c);
    // The referee gives the goalie's side a free kick with the ball in its hands.
    EXPECT_EQ(w().mode, sim::sided(PlayMode::FreeKick_Left, side));
    EXPECT_EQ(w().ball_holder, goalie);
  }
}

TEST_F(ChaserTest, GoalieDoesNotCatchOutsideItsArea) {
  make(PlayMode::PlayOn);
  const int goalie = slot(Side::Left, 1);
  place(goalie, {-34.0, 0.0}, 0.0);
  ball({-33.2, 0.0});
  EXPECT_EQ(act_body(goalie).type, sim::CommandType::Kick);  // cleared instead of a catch fault
}

TEST_F(ChaserTest, GoalieDoesNotCatchATeammatesPass) {
  make(PlayMode::PlayOn);
  const int goalie = slot(Side::Left, 1);
  const int back = slot(Side::Left, 3);
  place(goalie, {-48.0, 0.0}, 0.0);
  place(back, {-45.0, 3.0}, 180.0);
  ball({-45.5, 3.0});
  act(goalie);  // the goalie sees its teammate on the ball
  place(back, {-40.0, 10.0}, 180.0);
  ball({-47.2, 0.3}, {-0.5, 0.0});
  const sim::Command c = act_body(goalie);
  EXPECT_NE(c.type, sim::CommandType::Catch);  // a catch would be a back pass
  EXPECT_EQ(c.type, sim::CommandType::Kick);
}

TEST_F(ChaserTest, SetPlaysAreTakenBeforeTheDropBallTimer) {
  const PlayMode modes[] = {PlayMode::KickIn_Left,    PlayMode::KickIn_Right,    PlayMode::CornerKick_Left,
                            PlayMode::CornerKick_Right, PlayMode::GoalKick_Left, PlayMode::GoalKick_Right,
                            PlayMode::FreeKick_Left,  PlayMode::FreeKick_Right};
  const Vec2 spots[] = {{10.0, -34.0}, {-20.0, 34.0}, {52.5, 34.0}, {-52.5, -34.0},
                        {-47.0, 9.16}, {47.0, -9.16}, {-20.0, 5.0}, {25.0, -12.0}};
  for (int i = 0; i < 8; ++i) {
    make(PlayMode::PlayOn);
    ball(spots[i]);
    sim->trainer_change_mode(modes[i]);
    int cycles = 0;
    while (w().mode == modes[i] && cycles < 200) {
      cycle();
      ++cycles;
    }
    EXPECT_EQ(w().mode, PlayMode::PlayOn) << sim::playmode_name(modes[i]);
    EXPECT_LT(cycles, params.server.drop_ball_time) << sim::playmode_name(modes[i]);
    // The taker keeps off the ball it played: no free-kick fault follows.
    for (int k = 0; k < 40; ++k) {
      cycle();
      EXPECT_NE(w().mode, PlayMode::Free_Kick_Fault_Left) << sim::playmode_name(modes[i]);
      EXPECT_NE(w().mode, PlayMode::Free_Kick_Fault_Right) << sim::playmode_name(modes[i]);
    }
  }
}

TEST_F(ChaserTest, KickOffIsTakenAtOnceByTheCentreForward) {
  make(PlayMode::BeforeKickOff);
  sim->kick_off();
  changed();
  ASSERT_EQ(w().mode, PlayMode::KickOff_Left);
  cycle();
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
  EXPECT_TRUE(pl(slot(Side::Left, 10)).state & sim::KICK);
}

}  // namespace

namespace {

TEST_F(ChaserTest, TheCheapChaserTestAgreesWithTheFullOne) {
  make(PlayMode::BeforeKickOff);
  sim->kick_off();
  changed();
  int checked = 0;
  for (int c = 0; c < 300; ++c) {
    for (int s = 0; s < sim::kNumPlayers; ++s) {
      const auto& f = frame(s);
      for (int excluded : {0, 10}) {
        EXPECT_EQ(agents::chaser::is_team_chaser(f, excluded), agents::chaser::team_chaser(f, excluded) == f.self_unum)
            << "cycle " << c << " slot " << s;
        ++checked;
      }
    }
    cycle();
  }
  EXPECT_EQ(checked, 300 * 22 * 2);
}

}  // namespace
