// OffsideRef (spec §7.7): marking, the (time, stoppage) cancellation, the line from 0, the
// call and its placement, and the 25/30-step offside restart (trace goal_offside.jsonl).
#include "referee_fixture.hpp"

namespace referee_test {
namespace {

class RefereeOffside : public RefereeFixture {
 protected:
  int l1 = 0, l2 = 0, r1 = 0, r2 = 0;
  void SetUp() override {
    make();
    // The trace's offside segment.
    l1 = add(Side::Left, 1, 10.0, 0.0);
    l2 = add(Side::Left, 2, 40.3, 3.66, false, 180.0);
    r1 = add(Side::Right, 1, 50.0, 0.0, true, 180.0);
    r2 = add(Side::Right, 2, 32.0, -5.0, false, 180.0);
    mode(PlayMode::PlayOn);
    ball(10.5, 0.0);
    take();
  }
  const std::vector<sim::referee::OffsideRef::Candidate>& candidates() {
    return core().offside_ref().candidates();
  }
};

TEST_F(RefereeOffside, KickMarksPlayersBeyondTheSecondLastDefender) {
  ref().kick_taken(l1, 2.0);
  ASSERT_EQ(candidates().size(), 1u);
  EXPECT_EQ(candidates()[0].slot, l2);
  // The line is the second-largest defender x (32; the goalie at 50 is the largest).
  EXPECT_EQ(candidates()[0].mark, Vec2(32.0, 3.66));
  EXPECT_EQ(core().offside_ref().last_kicker_side(), Side::Left);
}

TEST_F(RefereeOffside, CandidateTouchingTheBallIsOffsideWithTheTraceTimings) {
  ref().kick_taken(l1, 2.0);
  step();  // time 1
  ball(39.6, 3.66, 0.5, 0.0);
  step();  // the ball runs into l2 during the movement of this step
  auto h = take();
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].text, "offside_l");
  EXPECT_EQ(h[0].time, 1);  // the call is made before time advances
  EXPECT_EQ(w().time, 2);
  EXPECT_EQ(w().stoppage, 0);
  EXPECT_EQ(w().mode, PlayMode::OffSide_Left);
  EXPECT_EQ(w().ball.pos, Vec2(32.0, 3.66));
  EXPECT_EQ(w().ball.vel, Vec2(0.0, 0.0));
  EXPECT_EQ(core().kick_off_side(), Side::Right);
  // Beyond the mark's x: moved back to mark.x - offside_kick_margin in the same step.
  EXPECT_DOUBLE_EQ(pl(l2).pos.x, 32.0 - 9.15);
  EXPECT_DOUBLE_EQ(pl(l2).pos.y, 3.66);

  for (int s = 1; s <= 24; ++s) step();
  EXPECT_DOUBLE_EQ(pl(l2).pos.x, 32.0 - 9.15);
  step();  // stoppage 25, the 26th offside step: cleared from the ball
  EXPECT_EQ(w().stoppage, 25);
  EXPECT_NEAR(pl(l2).pos.x, 32.0 - 9.45001, 1e-12);
  step(4);
  EXPECT_EQ(w().mode, PlayMode::OffSide_Left);
  EXPECT_EQ(w().stoppage, 29);
  EXPECT_TRUE(take().empty());
  step();  // stoppage 30, the 31st: free kick for the other side, heard at the old time
  h = take();
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].text, "free_kick_r");
  EXPECT_EQ(h[0].time, 2);
  EXPECT_EQ(w().mode, PlayMode::FreeKick_Right);
  EXPECT_EQ(w().time, 3);
  EXPECT_EQ(w().ball.pos, Vec2(32.0, 3.66));
}

TEST_F(RefereeOffside, TouchInTheSameTimeAndStoppageCancelsTheOffside) {
  // Collisions in the step after a kick carry the kick's time: the touch cancels instead.
  ball(39.6, 3.66, 0.5, 0.0);
  ref().kick_taken(l1, 2.0);
  EXPECT_EQ(candidates().size(), 1u);
  step();
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
  EXPECT_TRUE(candidates().empty());
  EXPECT_EQ(core().offside_ref().last_kicker_side(), Side::Neutral);
}

