// FreeKickRef and BallStuckRef (spec §7.6, §7.9): set play → play_on, the drop-ball timers,
// drop balls, free-kick faults, goal-kick details and before_kick_off clearing.
#include "referee_fixture.hpp"

namespace referee_test {
namespace {

class RefereeFreeKick : public RefereeFixture {
 protected:
  int l2 = 0, r1 = 0;
  void SetUp() override {
    make();
    l2 = add(Side::Left, 2, -20.0, 33.0);
    r1 = add(Side::Right, 1, 20.0, 0.0, false, 180.0);
    take();
  }
};

TEST_F(RefereeFreeKick, KickInASetPlayStartsPlayAtOnce) {
  ball(-20.0, 34.0);
  mode(PlayMode::KickIn_Left);
  take();
  ref().kick_taken(l2, 1.0);
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
  const auto h = take();
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].text, "play_on");
  EXPECT_EQ(h[0].time, 0);
}

TEST_F(RefereeFreeKick, MovingBallInASetPlayStartsPlay) {
  ball(-20.0, 34.0);
  mode(PlayMode::FreeKick_Left);
  step();
  EXPECT_EQ(w().mode, PlayMode::FreeKick_Left);
  ball(-20.0, 30.0, 0.5, 0.0);
  step();
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
}

TEST_F(RefereeFreeKick, KickInAnOffsideModeChangesNothing) {
  ball(0.0, 0.0);
  mode(PlayMode::OffSide_Right);
  ref().kick_taken(l2, 1.0);
  EXPECT_EQ(w().mode, PlayMode::OffSide_Right);
}

TEST_F(RefereeFreeKick, DropBallAfterDropBallTimeStepsOfAnUntakenSetPlay) {
  const int l3 = add(Side::Left, 3, -18.0, 30.0);
  ball(-20.0, 34.0);
  mode(PlayMode::KickIn_Right);  // l2 and l3 cleared now
  take();
  for (int s = 1; s < 100; ++s) step();
  EXPECT_EQ(w().mode, PlayMode::KickIn_Right);
  EXPECT_EQ(core().free_kick_ref().timer(), 1);
  place(r1, -19.0, 32.0);  // the kicking side too is cleared by the drop ball
  step();
  const auto h = take();
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[0].text, "drop_ball");
  EXPECT_EQ(h[1].text, "play_on");
  EXPECT_EQ(h[0].time, 100);
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
  EXPECT_EQ(w().ball.pos, Vec2(-20.0, 34.0));
  for (int s : {l2, l3, r1}) EXPECT_GE((pl(s).pos - w().ball.pos).r(), 9.45 - 1e-9) << s;
}

TEST_F(RefereeFreeKick, DropBallInAPenaltyAreaGoesToItsFrontCorner) {
  ball(-45.0, -3.0);
  mode(PlayMode::PlayOn);
  core().award_drop_ball(w().ball.pos);
  EXPECT_DOUBLE_EQ(w().ball.pos.x, -36.0 + 1e-10);
  EXPECT_DOUBLE_EQ(w().ball.pos.y, -20.16 - 1e-10);
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
}

TEST_F(RefereeFreeKick, StuckBallIsDroppedAfterDropBallTimeSteps) {
  ball(10.0, 10.0);
  mode(PlayMode::PlayOn);
  take();
  step();  // the reference position is set in the first step (it was (0, 0))
  for (int s = 2; s <= 100; ++s) step();
  EXPECT_TRUE(take().empty());
  ball(11.0, 11.0);  // still within ball_stuck_area
  step();
  EXPECT_EQ(w().time, 101);
  EXPECT_EQ(texts(), (std::vector<std::string>{"drop_ball", "play_on"}));
}

TEST_F(RefereeFreeKick, BallLeavingTheStuckAreaRestartsTheCount) {
  ball(10.0, 10.0);
  mode(PlayMode::PlayOn);
  step(60);
  ball(14.0, 10.0);  // more than 3 m away: new reference
  step(60);
  EXPECT_TRUE(take().size() == 1u);  // only the trainer's play_on
}

