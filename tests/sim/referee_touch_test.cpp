// TouchRef (spec §7.4, §7.5): ball out of play and goals, with the timings of the traces.
#include "referee_fixture.hpp"

namespace referee_test {
namespace {

class RefereeTouch : public RefereeFixture {
 protected:
  void SetUp() override { make(); }
};

TEST_F(RefereeTouch, KickInForTheOpponentsOfTheLastToucherClearsInTheAwardStep) {
  const int l1 = add(Side::Left, 1, 0.0, -30.0, false, -90.0);
  add(Side::Right, 1, 30.0, 0.0);
  mode(PlayMode::PlayOn);
  ball(0.0, -33.5, 0.0, -1.0);
  ref().kick_taken(l1, 1.0);
  take();
  step();
  EXPECT_EQ(w().mode, PlayMode::KickIn_Right);
  EXPECT_EQ(w().time, 1);
  const auto h = take();
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].text, "kick_in_r");
  EXPECT_EQ(h[0].time, 1);
  // truncateToPitch, at rest.
  EXPECT_EQ(w().ball.pos, Vec2(0.0, -34.0));
  EXPECT_EQ(w().ball.vel, Vec2(0.0, 0.0));
  // Cleared in the award step itself (trace out_of_bounds: (0, -30) -> (0, -24.54999)).
  EXPECT_NEAR(pl(l1).pos.y, -24.54999, 1e-12);
  EXPECT_EQ(core().touch_ref().last_touched(), -1);  // reset by the mode change
}

TEST_F(RefereeTouch, KickInWithoutAToucherIsADropBall) {
  add(Side::Left, 1, -30.0, 0.0);
  mode(PlayMode::PlayOn);
  ball(5.0, 33.9, 0.0, 0.5);
  take();
  step();
  EXPECT_EQ(texts(), (std::vector<std::string>{"drop_ball", "play_on"}));
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
  EXPECT_EQ(w().ball.pos, Vec2(5.0, 34.0));
}

TEST_F(RefereeTouch, GoalKickClearsTheAreaFromTheNextStep) {
  const int l1 = add(Side::Left, 1, 40.0, 20.0);
  add(Side::Right, 1, 30.0, 0.0);
  mode(PlayMode::PlayOn);
  ball(52.3, 20.0, 0.5, 0.0);
  ref().kick_taken(l1, 1.0);
  take();
  step();
  EXPECT_EQ(w().mode, PlayMode::GoalKick_Right);
  EXPECT_EQ(w().ball.pos, Vec2(47.0, 9.16));
  EXPECT_EQ(pl(l1).pos, Vec2(40.0, 20.0));  // untouched in the award step
  step();
  EXPECT_DOUBLE_EQ(pl(l1).pos.x, 40.0);
  EXPECT_DOUBLE_EQ(pl(l1).pos.y, 20.46);  // the area grown by the player size
}

TEST_F(RefereeTouch, GoalKickEndsWhenTheBallLeavesTheArea) {
  add(Side::Left, 1, -30.0, 0.0);
  const int r1 = add(Side::Right, 1, 40.0, 0.0);
  ball(47.0, 9.16);
  mode(PlayMode::GoalKick_Right);
  ref().kick_taken(r1, 1.0);  // the taker's kick keeps the goal kick going
  EXPECT_EQ(w().mode, PlayMode::GoalKick_Right);
  step();
  EXPECT_EQ(w().mode, PlayMode::GoalKick_Right);
  ball(30.0, 0.0, -1.0, 0.0);
  take();
  step();
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
  EXPECT_EQ(texts(), std::vector<std::string>{"play_on"});
}

TEST_F(RefereeTouch, GoalKickIsRetakenWhenAnOpponentPlaysTheBall) {
  const int l1 = add(Side::Left, 1, -30.0, 0.0);
  add(Side::Right, 1, 40.0, 0.0);
  ball(47.0, -9.16);
  mode(PlayMode::GoalKick_Right);
  ball(45.0, -3.0);
  take();
  ref().ball_touched(l1);
  EXPECT_EQ(texts(), std::vector<std::string>{"goal_kick_r"});
  EXPECT_EQ(w().ball.pos, Vec2(47.0, -9.16));
}

TEST_F(RefereeTouch, DefendersTouchGivesACorner) {
  const int r1 = add(Side::Right, 1, 45.0, 15.0);
  const int r2 = add(Side::Right, 2, 45.0, 30.0);
  const int l1 = add(Side::Left, 1, -30.0, 0.0);
  mode(PlayMode::PlayOn);
  ball(52.3, 15.0, 0.5, 0.0);
  ref().kick_taken(r1, 1.0);
  take();
  step();
  EXPECT_EQ(w().mode, PlayMode::CornerKick_Left);
  EXPECT_EQ(w().ball.pos, Vec2(51.5, 33.0));
  EXPECT_EQ(take().at(0).text, "corner_kick_l");
  // The defending (non-kicking) side is cleared from the corner at once.
  EXPECT_NEAR((pl(r2).pos - Vec2(51.5, 33.0)).r(), 9.45001, 1e-9);
  EXPECT_EQ(pl(l1).pos, Vec2(-30.0, 0.0));
}

