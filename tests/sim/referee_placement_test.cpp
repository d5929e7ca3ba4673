// clearPlayersFromBall, placePlayersInTheirField and placePlayersInField (spec §7.3, §7.6).
#include <cmath>

#include "referee_fixture.hpp"

namespace referee_test {
namespace {

using sim::referee::Circle;

class RefereePlacement : public RefereeFixture {
 protected:
  void SetUp() override { make(); }
};

TEST_F(RefereePlacement, KickInClearsTheNonKickingSide) {
  const int l1 = add(Side::Left, 1, 0.0, -30.0);
  ball(0.0, -34.0);
  mode(PlayMode::KickIn_Right);  // entering the set play clears the left team
  EXPECT_DOUBLE_EQ(pl(l1).pos.x, 0.0);
  EXPECT_NEAR(pl(l1).pos.y, -24.54999, 1e-12);  // 9.15 + size + 1e-5 from the ball
  EXPECT_EQ(core().kick_off_side(), Side::Right);
}

TEST_F(RefereePlacement, ClearingLeavesTheKickingSideAlone) {
  const int r1 = add(Side::Right, 1, 3.0, -30.0);
  ball(0.0, -34.0);
  mode(PlayMode::KickIn_Right);
  EXPECT_EQ(pl(r1).pos, Vec2(3.0, -30.0));
}

TEST_F(RefereePlacement, ClearingZeroesVelocity) {
  const int l1 = add(Side::Left, 1, 0.0, -30.0);
  pl(l1).vel = {0.5, 0.2};
  ball(0.0, -34.0);
  mode(PlayMode::KickIn_Right);
  EXPECT_EQ(pl(l1).vel, Vec2(0.0, 0.0));
}

TEST_F(RefereePlacement, CornerPositionsBehindTheLinesAreMirroredThroughTheBall) {
  const int r2 = add(Side::Right, 2, 52.0, 33.5);
  ball(51.5, 33.0);
  mode(PlayMode::CornerKick_Left);
  const Vec2 b(51.5, 33.0);
  const Vec2 edge = Circle{b, 9.15 + 0.3 + 1e-5}.nearest_edge({52.0, 33.5});
  const Vec2 expected = (edge - b).rotated(sim::kPi) + b;
  EXPECT_NEAR(pl(r2).pos.x, expected.x, 1e-12);
  EXPECT_NEAR(pl(r2).pos.y, expected.y, 1e-12);
  EXPECT_NEAR(pl(r2).pos.x, 51.5 - 9.45001 / std::sqrt(2.0), 1e-9);
}

TEST_F(RefereePlacement, IndirectKicksSlideDefendersOntoTheGoalLine) {
  const int r2 = add(Side::Right, 2, 51.0, 1.0);
  const int r3 = add(Side::Right, 3, 52.5, -1.0);  // on the line: exempt
  ball(50.0, 0.0);
  mode(PlayMode::IndFreeKick_Left);
  EXPECT_DOUBLE_EQ(pl(r2).pos.x, 52.5);
  EXPECT_NEAR(pl(r2).pos.y, 2.5, 1e-9);
  EXPECT_EQ(pl(r3).pos, Vec2(52.5, -1.0));
}

TEST_F(RefereePlacement, ClearingStopsAtTheOuterMargin) {
  const int r1 = add(Side::Right, 1, 55.0, 0.5);
  ball(52.5, 0.0);
  mode(PlayMode::PlayOn);
  core().clear_players_from_ball(Side::Neutral);
  const double r = 9.15 + 0.3;
  const double dy = std::fabs(r * std::sin(std::acos((57.5 - 52.5) / r)));
  EXPECT_DOUBLE_EQ(pl(r1).pos.x, 57.5);
  EXPECT_NEAR(pl(r1).pos.y, dy + 1e-5, 1e-12);
}

TEST_F(RefereePlacement, ShorterDistanceAfterABackPass) {
  const int l2 = add(Side::Left, 2, -30.0, 0.0);
  ball(-32.0, 0.0);
  mode(PlayMode::Back_Pass_Left);
  core().clear_players_from_ball(Side::Left);
  EXPECT_NEAR(pl(l2).pos.x, -32.0 + 5.5 + 0.3 + 1e-5, 1e-12);
}

TEST_F(RefereePlacement, PlayersOutsideTheMarginAreBroughtBack) {
  const int l1 = add(Side::Left, 1, 60.0, 40.0);
  core().place_players_in_field();
  EXPECT_EQ(pl(l1).pos, Vec2(57.5, 39.0));
}

TEST_F(RefereePlacement, KickOffPlacementSpecExamples) {
  const int l1 = add(Side::Left, 1, 40.0, 0.0);
  mode(PlayMode::KickOff_Right);
  core().place_players_in_their_field();
  EXPECT_DOUBLE_EQ(pl(l1).pos.x, -9.45);  // (40, 0) -> (-0.3, 0) -> circle edge
  EXPECT_DOUBLE_EQ(pl(l1).pos.y, 0.0);

  const int r2 = add(Side::Right, 2, -40.0, 3.0);
  mode(PlayMode::KickOff_Left);
  core().place_players_in_their_field();
  EXPECT_NEAR(pl(r2).pos.x, 0.9403, 5e-5);  // (-40, 3) -> (0.3, 3) -> (0.9403, 9.4031)
  EXPECT_NEAR(pl(r2).pos.y, 9.4031, 5e-5);
  EXPECT_NEAR(pl(r2).pos.r(), 9.45, 1e-12);
}

TEST_F(RefereePlacement, KickOffPlacementLeavesTheKickingSideInTheCircle) {
  const int l1 = add(Side::Left, 1, -1.0, 0.0);
  mode(PlayMode::KickOff_Left);
  core().place_players_in_their_field();
  EXPECT_EQ(pl(l1).pos, Vec2(-1.0, 0.0));
}

TEST_F(RefereePlacement, BeforeKickOffSendsIntrudersToARandomPointOfTheirHalf) {
  const int l1 = add(Side::Left, 1, 10.0, 5.0);
  const int r1 = add(Side::Right, 1, -10.0, 5.0);
  core().place_players_in_their_field();  // before_kick_off
  EXPECT_LE(pl(l1).pos.x, 0.0);
  EXPECT_GE(pl(l1).pos.x, -52.5);
  EXPECT_LE(std::fabs(pl(l1).pos.y), 34.0);
  EXPECT_GE(pl(r1).pos.x, 0.0);
  // The right team does not kick off: out of the centre circle too.
  EXPECT_GE(pl(r1).pos.r(), 9.45 - 1e-12);

  // Same seed, same placement: the draws come from the physics stream.
  const Vec2 first = pl(l1).pos;
  make();
  const int again = add(Side::Left, 1, 10.0, 5.0);
  add(Side::Right, 1, -10.0, 5.0);
  core().place_players_in_their_field();
  EXPECT_EQ(pl(again).pos, first);
}

}  // namespace
}  // namespace referee_test
