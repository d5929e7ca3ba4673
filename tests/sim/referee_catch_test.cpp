// CatchRef (spec §7.8): catch → free kick, catch fault, back pass and its exceptions, the
// held ball leaving the area, and the 31-step offence restarts.
#include "referee_fixture.hpp"

namespace referee_test {
namespace {

class RefereeCatch : public RefereeFixture {
 protected:
  int g = 0, l2 = 0, r1 = 0;
  void SetUp() override {
    make();
    g = add(Side::Left, 1, -48.0, 0.0, true);
    l2 = add(Side::Left, 2, -30.0, 20.0);
    r1 = add(Side::Right, 1, 30.0, 0.0, false, 180.0);
    mode(PlayMode::PlayOn);
    take();
  }
  /// The goalie catches a ball at (x, y) (Stadium::ballCaught, as after a successful catch).
  void catch_at(double x, double y) {
    ball(x, y);
    place(g, x - 0.4, y);
    take();
    sim->ball_caught(g);
  }
};

TEST_F(RefereeCatch, CatchInTheAreaIsAFreeKickWithTheBallHeld) {
  catch_at(-47.2, 0.0);
  EXPECT_EQ(texts(), (std::vector<std::string>{"goalie_catch_ball_l", "free_kick_l"}));
  EXPECT_EQ(w().mode, PlayMode::FreeKick_Left);
  EXPECT_EQ(w().ball_holder, g);
  EXPECT_EQ(w().ball.pos, Vec2(-47.2, 0.0));
  step(5);
  EXPECT_EQ(w().mode, PlayMode::FreeKick_Left);  // a held ball does not move: no play_on
}

TEST_F(RefereeCatch, CatchOutsideTheAreaIsACatchFault) {
  catch_at(-30.0, 5.0);
  EXPECT_EQ(texts(), (std::vector<std::string>{"goalie_catch_ball_l", "catch_fault_l"}));
  EXPECT_EQ(w().mode, PlayMode::CatchFault_Left);
  EXPECT_EQ(w().ball_holder, -1);
  EXPECT_EQ(core().kick_off_side(), Side::Right);
  const int t = w().time;
  for (int s = 0; s < 30; ++s) step();
  EXPECT_EQ(w().mode, PlayMode::CatchFault_Left);
  EXPECT_EQ(w().time, t);
  step();
  EXPECT_EQ(w().mode, PlayMode::FreeKick_Right);
  EXPECT_EQ(w().time, t + 1);
}

TEST_F(RefereeCatch, BackPassAfterATeammatesKick) {
  ref().kick_taken(l2, 1.0);
  step();
  catch_at(-47.2, 0.0);
  EXPECT_EQ(texts(), (std::vector<std::string>{"goalie_catch_ball_l", "back_pass_l"}));
  EXPECT_EQ(w().mode, PlayMode::Back_Pass_Left);
  EXPECT_TRUE(pl(l2).state & sim::BACK_PASS);
  // Out of the goal area, y kept.
  EXPECT_DOUBLE_EQ(w().ball.pos.x, -47.0 + 1e-10);
  EXPECT_DOUBLE_EQ(w().ball.pos.y, 0.0);
  EXPECT_EQ(w().ball_holder, -1);
  // Players of the offending side are cleared 5.5 m after step 25; indirect free kick after 31.
  place(l2, -45.0, 2.0);
  step(25);
  EXPECT_EQ(pl(l2).pos, Vec2(-45.0, 2.0));
  step();
  EXPECT_NEAR((pl(l2).pos - w().ball.pos).r(), 5.5 + 0.3 + 1e-5, 1e-9);
  step(4);
  EXPECT_EQ(w().mode, PlayMode::Back_Pass_Left);
  step();
  EXPECT_EQ(w().mode, PlayMode::IndFreeKick_Right);
  EXPECT_TRUE(core().touch_ref().indirect_mode());
}

TEST_F(RefereeCatch, NoBackPassWhenTheKickAndCatchShareTheCycle) {
  ball(-47.2, 0.0);
  ref().kick_taken(l2, 1.0);
  place(g, -47.6, 0.0);
  sim->ball_caught(g);
  EXPECT_EQ(w().mode, PlayMode::FreeKick_Left);
}

TEST_F(RefereeCatch, NoBackPassWhenTheGoalieKickedAfterAnOpponent) {
  ref().kick_taken(r1, 1.0);
  step();
  ref().kick_taken(g, 1.0);
  step();
  catch_at(-47.2, 0.0);
  EXPECT_EQ(w().mode, PlayMode::FreeKick_Left);
}

TEST_F(RefereeCatch, NoBackPassWhenBothTeamsPlayedTheBallInTheStep) {
  ref().kick_taken(l2, 1.0);
  ref().ball_touched(r1);
  step();
  catch_at(-47.2, 0.0);
  EXPECT_EQ(w().mode, PlayMode::FreeKick_Left);
}

TEST_F(RefereeCatch, BackPassRuleCanBeTurnedOff) {
  params.server.back_passes = false;
  SetUp();
  ref().kick_taken(l2, 1.0);
  step();
  catch_at(-47.2, 0.0);
  EXPECT_EQ(w().mode, PlayMode::FreeKick_Left);
}

TEST_F(RefereeCatch, PunchAfterATeammatesKickIsABackPass) {
  ref().kick_taken(l2, 1.0);
  step();
  ball(-47.2, 0.0);
  ref().ball_punched(g);
  EXPECT_EQ(w().mode, PlayMode::Back_Pass_Left);
}

TEST_F(RefereeCatch, PunchOutsideTheAreaIsACatchFault) {
  ball(-30.0, 0.0);
  ref().ball_punched(g);
  EXPECT_EQ(w().mode, PlayMode::CatchFault_Left);
}

TEST_F(RefereeCatch, HeldBallCarriedOutOfTheAreaIsACatchFault) {
  catch_at(-47.2, 0.0);
  ASSERT_EQ(w().ball_holder, g);
  take();
  place(g, -34.0, 0.0);  // the held ball follows the goalie in the next step
  step();
  EXPECT_EQ(w().mode, PlayMode::CatchFault_Left);
  EXPECT_EQ(take().back().text, "catch_fault_l");
  EXPECT_EQ(w().ball_holder, -1);
}

TEST_F(RefereeCatch, GoalieCarryingTheBallIntoItsOwnGoalConcedes) {
  // A held ball counts as a goal only against the holder's own team (spec §7.5).
  ball(-51.5, 0.0);
  sim->trainer_move_player(g, {-51.1, 0.0}, 180.0, sim::Vec2{0.0, 0.0});
  sim->ball_caught(g);
  ASSERT_EQ(w().ball_holder, g);
  step();  // the ball is put in front of the goalie: (-51.485, 0)
  take();
  place(g, -53.0, 0.0);
  step();
  EXPECT_EQ(w().mode, PlayMode::AfterGoal_Right);
  EXPECT_EQ(texts(), std::vector<std::string>{"goal_r_1"});
}

TEST_F(RefereeCatch, NoCatchRulingsInTheShootout) {
  mode(PlayMode::PenaltyTaken_Left);
  ball(-30.0, 5.0);
  place(g, -30.4, 5.0);
  sim->ball_caught(g);
  EXPECT_NE(w().mode, PlayMode::CatchFault_Left);
}

}  // namespace
}  // namespace referee_test
