// Clear (agents/skills/clear): the direction whose first opponent interception is latest,
// with the plain estimate and with a replacement estimate, and the kick it sends.
#include "agents/skills/clear.hpp"

#include <cmath>
#include <vector>

#include "tests/agents/ball_skills_fixture.hpp"

namespace ball_skills_test {
namespace {

using agents::skills::clear_ball;
using agents::skills::ClearPlan;
using agents::skills::first_reach_cycle;
using agents::skills::KickArea;
using agents::skills::Mover;

class ClearTest : public SkillsFixture {
 protected:
  /// Opponents 12 m from the origin in the given directions (degrees).
  std::vector<Mover> opponents_at(std::initializer_list<double> dirs_deg) const {
    std::vector<Mover> out;
    for (double d : dirs_deg) {
      Mover m;
      m.type = &sim_->types()[0];
      m.pos = Vec2::polar(12.0, sim::deg2rad(d));
      out.push_back(m);
    }
    return out;
  }
};

TEST_F(ClearTest, ClearsIntoTheGapBetweenOpponents) {
  place(kKicker, 0, {0.0, 0.0}, 0.0);
  put_ball({0.6, 0.0});
  // Opponents 12 m away from -80 to 10 degrees; the side from 10 to 90 degrees is open.
  const auto opp = opponents_at({-80.0, -50.0, -20.0, 10.0});
  const ClearPlan plan = clear_ball(KickArea(sp(), *mover().type), mover(), ball(), opp, 0.0, sim::deg2rad(90.0));
  ASSERT_GT(plan.kick.kicks, 0);
  EXPECT_GE(sim::rad2deg(plan.dir), 40.0);
  // No direction tried does better by the same estimate.
  for (int k = -9; k <= 9; ++k) {
    const double d = sim::deg2rad(10.0 * k);
    const auto one = clear_ball(KickArea(sp(), *mover().type), mover(), ball(), opp, d, 0.0, 1);
    EXPECT_LE(one.free_cycles(), plan.free_cycles());
  }
}

TEST_F(ClearTest, TheKickLeavesInTheChosenDirection) {
  place(kKicker, 0, {-30.0, 5.0}, 30.0);
  put_ball({-29.4, 5.2});
  std::vector<Mover> opp = opponents_at({0.0, 60.0});
  for (Mover& m : opp) m.pos += Vec2{-30.0, 5.0};
  const KickArea area(sp(), *mover().type);
  ClearPlan plan = clear_ball(area, mover(), ball(), opp, 0.0, sim::deg2rad(90.0));
  ASSERT_GT(plan.kick.kicks, 0);
  const int kicks = plan.kick.kicks;
  const double dir = plan.dir;
  for (int k = 0; k < kicks; ++k) {
    const auto next = agents::skills::kick_to(area, mover(), ball(), agents::skills::KickTarget::toward(dir),
                                              sp().ball_speed_max, opp, kicks - k);
    EXPECT_EQ(next.kicks, kicks - k);
    run(kKicker, next.first);
  }
  const Vec2 v = sim().world().ball.vel / sp().ball_decay;
  EXPECT_NEAR(sim::normalize_angle(v.th() - dir), 0.0, sim::deg2rad(1.0));
  EXPECT_NEAR(v.r(), plan.kick.speed, 0.02 * plan.kick.speed);
}

TEST_F(ClearTest, APlainEstimateCountsTheRunAndTheDelay) {
  Mover o;
  o.type = &sim().types()[0];
  o.pos = {10.0, 0.0};
  // A ball rolling straight at the opponent is had sooner than one rolling past it.
  const int at = first_reach_cycle(sp(), o, {0.0, 0.0}, {2.0, 0.0}, 0, 50);
  const int past = first_reach_cycle(sp(), o, {0.0, 0.0}, Vec2::polar(2.0, sim::deg2rad(45.0)), 0, 50);
  EXPECT_LT(at, past);
  // Kicked later, the same ball is had no later.
  EXPECT_LE(first_reach_cycle(sp(), o, {0.0, 0.0}, Vec2::polar(2.0, sim::deg2rad(45.0)), 2, 50), past);
}

TEST_F(ClearTest, AGivenEstimateReplacesThePlainOne) {
  place(kKicker, 0, {0.0, 0.0}, 0.0);
  put_ball({0.6, 0.0});
  const auto opp = opponents_at({60.0});
  // An estimate by which only balls toward -30 degrees stay free.
  const auto only_minus_30 = [](const Mover&, Vec2, Vec2 vel, int, int max_cycles) {
    return std::fabs(sim::rad2deg(vel.th()) + 30.0) < 3.0 ? max_cycles + 1 : 1;
  };
  const ClearPlan plan =
      clear_ball(KickArea(sp(), *mover().type), mover(), ball(), opp, 0.0, sim::deg2rad(90.0), 37, only_minus_30);
  EXPECT_NEAR(sim::rad2deg(plan.dir), -30.0, 1e-9);
}

}  // namespace
}  // namespace ball_skills_test
