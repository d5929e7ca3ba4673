// FoulRef and checkFoul (spec §7.10): charges, intentional fouls freezing the victims, cards,
// the red card's discard, ball placement and the restart; IllegalDefenseRef (spec §7.11).
#include <cmath>

#include "referee_fixture.hpp"

namespace referee_test {
namespace {

class RefereeFoul : public RefereeFixture {
 protected:
  int l1 = 0, r1 = 0;
  /// l1 tackles at (x, y) towards +x; r1 dashes in front of it with the ball kickable.
  void stage(double x = 0.0, double y = 0.0) {
    make();
    ball(x + 2.0, y);
    l1 = add(Side::Left, 1, x, y);
    r1 = add(Side::Right, 1, x + 1.4, y + 0.3);
    mode(PlayMode::PlayOn);
    pl(r1).dash_cycles = 1;
    take();
  }
};

TEST_F(RefereeFoul, ChargingADashingOpponentIsAFoul) {
  params.server.foul_detect_probability = 1.0;
  stage();
  ref().tackle_taken(l1, 1.0, false);
  EXPECT_EQ(w().mode, PlayMode::Foul_Charge_Left);
  EXPECT_EQ(texts(), std::vector<std::string>{"foul_charge_l"});
  EXPECT_EQ(w().ball.pos, Vec2(0.0, 0.0));  // at the tackler
  EXPECT_EQ(pl(l1).foul_count, 1);
  EXPECT_EQ(core().kick_off_side(), Side::Right);
  EXPECT_EQ(pl(r1).foul_cycles, 0);  // only intentional fouls freeze
  const int t = w().time;
  step(25);
  EXPECT_LT((pl(l1).pos - w().ball.pos).r(), 9.45);
  step();  // the 26th step clears the offenders
  EXPECT_NEAR((pl(l1).pos - w().ball.pos).r(), 9.45001, 1e-9);
  step(4);
  EXPECT_EQ(w().mode, PlayMode::Foul_Charge_Left);
  EXPECT_EQ(w().time, t);
  step();
  EXPECT_EQ(w().mode, PlayMode::FreeKick_Right);
  EXPECT_EQ(w().time, t + 1);
}

TEST_F(RefereeFoul, NoFoulWhenTheVictimDidNotDash) {
  params.server.foul_detect_probability = 1.0;
  stage();
  pl(r1).dash_cycles = -1;
  ref().tackle_taken(l1, 1.0, false);
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
}

TEST_F(RefereeFoul, NoFoulWhenTheVictimIsBehindTheTackler) {
  params.server.foul_detect_probability = 1.0;
  stage();
  // Closer to l1 than the ball and the ball kickable, but more than 90 degrees off the
  // tackler->ball direction.
  ball(0.7, 0.0);
  place(r1, 0.62 * std::cos(sim::deg2rad(100.0)), 0.62 * std::sin(sim::deg2rad(100.0)));
  ASSERT_TRUE(core().ball_kickable(pl(r1)));
  ref().tackle_taken(l1, 1.0, false);
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
}

TEST_F(RefereeFoul, NoFoulWhenTheVictimFacesAway) {
  params.server.foul_detect_probability = 1.0;
  stage();
  sim->trainer_move_player(r1, {1.4, 0.3}, 180.0, Vec2{0.0, 0.0});
  pl(r1).dash_cycles = 1;
  ref().tackle_taken(l1, 1.0, false);
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
}

TEST_F(RefereeFoul, UndetectedFoulIsNoCall) {
  params.server.foul_detect_probability = 0.0;
  stage();
  ref().tackle_taken(l1, 1.0, false);
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
}

TEST_F(RefereeFoul, DetectionIsABernoulliDrawOfTheTacklersType) {
  // With p = 0.5 about half of many independent tackles are called.
  int called = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    params.server.foul_detect_probability = 0.5;
    make(seed);
    ball(2.0, 0.0);
    l1 = add(Side::Left, 1, 0.0, 0.0);
    r1 = add(Side::Right, 1, 1.4, 0.3);
    mode(PlayMode::PlayOn);
    pl(r1).dash_cycles = 1;
    ref().tackle_taken(l1, 1.0, false);
    if (w().mode == PlayMode::Foul_Charge_Left) ++called;
  }
  EXPECT_GT(called, 70);
  EXPECT_LT(called, 130);
}

TEST_F(RefereeFoul, RedCardProbabilityTurnsAFoulIntoAYellowThenARed) {
  params.server.foul_detect_probability = 1.0;
  params.server.red_card_probability = 1.0;
  stage();
  ref().tackle_taken(l1, 1.0, false);
  EXPECT_EQ(texts(), (std::vector<std::string>{"foul_charge_l", "yellow_card_l_1"}));
  EXPECT_TRUE(pl(l1).state & sim::YELLOW_CARD);
  EXPECT_EQ(pl(l1).yellow_cards, 1);

  mode(PlayMode::PlayOn);
  ball(2.0, 0.0);
  place(l1, 0.0, 0.0);
  place(r1, 1.4, 0.3);
  pl(r1).dash_cycles = 1;
  take();
  ref().tackle_taken(l1, 1.0, false);
  EXPECT_EQ(texts(), (std::vector<std::string>{"foul_charge_l", "yellow_card_l_1", "red_card_l_1"}));
  // The second yellow is a red card: discarded, off the field, disabled.
  EXPECT_FALSE(pl(l1).enabled);
  EXPECT_TRUE(pl(l1).red_card);
  EXPECT_TRUE(pl(l1).state & sim::DISCARD);
  EXPECT_TRUE(pl(l1).state & sim::RED_CARD);
  EXPECT_FALSE(pl(l1).state & sim::YELLOW_CARD);
  EXPECT_EQ(pl(l1).pos, Vec2(-3.0, -37.0));
}

TEST_F(RefereeFoul, IntentionalFoulFreezesTheVictimAndIsBooked) {
  params.server.foul_detect_probability = 1.0;
  stage();
  ref().tackle_taken(l1, 1.0, true);
  EXPECT_EQ(pl(r1).foul_cycles, 5);
  EXPECT_TRUE(pl(r1).command_done);
  EXPECT_TRUE(pl(r1).state & sim::FOUL_CHARGED);
  EXPECT_EQ(texts(), (std::vector<std::string>{"foul_charge_l", "yellow_card_l_1"}));
}

TEST_F(RefereeFoul, IntentionalFoulFreezesEvenWhenNotDetected) {
  params.server.foul_detect_probability = 0.0;
  stage();
  pl(r1).dash_cycles = -1;
  ref().tackle_taken(l1, 1.0, true);
  EXPECT_EQ(pl(r1).foul_cycles, 5);
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
}

TEST_F(RefereeFoul, IntentionalFoulWithARedCardDraw) {
  params.server.foul_detect_probability = 1.0;
  params.server.red_card_probability = 1.0;
  stage();
  ref().tackle_taken(l1, 1.0, true);
  EXPECT_EQ(texts(), (std::vector<std::string>{"foul_charge_l", "red_card_l_1"}));
  EXPECT_FALSE(pl(l1).enabled);
}

TEST_F(RefereeFoul, FoulInTheOffendersPenaltyAreaGivesAnIndirectFreeKick) {
  params.server.foul_detect_probability = 1.0;
  stage(-40.0, 0.0);
  ref().tackle_taken(l1, 1.0, false);
  EXPECT_EQ(w().ball.pos, Vec2(-40.0, 0.0));
  step(26);
  // 5.5 m instead of 9.15 m in the offender's penalty area.
  EXPECT_NEAR((pl(l1).pos - w().ball.pos).r(), 5.5 + 0.3 + 1e-5, 1e-9);
  step(5);
  EXPECT_EQ(w().mode, PlayMode::IndFreeKick_Right);
}

TEST_F(RefereeFoul, BallIsMovedOutOfTheGoalAreaAndTheVictimsPenaltyArea) {
  params.server.foul_detect_probability = 1.0;
  stage(48.0, 2.0);
  ref().tackle_taken(l1, 1.0, false);
  EXPECT_EQ(w().mode, PlayMode::Foul_Charge_Left);
  EXPECT_DOUBLE_EQ(w().ball.pos.x, 36.0 - 1e-10);
  EXPECT_DOUBLE_EQ(w().ball.pos.y, 20.16 + 1e-10);
}

class RefereeIllegalDefense : public RefereeFixture {
 protected:
  int r1 = 0;
  void SetUp() override {
    params.server.illegal_defense_number = 3;
    make();
    add(Side::Left, 2, -45.0, 0.0);
    add(Side::Left, 3, -45.0, 5.0);
    add(Side::Left, 4, -40.0, -5.0);
    r1 = add(Side::Right, 1, -10.0, 0.0, false, 180.0);
    mode(PlayMode::PlayOn);
    ball(-20.0, 0.0);
    ref().kick_taken(r1, 1.0);
    take();
  }
};

TEST_F(RefereeIllegalDefense, CalledWhenTheCountReachesTheDuration) {
  step(19);
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
  EXPECT_TRUE(pl(sim::slot_of(Side::Left, 2)).state & sim::ILLEGAL_DEFENSE);
  step();
  EXPECT_EQ(w().mode, PlayMode::IllegalDefense_Left);
  EXPECT_EQ(texts(), std::vector<std::string>{"illegal_defense_l"});
  EXPECT_EQ(w().ball.pos, Vec2(-41.5, 0.0));
  EXPECT_EQ(core().kick_off_side(), Side::Right);
  step(26);
  for (int u : {2, 3, 4})
    EXPECT_GE((pl(sim::slot_of(Side::Left, u)).pos - w().ball.pos).r(), 5.8 - 1e-9) << u;
  step(4);
  EXPECT_EQ(w().mode, PlayMode::IllegalDefense_Left);
  step();
  EXPECT_EQ(w().mode, PlayMode::FreeKick_Right);
}

TEST_F(RefereeIllegalDefense, FewerDefendersResetTheCount) {
  step(15);
  place(sim::slot_of(Side::Left, 4), -30.0, -5.0);  // out of the zone
  step(10);
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
  place(sim::slot_of(Side::Left, 4), -40.0, -5.0);
  step(19);
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
  step();
  EXPECT_EQ(w().mode, PlayMode::IllegalDefense_Left);
}

TEST_F(RefereeIllegalDefense, OnlyWhileTheOpponentsAttack) {
  const int l2 = sim::slot_of(Side::Left, 2);
  ref().kick_taken(l2, 1.0);  // same cycle as r1's kick: nobody attacks
  step(30);
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
}

}  // namespace
}  // namespace referee_test