TEST_F(RefereeOffside, FailedKickNearTheBallByACandidateIsOffside) {
  ref().kick_taken(l1, 2.0);
  step();
  ball(39.0, 3.66);  // within offside_active_area_size (2.5) of l2, not touching it
  ref().failed_kick_taken(l2);
  EXPECT_EQ(w().mode, PlayMode::OffSide_Left);
  EXPECT_EQ(w().ball.pos, Vec2(32.0, 3.66));
}

TEST_F(RefereeOffside, FailedKickFarFromTheBallIsNotOffside) {
  ref().kick_taken(l1, 2.0);
  step();
  ball(36.0, 3.66);
  ref().failed_kick_taken(l2);
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
}

TEST_F(RefereeOffside, LineSearchStartsFromZero) {
  // Everyone in the left half: the defenders' second x would be -30, but the search starts
  // at 0, so an attacker at -5 is not beyond the line.
  place(l2, -5.0, 3.0);
  place(r1, -40.0, 0.0);
  place(r2, -30.0, 0.0);
  ball(-20.0, 0.0);
  place(l1, -20.5, 0.0);
  ref().kick_taken(l1, 2.0);
  EXPECT_TRUE(candidates().empty());
  place(l2, 1.0, 3.0);
  step();
  ref().kick_taken(l1, 2.0);
  ASSERT_EQ(candidates().size(), 1u);
  EXPECT_EQ(candidates()[0].mark, Vec2(0.0, 3.0));
}

TEST_F(RefereeOffside, BallAheadOfTheDefendersIsTheLine) {
  place(l1, 40.0, 10.0);
  ball(40.5, 10.0);
  place(l2, 40.6, 3.66);
  ref().kick_taken(l1, 2.0);
  ASSERT_EQ(candidates().size(), 1u);
  EXPECT_EQ(candidates()[0].mark, Vec2(40.5, 3.66));
}

TEST_F(RefereeOffside, NoCandidatesFromAKickIn) {
  ball(10.0, 34.0);
  mode(PlayMode::KickIn_Left);
  ref().kick_taken(l1, 2.0);
  EXPECT_TRUE(candidates().empty());
}

TEST_F(RefereeOffside, ModeChangeClearsCandidates) {
  ref().kick_taken(l1, 2.0);
  ASSERT_FALSE(candidates().empty());
  mode(PlayMode::FreeKick_Left);
  EXPECT_TRUE(candidates().empty());
}

TEST_F(RefereeOffside, MarkInTheGoalAreaPutsTheBallOnItsCorner) {
  place(r1, 51.0, 0.0);
  place(r2, 49.0, -5.0);
  place(l2, 50.0, 2.0);
  ref().kick_taken(l1, 2.0);
  ASSERT_EQ(candidates().size(), 1u);
  EXPECT_EQ(candidates()[0].mark, Vec2(49.0, 2.0));
  step();
  ball(50.0, 2.0);
  ref().ball_touched(l2);
  EXPECT_EQ(w().mode, PlayMode::OffSide_Left);
  EXPECT_EQ(w().ball.pos, Vec2(47.0, 9.16));
}

TEST_F(RefereeOffside, MarkNearTheTouchLineIsPulledInByTheCornerMargin) {
  place(l2, 40.0, 33.6);
  ref().kick_taken(l1, 2.0);
  ASSERT_EQ(candidates().size(), 1u);
  step();
  ball(40.0, 33.0);
  ref().ball_touched(l2);
  EXPECT_EQ(w().mode, PlayMode::OffSide_Left);
  EXPECT_EQ(w().ball.pos, Vec2(32.0, 33.0));
}

TEST_F(RefereeOffside, RightTeamIsMirrored) {
  place(r2, -40.0, 2.0);
  place(r1, 0.0, 0.0);
  ball(-9.5, 0.0);
  place(l1, -30.0, 0.0);
  place(l2, -50.0, 5.0);
  // Left defenders at -30 and -50: second-lowest x is -30; ball at -9.5: line = -30.
  ref().kick_taken(r1, 2.0);
  ASSERT_EQ(candidates().size(), 1u);
  EXPECT_EQ(candidates()[0].slot, r2);
  EXPECT_EQ(candidates()[0].mark, Vec2(-30.0, 2.0));
}

TEST_F(RefereeOffside, OffsideRuleCanBeTurnedOff) {
  params.server.use_offside = false;
  SetUp();
  ref().kick_taken(l1, 2.0);
  EXPECT_TRUE(candidates().empty());
}

}  // namespace
}  // namespace referee_test