TEST_F(RefereeFreeKick, TakerPlayingTheBallAgainAfterADashIsAFreeKickFault) {
  ball(-20.0, 34.0);
  mode(PlayMode::KickIn_Left);
  ref().kick_taken(l2, 1.0);  // play_on
  ref().kick_taken(l2, 1.0);  // compound kick: no dash in between
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
  ++pl(l2).count.dash;
  take();
  ref().kick_taken(l2, 1.0);
  EXPECT_EQ(w().mode, PlayMode::Free_Kick_Fault_Left);
  EXPECT_EQ(texts(), std::vector<std::string>{"free_kick_fault_l"});
  EXPECT_TRUE(pl(l2).state & sim::FREE_KICK_FAULT);
  EXPECT_EQ(core().kick_off_side(), Side::Right);
  for (int s = 0; s < 30; ++s) step();
  EXPECT_EQ(w().mode, PlayMode::Free_Kick_Fault_Left);
  step();
  EXPECT_EQ(w().mode, PlayMode::FreeKick_Right);
}

TEST_F(RefereeFreeKick, FreeKickFaultBallLeavesTheTakersPenaltyArea) {
  ball(-40.0, 5.0);
  mode(PlayMode::FreeKick_Left);
  ref().kick_taken(l2, 1.0);
  ++pl(l2).count.dash;
  ref().ball_touched(l2);  // dashed into the ball
  EXPECT_EQ(w().mode, PlayMode::Free_Kick_Fault_Left);
  EXPECT_DOUBLE_EQ(w().ball.pos.x, -36.0 + 1e-10);
  EXPECT_DOUBLE_EQ(w().ball.pos.y, 20.16 + 1e-10);
}

TEST_F(RefereeFreeKick, AnotherPlayersTouchEndsTheTakersRestriction) {
  ball(-20.0, 34.0);
  mode(PlayMode::KickIn_Left);
  ref().kick_taken(l2, 1.0);
  ref().ball_touched(r1);
  ++pl(l2).count.dash;
  ref().kick_taken(l2, 1.0);
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
}

TEST_F(RefereeFreeKick, FreeKickFaultsCanBeTurnedOff) {
  params.server.free_kick_faults = false;
  SetUp();
  ball(-20.0, 34.0);
  mode(PlayMode::KickIn_Left);
  ref().kick_taken(l2, 1.0);
  ++pl(l2).count.dash;
  ref().kick_taken(l2, 1.0);
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
}

TEST_F(RefereeFreeKick, GoalKickBallThatStaysInTheAreaIsDroppedAfterTheTimer) {
  ball(-47.0, 9.16);
  mode(PlayMode::GoalKick_Left);
  take();
  step(99);
  EXPECT_EQ(w().mode, PlayMode::GoalKick_Left);
  step();
  EXPECT_EQ(texts(), (std::vector<std::string>{"drop_ball", "play_on"}));
  EXPECT_DOUBLE_EQ(w().ball.pos.x, -36.0 + 1e-10);
  EXPECT_DOUBLE_EQ(w().ball.pos.y, 20.16 + 1e-10);
}

TEST_F(RefereeFreeKick, GoalKickOpponentsBehindTheLineGoToTheFrontOfTheArea) {
  place(r1, -52.4, 19.5);  // nearest edge of the grown area is behind the goal line
  ball(-47.0, 9.16);
  mode(PlayMode::GoalKick_Left);  // more than 9.45 from the ball: not cleared on entry
  EXPECT_EQ(pl(r1).pos, Vec2(-52.4, 19.5));
  step();
  EXPECT_DOUBLE_EQ(pl(r1).pos.x, -(52.5 - 16.5 - 0.3));
  EXPECT_DOUBLE_EQ(pl(r1).pos.y, 19.5);
}

TEST_F(RefereeFreeKick, ProperGoalKicksAreRetakenThenGoToTheOpponents) {
  params.server.proper_goal_kicks = true;
  SetUp();
  const int g = add(Side::Left, 1, -48.0, 9.0, true);
  ball(-47.0, 9.16);
  mode(PlayMode::GoalKick_Left);
  take();
  // The count starts at 1 (rcss compares with the mode already changed), so two re-takes.
  for (int attempt = 0; attempt < 2; ++attempt) {
    ref().kick_taken(g, 0.1);
    step();  // the ball is stopped inside the area
    EXPECT_EQ(w().mode, PlayMode::GoalKick_Left) << attempt;
    EXPECT_EQ(take().back().text, "goal_kick_l") << attempt;
  }
  ref().kick_taken(g, 0.1);
  step();
  EXPECT_EQ(w().mode, PlayMode::FreeKick_Right);
}

TEST_F(RefereeFreeKick, BeforeKickOffKeepsTheOtherTeamOutOfTheCircle) {
  place(r1, 3.0, 0.0);
  step();
  EXPECT_EQ(w().mode, PlayMode::BeforeKickOff);
  EXPECT_NEAR(pl(r1).pos.x, 9.45001, 1e-12);
}

}  // namespace
}  // namespace referee_test
