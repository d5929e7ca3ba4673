// Seeded (noise-off) scenarios for the rule-based player, checked through the simulator: set
// plays are taken in time and without faults, the goalie catches only what it may, the ball
// carrier shoots when the goal is open, and only the fastest teammate goes for a free ball.
// The agents get the fullstate message here (exact beliefs); the whole team's play from
// percepts is measured by the batch statistics (README).
#include <gtest/gtest.h>

#include <cmath>

#include "agents/rules/rules_agent.hpp"
#include "agents/team_play/formation.hpp"
#include "chaser_fixture.hpp"

namespace {

using namespace chaser_test;

Vec2 rules_start(int unum) { return agents::team_play::kick_off_position(unum, false); }

class RulesTest : public StadiumFixture<agents::rules::RulesAgent, &rules_start> {
 protected:
  // Moves every player of `side` except `keep` to the touch line, out of the action.
  void park_others(Side side, int keep) {
    for (int unum = 1; unum <= sim::kTeamSize; ++unum)
      if (unum != keep) place(slot(side, unum), {-40.0 + 3.0 * unum, side == Side::Left ? 36.0 : -36.0});
  }
  // The goalie of `side` sees an opponent (its unum 9) kick the ball near its goal, then the
  // opponent steps away and the ball rolls at the goalie: a ball the opponents played last.
  void shot_at_goalie(Side side) {
    const double sign = side == Side::Left ? 1.0 : -1.0;
    const int goalie = slot(side, 1);
    const int shooter = slot(sim::opposite(side), 9);
    place(goalie, Vec2{-48.0, 0.0} * sign, side == Side::Left ? 0.0 : 180.0);
    place(shooter, Vec2{-44.5, 0.3} * sign, side == Side::Left ? 180.0 : 0.0);
    ball(Vec2{-45.0, 0.3} * sign);
    sim->execute(shooter, sim::Command::kick(10.0, 0.0));
    sim->step();
    changed();
    act(goalie);
    place(shooter, Vec2{-40.0, 8.0} * sign, side == Side::Left ? 180.0 : 0.0);
    ball(Vec2{-47.2, 0.3} * sign, Vec2{-0.5, 0.0} * sign);
  }
  // Left's kick-in on (0.8, -34) with everyone else parked, played until left's `unum`
  // (standing at the ball) has taken it and play is on.
  void kick_in_taken_by(int unum) {
    make(PlayMode::PlayOn);
    park_others(Side::Left, unum);
    park_others(Side::Right, 0);
    place(slot(Side::Left, unum), {0.3, -33.6}, 0.0);
    ball({0.8, -34.0});
    sim->trainer_change_mode(PlayMode::KickIn_Left);
    changed();
    ASSERT_LT(play_while(PlayMode::KickIn_Left, 200), 200);
    ASSERT_EQ(w().mode, PlayMode::PlayOn);
  }
  // Plays cycles until the mode is no longer `mode` (at most `limit`); returns the count.
  int play_while(PlayMode mode, int limit) {
    int cycles = 0;
    while (w().mode == mode && cycles < limit) {
      cycle();
      ++cycles;
    }
    return cycles;
  }
};

TEST_F(RulesTest, EverySetPlayIsTakenBeforeTheDropBallTimerWithoutAFault) {
  const PlayMode modes[] = {PlayMode::KickIn_Left,     PlayMode::KickIn_Right,     PlayMode::CornerKick_Left,
                            PlayMode::CornerKick_Right, PlayMode::GoalKick_Left,    PlayMode::GoalKick_Right,
                            PlayMode::FreeKick_Left,   PlayMode::FreeKick_Right,   PlayMode::IndFreeKick_Left,
                            PlayMode::IndFreeKick_Right};
  const Vec2 spots[] = {{10.0, -34.0}, {-20.0, 34.0}, {52.5, 34.0},  {-52.5, -34.0}, {-47.0, 9.16},
                        {47.0, -9.16}, {-20.0, 5.0},  {25.0, -12.0}, {30.0, 20.0},   {-5.0, -25.0}};
  for (std::size_t i = 0; i < std::size(modes); ++i) {
    make(PlayMode::PlayOn);
    ball(spots[i]);
    sim->trainer_change_mode(modes[i]);
    const int cycles = play_while(modes[i], 200);
    // Taken: play goes on (or the kick put the ball out at once); never the drop ball of a
    // set play nobody took.
    EXPECT_NE(w().mode, modes[i]) << sim::playmode_name(modes[i]);
    EXPECT_NE(w().mode, PlayMode::Drop_Ball) << sim::playmode_name(modes[i]);
    EXPECT_LT(cycles, params.server.drop_ball_time) << sim::playmode_name(modes[i]);
    // The taker keeps off the ball it played: no free-kick fault follows.
    for (int k = 0; k < 40; ++k) {
      cycle();
      EXPECT_NE(w().mode, PlayMode::Free_Kick_Fault_Left) << sim::playmode_name(modes[i]);
      EXPECT_NE(w().mode, PlayMode::Free_Kick_Fault_Right) << sim::playmode_name(modes[i]);
    }
  }
}

TEST_F(RulesTest, ASetPlayTakerStaysOffTheBallATeammateOnlyStandsBy) {
  const int taker = slot(Side::Left, 9);
  const int mate = slot(Side::Left, 6);
  ASSERT_NO_FATAL_FAILURE(kick_in_taken_by(9));
  // The kicked ball at the taker's feet, a teammate beside it that has not touched it: the
  // taker's second touch would be a free-kick fault.
  const Vec2 at = pl(taker).pos + Vec2{0.6, 0.0};
  ball(at);
  place(mate, at + Vec2{0.0, 1.0}, 90.0);
  EXPECT_NE(act_body(taker).type, sim::CommandType::Kick);
  for (int k = 0; k < 30; ++k) {
    cycle();
    ASSERT_NE(w().mode, PlayMode::Free_Kick_Fault_Left) << "cycle " << k;
  }
}

TEST_F(RulesTest, ASetPlayTakersOwnKickIsNoTouchOfTheTeammateBesideTheBall) {
  // From percepts: right after the taker's kick the ball turns up where the taker's belief did
  // not expect it (as after the kick's noise), a teammate beside it. The ball changed course,
  // but by the taker's own kick: the teammate did not touch it and the taker stays off it.
  params = quiet_params(false);
  const int taker = slot(Side::Left, 9);
  const int mate = slot(Side::Left, 6);
  ASSERT_NO_FATAL_FAILURE(kick_in_taken_by(9));
  const Vec2 ahead = Vec2::polar(1.0, pl(taker).body + pl(taker).neck);
  const Vec2 at = pl(taker).pos + ahead * 0.6;
  ball(at, ahead * 0.1);
  place(mate, at + ahead * 0.8, 0.0);
  EXPECT_NE(act_body(taker).type, sim::CommandType::Kick);
}

TEST_F(RulesTest, KickOffIsTakenAtOnce) {
  make(PlayMode::BeforeKickOff);
  // The players move to their kick-off places first (the kick-off taker into the circle).
  cycle();
  sim->kick_off();
  changed();
  ASSERT_EQ(w().mode, PlayMode::KickOff_Left);
  const int cycles = play_while(PlayMode::KickOff_Left, 50);
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
  EXPECT_LT(cycles, 10);
}

TEST_F(RulesTest, GoalieCatchesABallTheOpponentsPlayedInItsArea) {
  for (Side side : {Side::Left, Side::Right}) {
    make(PlayMode::PlayOn);
    const int goalie = slot(side, 1);
    shot_at_goalie(side);
    const sim::Command c = act_body(goalie);
    ASSERT_EQ(c.type, sim::CommandType::Catch);
    // The catch direction points the area at the ball.
    EXPECT_NEAR(c.a, sim::rad2deg(std::atan2(0.3, 0.8)), 1e-9);
    sim->execute(goalie, c);
    EXPECT_EQ(w().mode, sim::sided(PlayMode::FreeKick_Left, side));
    EXPECT_EQ(w().ball_holder, goalie);
  }
}

TEST_F(RulesTest, GoalieNeverCatchesOutsideItsAreaOrATeammatesPass) {
  make(PlayMode::PlayOn);
  const int goalie = slot(Side::Left, 1);
  place(goalie, {-34.0, 0.0}, 0.0);
  ball({-33.2, 0.0});
  EXPECT_NE(act_body(goalie).type, sim::CommandType::Catch);  // outside the area: a catch fault

  make(PlayMode::PlayOn);
  const int back = slot(Side::Left, 3);
  place(goalie, {-48.0, 0.0}, 0.0);
  place(back, {-45.0, 3.0}, 180.0);
  ball({-45.5, 3.0});
  act(goalie);  // the goalie sees its teammate on the ball
  place(back, {-40.0, 10.0}, 180.0);
  ball({-47.2, 0.3}, {-0.5, 0.0});
  EXPECT_NE(act_body(goalie).type, sim::CommandType::Catch);  // a back pass
}

TEST_F(RulesTest, GoalieDoesNotCatchABackPassThatAnOpponentRunsAlongside) {
  for (Side side : {Side::Left, Side::Right}) {
    make(PlayMode::PlayOn);
    const double sign = side == Side::Left ? 1.0 : -1.0;
    const double facing = side == Side::Left ? 0.0 : 180.0;
    const int goalie = slot(side, 1);
    const int back = slot(side, 3);
    const int forward = slot(sim::opposite(side), 9);
    place(goalie, Vec2{-48.0, 0.0} * sign, facing);
    place(back, Vec2{-45.0, 3.0} * sign, 180.0 - facing);
    place(forward, Vec2{-38.0, 6.0} * sign, 180.0 - facing);
    ball(Vec2{-45.5, 3.0} * sign);
    act(goalie);  // the goalie sees its teammate on the ball
    // The teammate's pass rolls at the goalie with the opponents' forward beside it, within
    // its kickable area but never kicking: still a back pass.
    place(back, Vec2{-40.0, 10.0} * sign, 180.0 - facing);
    place(forward, Vec2{-46.7, 0.8} * sign, 180.0 - facing);
    ball(Vec2{-47.2, 0.3} * sign, Vec2{-0.5, 0.0} * sign);
    ASSERT_LT((pl(forward).pos - w().ball.pos).r(), 1.0);  // the kickable area of type 0: 1.085
    EXPECT_NE(act_body(goalie).type, sim::CommandType::Catch) << "side " << sim::side_char(side);
  }
}

TEST_F(RulesTest, GoalieFreeKickIsTakenAfterAMoveInsideTheArea) {
  make(PlayMode::PlayOn);
  const int goalie = slot(Side::Left, 1);
  shot_at_goalie(Side::Left);
  cycle();
  ASSERT_EQ(w().mode, PlayMode::FreeKick_Left);
  ASSERT_EQ(w().ball_holder, goalie);
  const int cycles = play_while(PlayMode::FreeKick_Left, 200);
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
  EXPECT_LT(cycles, params.server.drop_ball_time);
  EXPECT_LE(pl(goalie).goalie_moves_since_catch, params.server.goalie_max_moves);
}

TEST_F(RulesTest, AnOpenGoalIsShotAt) {
  for (Side side : {Side::Left, Side::Right}) {
    make(PlayMode::PlayOn);
    const double sign = side == Side::Left ? 1.0 : -1.0;
    const int shooter = slot(side, 10);
    park_others(side, 10);
    park_others(sim::opposite(side), 0);
    place(shooter, Vec2{38.0, 5.0} * sign, side == Side::Left ? 0.0 : 180.0);
    ball(Vec2{38.6, 5.0} * sign);
    // Kick until the ball is off (a shot may take two kicks), then it must be heading in.
    for (int k = 0; k < 3 && w().ball.vel.r() < 1.5; ++k) {
      const sim::Command c = act_body(shooter);
      ASSERT_EQ(c.type, sim::CommandType::Kick);
      sim->execute(shooter, c);
      sim->step();
      changed();
    }
    const Vec2 p = w().ball.pos, v = w().ball.vel;
    ASSERT_GT(v.x * sign, 1.5);
    const double y_at_line = p.y + v.y * (52.5 * sign - p.x) / v.x;
    EXPECT_LT(std::fabs(y_at_line), 7.01) << "side " << sim::side_char(side);
  }
}

TEST_F(RulesTest, OnlyTheFastestTeammateGoesForAFreeBall) {
  make(PlayMode::PlayOn);
  park_others(Side::Right, 0);
  ball({12.0, 10.0});
  // Play until a left player has the ball: it is won quickly, by one player, while the others
  // keep their places instead of crowding it.
  int cycles = 0;
  auto left_has_it = [&] {
    for (int unum = 1; unum <= sim::kTeamSize; ++unum)
      if ((pl(slot(Side::Left, unum)).pos - w().ball.pos).r() < 1.0) return true;
    return false;
  };
  while (!left_has_it() && cycles < 60) {
    cycle();
    ++cycles;
  }
  EXPECT_LT(cycles, 30);
  int near = 0;
  for (int unum = 1; unum <= sim::kTeamSize; ++unum) near += (pl(slot(Side::Left, unum)).pos - w().ball.pos).r() < 5.0;
  EXPECT_EQ(near, 1);
}

}  // namespace

