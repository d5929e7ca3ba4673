// Dribble and hold (agents/skills/dribble, hold): kick-and-run plans caught in the
// predicted cycle, hold-and-turn, and holding the ball away from an opponent, executed in the
// noise-free simulator.
#include "agents/skills/dribble.hpp"

#include <cmath>
#include <cstdio>
#include <random>

#include "agents/skills/hold.hpp"
#include "agents/skills/kick_to.hpp"
#include "tests/agents/ball_skills_fixture.hpp"

namespace ball_skills_test {
namespace {

using agents::skills::best_kick_and_run;
using agents::skills::DribblePlan;
using agents::skills::hold_ball;
using agents::skills::HoldPlan;
using agents::skills::KickArea;
using agents::skills::kick_and_run;
using agents::skills::Mover;
using agents::skills::turn_with_ball;
using agents::skills::TurnWithBall;

class DribbleTest : public SkillsFixture {
 protected:
  /// A kicker of a random type at the origin with a random body and a slow drift, the ball
  /// kickable, slow.
  void random_situation(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int type = static_cast<int>(rng() % static_cast<unsigned>(type_count()));
    const sim::PlayerType& t = sim().types()[static_cast<std::size_t>(type)];
    place(kKicker, type, {0.0, 0.0}, 360.0 * u(rng) - 180.0, Vec2::polar(0.3 * u(rng), 2.0 * sim::kPi * u(rng)));
    const double near = t.player_size + sp().ball_size + 0.05;
    const double far = t.kickable_area(sp().ball_size) - 0.05;
    put_ball(Vec2::polar(near + (far - near) * u(rng), 2.0 * sim::kPi * u(rng)),
             Vec2::polar(0.5 * u(rng), 2.0 * sim::kPi * u(rng)));
  }
};

TEST_F(DribbleTest, KickAndRunIsCaughtInThePredictedCycle) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int valid = 0, longest = 0;
  for (int trial = 0; trial < 300; ++trial) {
    random_situation(rng);
    const double dir = player().body + sim::deg2rad(40.0 * u(rng) - 20.0);
    const int dashes = 1 + static_cast<int>(rng() % agents::skills::kMaxDribbleDashes);
    const DribblePlan plan = kick_and_run(KickArea(sp(), *mover().type), mover(), ball(), dir, dashes);
    if (!plan.valid) continue;
    ++valid;
    longest = std::max(longest, plan.dashes);
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    EXPECT_LE(plan.dashes, dashes);
    run(kKicker, plan.kick);
    for (int cycle = 1; cycle <= plan.catch_cycle; ++cycle) {
      EXPECT_FALSE(player().collided_ball) << "cycle " << cycle;
      EXPECT_EQ(kickable(), cycle == plan.catch_cycle) << "cycle " << cycle;
      if (cycle < plan.catch_cycle) run(kKicker, plan.dash());
    }
    EXPECT_NEAR((ball().pos - plan.catch_ball).r(), 0.0, 1e-9);
    EXPECT_NEAR((player().pos - plan.catch_me).r(), 0.0, 1e-9);
  }
  std::printf("kick-and-run: %d valid plans of 300, up to %d dashes\n", valid, longest);
  EXPECT_GE(valid, 100);
  EXPECT_GE(longest, 5);
}

TEST_F(DribbleTest, BestKickAndRunKeepsTheBallFromAStandingOpponent) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 100; ++trial) {
    random_situation(rng);
    const double dir = player().body;
    // An opponent 4 to 8 m away, within 40 degrees of the dribble line.
    place(kOpponent, 0, Vec2::polar(4.0 + 4.0 * u(rng), dir + sim::deg2rad(80.0 * u(rng) - 40.0)), 0.0);
    const std::vector<Mover> opp{mover(kOpponent)};
    const DribblePlan plan = best_kick_and_run(KickArea(sp(), *mover().type), mover(), ball(), dir, opp);
    if (!plan.valid) continue;
    ++checked;
    EXPECT_GE(plan.safety, 0.0);
    run(kKicker, plan.kick);
    for (int cycle = 1; cycle < plan.catch_cycle; ++cycle) {
      EXPECT_FALSE(kickable(kOpponent));
      run(kKicker, plan.dash());
    }
    EXPECT_TRUE(kickable());
    EXPECT_FALSE(kickable(kOpponent));
  }
  EXPECT_GE(checked, 30);
}

