// PenaltyRef (spec §7.12): the shoot-out's start, its setup/ready/taken/result timing, the
// server's own player placement, scoring, fouls, catches, the early decision and the end.
// With no halves at all the shoot-out starts at the first step of play.
#include <algorithm>
#include <functional>

#include "referee_fixture.hpp"

namespace referee_test {
namespace {

using sim::referee::is_penalty_shootout;

bool is_mode(PlayMode m, PlayMode left) { return m == left || m == sim::sided(left, Side::Right); }

class RefereePenalty : public RefereeFixture {
 protected:
  int l1 = 0, r1 = 0;
  void SetUp() override {
    params.server.nr_normal_halfs = 0;
    params.server.nr_extra_halfs = 0;
    make();
    // One field player of each team outside the centre circle, so that the server has
    // to place both teams (with everyone inside it, rcss assumes the goalie will kick).
    l1 = add(Side::Left, 1, -50.0, 0.0, true);
    add(Side::Left, 2, -20.0, 0.0);
    add(Side::Left, 3, -3.0, 3.0);
    add(Side::Left, 4, -3.0, -3.0);
    r1 = add(Side::Right, 1, 50.0, 0.0, true, 180.0);
    add(Side::Right, 2, 20.0, 0.0, false, 180.0);
    add(Side::Right, 3, 3.0, 3.0, false, 180.0);
    add(Side::Right, 4, 3.0, -3.0, false, 180.0);
    mode(PlayMode::PlayOn);
    take();
    step();  // the shoot-out starts
  }
  const sim::referee::PenaltyRef& pen() { return core().penalty_ref(); }
  double pen_sign() { return static_cast<double>(sim::side_sign(pen().pen_side())); }
  Side taker() { return pen().current_taker(); }