namespace {

TEST_F(RulesTest, GoalieDoesNotCatchWhenItDoesNotKnowWhoPlayedTheBallLast) {
  // The goalie has seen nobody at the ball: it may have been a teammate's pass.
  make(PlayMode::PlayOn);
  const int goalie = slot(Side::Left, 1);
  park_others(Side::Left, 1);
  park_others(Side::Right, 0);
  place(goalie, {-48.0, 0.0}, 0.0);
  ball({-47.2, 0.3}, {-0.5, 0.0});
  EXPECT_NE(act_body(goalie).type, sim::CommandType::Catch);
}

}  // namespace

namespace {

TEST_F(RulesTest, GoalieDoesNotCatchOnAnOldTouchOfTheOpponents) {
  // An opponent plays the ball far out; it rolls slowly into the area for many cycles, in
  // which a teammate could have played it unseen: the goalie plays it instead of catching.
  make(PlayMode::PlayOn);
  const int goalie = slot(Side::Left, 1);
  const int opponent = slot(Side::Right, 9);
  park_others(Side::Left, 1);
  park_others(Side::Right, 0);
  place(goalie, {-48.0, 0.0}, 0.0);
  place(opponent, {-19.5, 0.0}, 180.0);
  ball({-20.0, 0.0});
  act(goalie);  // the goalie sees the opponent on the ball
  place(opponent, {-10.0, 30.0}, 180.0);
  ball({-20.0, 0.0}, {-1.25, 0.0});  // stops near x = -40.8, inside the area
  bool caught = false;
  for (int k = 0; k < 60 && !caught; ++k) {
    cycle();
    caught = w().ball_holder == goalie;
  }
  EXPECT_FALSE(caught);
}

}  // namespace