TEST_F(DribbleTest, HoldAndTurnKeepsTheBallWhileTheBodyTurns) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int kicked = 0, turned = 0;
  for (int trial = 0; trial < 200; ++trial) {
    random_situation(rng);
    const double dir = 2.0 * sim::kPi * u(rng);
    const TurnWithBall plan = turn_with_ball(KickArea(sp(), *mover().type), mover(), ball(), dir);
    ASSERT_TRUE(plan.valid) << "trial " << trial;
    if (plan.kick_first) {
      ++kicked;
      run(kKicker, plan.kick);
      EXPECT_FALSE(player().collided_ball);
    } else {
      ++turned;
    }
    run(kKicker, plan.turn);
    EXPECT_FALSE(player().collided_ball);
    EXPECT_NEAR(player().body, plan.body_after, 1e-9);
    EXPECT_TRUE(kickable());
    EXPECT_NEAR((ball().pos - plan.ball_after).r(), 0.0, 1e-9);
  }
  EXPECT_GT(kicked, 20);
  EXPECT_GT(turned, 5);
}

TEST_F(DribbleTest, HoldKeepsTheBallAwayFromAStandingOpponent) {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    random_situation(rng);
    place(kOpponent, 0, Vec2::polar(1.7 + 0.6 * u(rng), 2.0 * sim::kPi * u(rng)), 0.0);
    for (int cycle = 0; cycle < 10; ++cycle) {
      const HoldPlan plan = hold_ball(KickArea(sp(), *mover().type), mover(), ball(), std::vector<Mover>{mover(kOpponent)});
      ASSERT_TRUE(plan.valid);
      if (plan.kick) {
        run(kKicker, plan.command);
      } else {
        sim().step();
      }
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " cycle " << cycle);
      EXPECT_FALSE(player().collided_ball);
      EXPECT_TRUE(kickable());
      EXPECT_FALSE(kickable(kOpponent));
      EXPECT_NEAR((ball().pos - plan.ball_next).r(), 0.0, 1e-9);
    }
  }
}

TEST_F(DribbleTest, HoldKeepsTheBallLongerFromAChasingOpponentThanStoppingIt) {
  constexpr int kTrials = 30, kCycles = 12;
  // Cycles until an opponent that turns to the ball and dashes at it has it kickable, with
  // the holder holding (hold_ball) or only stopping the ball each cycle.
  const auto kept_for = [&](std::uint32_t seed, bool hold) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    random_situation(rng);
    place(kOpponent, 0, Vec2::polar(2.2 + u(rng), 2.0 * sim::kPi * u(rng)), 0.0);
    const KickArea area(sp(), *mover().type);
    for (int cycle = 0; cycle < kCycles; ++cycle) {
      if (hold) {
        const HoldPlan plan = hold_ball(area, mover(), ball(), std::vector<Mover>{mover(kOpponent)});
        EXPECT_TRUE(plan.valid);
        if (plan.kick) sim().execute(kKicker, plan.command);
      } else {
        sim().execute(kKicker, agents::skills::kick_to(area, mover(), ball(), agents::skills::KickTarget::toward(0.0),
                                                       0.0).first);
      }
      const sim::Player& o = player(kOpponent);
      const double off = sim::normalize_angle((ball().pos - o.pos).th() - o.body);
      sim().execute(kOpponent, std::fabs(off) > sim::deg2rad(20.0) ? sim::Command::turn(sim::rad2deg(off) * 3.0)
                                                                     : sim::Command::dash(100.0));
      sim().step();
      if (kickable(kOpponent) || !kickable()) return cycle;
    }
    return kCycles;
  };
  int held = 0, stopped = 0, held_all = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const int h = kept_for(100 + static_cast<std::uint32_t>(trial), true);
    held += h;
    held_all += h == kCycles;
    stopped += kept_for(100 + static_cast<std::uint32_t>(trial), false);
  }
  std::printf("against a chasing opponent over %d cycles: held %.2f cycles on average (all %d in %d trials), "
              "stopped %.2f\n",
              kCycles, static_cast<double>(held) / kTrials, kCycles, held_all, static_cast<double>(stopped) / kTrials);
  EXPECT_GE(held, stopped + kTrials);
}

}  // namespace
}  // namespace ball_skills_test