  /// Steps until `done` holds; returns the number of steps (fails after `limit`).
  int steps_until(const std::function<bool()>& done, int limit = 400) {
    for (int n = 1; n <= limit; ++n) {
      step();
      if (done()) return n;
    }
    ADD_FAILURE() << "condition not reached in " << limit << " steps";
    return -1;
  }
  int steps_until_mode(PlayMode left_variant, int limit = 400) {
    return steps_until([&] { return is_mode(w().mode, left_variant); }, limit);
  }
  /// The taking side's player standing at the ball (placed there by the server).
  int player_at_ball() {
    for (int s = 0; s < sim::kNumPlayers; ++s) {
      const sim::Player& p = pl(s);
      if (p.enabled && p.side == taker() && !p.goalie && (p.pos - w().ball.pos).r() <= 2.0 + 1e-9) return s;
    }
    return -1;
  }
  /// From ready: `kicker` (the player at the ball by default) kicks and the ball goes in.
  void score_kick(int kicker = -1) {
    const int k = kicker >= 0 ? kicker : player_at_ball();
    ASSERT_GE(k, 0);
    ref().kick_taken(k, 1.0);
    ASSERT_TRUE(is_mode(w().mode, PlayMode::PenaltyTaken_Left));
    ball(-pen_sign() * 52.0, 0.0, -pen_sign() * 1.5, 0.0);
    step();
  }
};

TEST_F(RefereePenalty, StartChoosesAGoalAndATakerAndSetsUp) {
  const auto said = texts();
  ASSERT_EQ(said.size(), 2u);
  EXPECT_EQ(said[0], pen().pen_side() == Side::Left ? "penalty_onfield_l" : "penalty_onfield_r");
  EXPECT_EQ(said[1], taker() == Side::Left ? "penalty_setup_l" : "penalty_setup_r");
  EXPECT_TRUE(is_mode(w().mode, PlayMode::PenaltySetup_Left));
  EXPECT_EQ(w().ball.pos, Vec2(-pen_sign() * 10.0, 0.0));  // 42.5 m from the goal used
  // The goalie of the other goal is brought to the shoot-out goal.
  const int far_goalie = pen().pen_side() == Side::Left ? r1 : l1;
  EXPECT_EQ(pl(far_goalie).pos, Vec2(-pen_sign() * 42.5, 10.0));
}

TEST_F(RefereePenalty, SetupReadyAndMissTimings) {
  const Side first = taker();
  EXPECT_EQ(steps_until_mode(PlayMode::PenaltyReady_Left), 70);
  // The server has placed everyone: the taker at the ball, its goalie off the pitch by a
  // corner, all other field players in the centre circle.
  const int k = player_at_ball();
  ASSERT_GE(k, 0);
  for (int s = 0; s < sim::kNumPlayers; ++s) {
    const sim::Player& p = pl(s);
    if (!p.enabled || s == k) continue;
    if (!p.goalie) {
      EXPECT_LE(p.pos.r(), 9.15 - 0.3 + 1e-9) << s;
    } else if (p.side == first) {
      EXPECT_GE(std::fabs(p.pos.x), 51.0) << s;
      EXPECT_GE(std::fabs(p.pos.y), 18.66) << s;
    }
  }
  // No kick within pen_ready_wait: a miss.
  take();
  EXPECT_EQ(steps_until_mode(PlayMode::PenaltyMiss_Left), 11);
  EXPECT_EQ(texts().back(), first == Side::Left ? "penalty_miss_l" : "penalty_miss_r");
  EXPECT_EQ(w().pen_miss[static_cast<std::size_t>(sim::side_index(first))], 1);
  EXPECT_EQ(steps_until_mode(PlayMode::PenaltySetup_Left), 11);
  EXPECT_EQ(taker(), sim::opposite(first));  // sides alternate
  EXPECT_EQ(w().ball.pos, Vec2(-pen_sign() * 10.0, 0.0));
}

TEST_F(RefereePenalty, KickThenBallOverTheLineIsAScore) {
  steps_until_mode(PlayMode::PenaltyReady_Left);
  const Side side = taker();
  take();
  score_kick();
  const auto said = texts();
  ASSERT_EQ(said.size(), 2u);
  EXPECT_EQ(said[0], side == Side::Left ? "penalty_taken_l" : "penalty_taken_r");
  EXPECT_EQ(said[1], side == Side::Left ? "penalty_score_l" : "penalty_score_r");
  EXPECT_EQ(w().pen_score[static_cast<std::size_t>(sim::side_index(side))], 1);
  EXPECT_TRUE(w().pen_taken);
  EXPECT_EQ(w().score, (std::array<int, 2>{0, 0}));  // the match score is untouched
  EXPECT_EQ(w().ball.vel, Vec2(0.0, 0.0));         // frozen where it crossed
}

TEST_F(RefereePenalty, KickDuringSetupIsAFoulOfTheTakingSide) {
  take();
  const Side side = taker();
  int k = -1;
  for (int s = 0; s < sim::kNumPlayers; ++s)
    if (pl(s).enabled && pl(s).side == side && !pl(s).goalie) k = s;
  ref().kick_taken(k, 1.0);
  const auto said = texts();
  ASSERT_EQ(said.size(), 2u);
  EXPECT_EQ(said[0], side == Side::Left ? "penalty_foul_l" : "penalty_foul_r");
  EXPECT_TRUE(is_mode(w().mode, PlayMode::PenaltyMiss_Left));
}

TEST_F(RefereePenalty, KickingTwiceBeforeEveryoneHasKickedIsAFoul) {
  steps_until_mode(PlayMode::PenaltyReady_Left);
  const Side first = taker();
  const int k = player_at_ball();
  score_kick(k);
  steps_until_mode(PlayMode::PenaltyReady_Left);  // the other side's kick: missed by timeout
  steps_until([&] { return is_mode(w().mode, PlayMode::PenaltyReady_Left) && taker() == first; });
  take();
  ref().kick_taken(k, 1.0);
  EXPECT_EQ(texts(), (std::vector<std::string>{first == Side::Left ? "penalty_foul_l" : "penalty_foul_r",
                                               first == Side::Left ? "penalty_miss_l" : "penalty_miss_r"}));
}

TEST_F(RefereePenalty, DefendingFieldPlayerKickingIsAGoalForTheTakers) {
  steps_until_mode(PlayMode::PenaltyReady_Left);
  const Side side = taker();
  int defender = -1;
  for (int s = 0; s < sim::kNumPlayers; ++s)
    if (pl(s).enabled && pl(s).side != side && !pl(s).goalie) defender = s;
  ref().kick_taken(defender, 1.0);
  EXPECT_TRUE(is_mode(w().mode, PlayMode::PenaltyScore_Left));
  EXPECT_EQ(w().pen_score[static_cast<std::size_t>(sim::side_index(side))], 1);
}

TEST_F(RefereePenalty, LegalCatchIsAMiss) {
  steps_until_mode(PlayMode::PenaltyReady_Left);
  const Side side = taker();
  ref().kick_taken(player_at_ball(), 1.0);
  const int keeper = side == Side::Left ? r1 : l1;
  const Vec2 at(-pen_sign() * 45.0, 0.0);  // inside the shoot-out goal's penalty area
  ball(at.x, at.y);
  place(keeper, at.x + pen_sign() * 0.4, at.y);
  take();
  sim->ball_caught(keeper);
  EXPECT_EQ(texts(), std::vector<std::string>{side == Side::Left ? "penalty_miss_l" : "penalty_miss_r"});
}

TEST_F(RefereePenalty, ShootoutEndsWhenOneSideCannotCatchUp) {
  // The left side scores every kick (a different player each time: a player may kick only
  // once until all have), the right side never kicks.
  int kicks = 0;
  int next_unum = 2;
  while (w().mode != PlayMode::TimeOver && kicks < 12) {
    steps_until([&] { return is_mode(w().mode, PlayMode::PenaltyReady_Left) || w().mode == PlayMode::TimeOver; });
    if (w().mode == PlayMode::TimeOver) break;
    ++kicks;
    if (taker() == Side::Left) score_kick(sim::slot_of(Side::Left, next_unum++));
    steps_until([&] { return is_mode(w().mode, PlayMode::PenaltySetup_Left) || w().mode == PlayMode::TimeOver; });
  }
  EXPECT_EQ(w().mode, PlayMode::TimeOver);
  EXPECT_EQ(pen().kicks_taken(), 6);
  EXPECT_EQ(w().pen_score, (std::array<int, 2>{3, 0}));
  const auto said = texts();
  EXPECT_NE(std::find(said.begin(), said.end(), "penalty_winner_l"), said.end());
  EXPECT_EQ(said.back(), "time_over");
}

TEST_F(RefereePenalty, AllMissedEndsInADrawAfterTheExtraKicks) {
  steps_until([&] { return w().mode == PlayMode::TimeOver; }, 5000);
  EXPECT_EQ(pen().kicks_taken(), 20);  // 5 each, then 5 more each
  const auto said = texts();
  EXPECT_NE(std::find(said.begin(), said.end(), "penalty_draw"), said.end());
  EXPECT_EQ(std::count(said.begin(), said.end(), "penalty_miss_l") +
                std::count(said.begin(), said.end(), "penalty_miss_r"),
            20);
}

TEST_F(RefereePenalty, NoOtherRefereeActsDuringTheShootout) {
  // The ball out over a touch line is no kick-in in the shoot-out.
  steps_until_mode(PlayMode::PenaltyReady_Left);
  ref().kick_taken(player_at_ball(), 1.0);
  ball(0.0, 33.9, 0.0, 1.0);
  step();
  EXPECT_TRUE(is_mode(w().mode, PlayMode::PenaltyMiss_Left));  // a miss, not a kick-in
  EXPECT_TRUE(is_penalty_shootout(w().mode));
}

}  // namespace
}  // namespace referee_test