TEST_F(RefereeTouch, StrongestKickOfACycleIsTheLastTouch) {
  const int l1 = add(Side::Left, 1, 50.0, 15.0);
  const int r1 = add(Side::Right, 1, 50.0, 17.0);
  mode(PlayMode::PlayOn);
  ball(52.3, 16.0, 0.5, 0.0);
  ref().kick_taken(r1, 2.0);
  ref().kick_taken(l1, 1.0);  // weaker, same cycle
  EXPECT_EQ(core().touch_ref().last_touched(), r1);
  step();
  EXPECT_EQ(w().mode, PlayMode::CornerKick_Left);
}

class RefereeGoal : public RefereeTouch {
 protected:
  int l1 = 0, r1 = 0;
  void score_left_goal() {
    l1 = add(Side::Left, 1, 40.0, 0.0);
    r1 = add(Side::Right, 1, 50.0, 20.0, true, 180.0);
    mode(PlayMode::PlayOn);
    ball(51.0, 0.0, 1.5, 0.0);
    ref().kick_taken(l1, 1.0);
    take();
    step();  // the ball reaches x = 52.5: still in
    EXPECT_EQ(w().mode, PlayMode::PlayOn);
    step();
  }
};

TEST_F(RefereeGoal, GoalFreezesTheBallAndWaitsFiftySteps) {
  score_left_goal();
  EXPECT_EQ(w().mode, PlayMode::AfterGoal_Left);
  EXPECT_EQ(w().score, (std::array<int, 2>{1, 0}));
  auto h = take();
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].text, "goal_l_1");  // announced instead of the mode name
  EXPECT_EQ(h[0].time, 2);
  EXPECT_DOUBLE_EQ(w().ball.pos.x, 52.5 + 1.41);
  EXPECT_EQ(w().ball.vel, Vec2(0.0, 0.0));
  EXPECT_EQ(core().kick_off_side(), Side::Right);

  for (int s = 1; s <= 50; ++s) {
    step();
    EXPECT_EQ(w().mode, PlayMode::AfterGoal_Left);
    EXPECT_EQ(w().time, 2);
    EXPECT_EQ(w().stoppage, s);
  }
  EXPECT_TRUE(take().empty());
  step();  // the 51st: kick-off for the conceding side, heard with the old time
  h = take();
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].text, "kick_off_r");
  EXPECT_EQ(h[0].time, 2);
  EXPECT_EQ(w().mode, PlayMode::KickOff_Right);
  EXPECT_EQ(w().time, 3);
  EXPECT_EQ(w().stoppage, 0);
  EXPECT_EQ(w().ball.pos, Vec2(0.0, 0.0));
  EXPECT_DOUBLE_EQ(pl(l1).pos.x, -9.45);  // (40, 0) -> (-0.3, 0) -> circle edge
  step();
  EXPECT_NEAR(pl(l1).pos.x, -9.45001, 1e-12);  // then the every-step clearing
  EXPECT_EQ(w().time, 4);
}

TEST_F(RefereeGoal, NoGoalAfterAnIndirectFreeKickUntilAnotherPlayerTouches) {
  const int l2 = add(Side::Left, 2, 20.0, 10.0);
  l1 = add(Side::Left, 1, 40.0, 0.0);
  ball(51.0, 0.0);
  mode(PlayMode::IndFreeKick_Left);
  ref().kick_taken(l1, 1.0);  // takes the kick: play_on, still indirect
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
  EXPECT_TRUE(core().touch_ref().indirect_mode());
  ball(51.0, 0.0, 1.5, 0.0);
  step(2);
  EXPECT_EQ(w().mode, PlayMode::GoalKick_Right);
  EXPECT_EQ(w().score, (std::array<int, 2>{0, 0}));

  // A touch by anyone else in play_on ends the indirect mode.
  mode(PlayMode::IndFreeKick_Left);
  ball(51.0, 0.0);
  ref().kick_taken(l1, 1.0);
  ref().ball_touched(l2);
  EXPECT_FALSE(core().touch_ref().indirect_mode());
  ball(51.0, 0.0, 1.5, 0.0);
  step(2);
  EXPECT_EQ(w().mode, PlayMode::AfterGoal_Left);
}

TEST_F(RefereeGoal, BallWideOfThePostIsAGoalKick) {
  l1 = add(Side::Left, 1, 40.0, 0.0);
  mode(PlayMode::PlayOn);
  ball(51.0, 7.2, 1.5, 0.0);
  ref().kick_taken(l1, 1.0);
  step(2);
  EXPECT_EQ(w().mode, PlayMode::GoalKick_Right);
  EXPECT_EQ(w().ball.pos, Vec2(47.0, 9.16));
}

TEST_F(RefereeGoal, RightTeamScoresInTheLeftGoal) {
  const int r2 = add(Side::Right, 2, -40.0, 3.0, false, 180.0);
  add(Side::Left, 1, -9.0, 0.0);
  mode(PlayMode::PlayOn);
  ball(-51.0, 3.0, -1.5, 0.0);
  ref().kick_taken(r2, 1.0);
  step(2);
  EXPECT_EQ(w().mode, PlayMode::AfterGoal_Right);
  EXPECT_EQ(w().score, (std::array<int, 2>{0, 1}));
  EXPECT_EQ(take().back().text, "goal_r_1");
  step(51);
  EXPECT_EQ(w().mode, PlayMode::KickOff_Left);
  // (-40, 3) -> (0.3, 3) -> pushed onto the circle: (0.9403, 9.4031).
  EXPECT_NEAR(pl(r2).pos.x, 0.9403101447484398, 1e-9);
  EXPECT_NEAR(pl(r2).pos.y, 9.403101447484397, 1e-9);
}

}  // namespace
}  // namespace referee_test
