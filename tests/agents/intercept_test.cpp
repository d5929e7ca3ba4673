#include "agents/chaser/intercept.hpp"

#include <gtest/gtest.h>

#include "chaser_fixture.hpp"

namespace {

using namespace chaser_test;
using agents::chaser::intercept;
using agents::chaser::predict_ball;
using agents::chaser::reach_cycles;

TEST(PredictBall, FollowsTheServerMotion) {
  // p += v; v *= decay, twice: 1 + 0.94 = 1.94.
  const Vec2 p = predict_ball({0.0, 0.0}, {1.0, -0.5}, 0.94, 2);
  EXPECT_DOUBLE_EQ(p.x, 1.94);
  EXPECT_DOUBLE_EQ(p.y, -0.97);
  EXPECT_EQ(predict_ball({3.0, 4.0}, {1.0, 1.0}, 0.94, 0), Vec2(3.0, 4.0));
}

class InterceptTest : public ChaserFixture {};

TEST_F(InterceptTest, ReachCountsATurnAndTheRun) {
  make();
  place(slot(Side::Left, 7), {0.0, 0.0}, 0.0);
  const auto& f = frame(slot(Side::Left, 7));
  const auto& me = f.me();
  const auto& sp = sim->params().server;
  // Straight ahead, 10.5 m beyond a reach of 0.5: ceil(10.5 / 1.0) + 1 cycles at top speed 1.0 (0.6 / 0.6).
  EXPECT_EQ(reach_cycles(me, {11.0, 0.0}, 0.5, sp), 12);
  // Behind: one turn more.
  EXPECT_EQ(reach_cycles(me, {-11.0, 0.0}, 0.5, sp), 13);
  EXPECT_EQ(reach_cycles(me, {0.3, 0.0}, 0.5, sp), 0);
}

TEST_F(InterceptTest, MeetsARollingBallEarlierThanItStops) {
  make();
  place(slot(Side::Left, 7), {0.0, 0.0}, 90.0);
  ball({-10.0, 5.0}, {1.5, 0.0});
  const auto& f = frame(slot(Side::Left, 7));
  const auto it = intercept(f, f.me());
  // The ball passes 5 m in front of the player. At cycle 7 it is at x = -10 + 25·(1 - 0.94^7)
  // = -1.21, 5.14 m away and 13.6 degrees off the body: one turn and ceil(5.14 - 0.868) + 1
  // = 6 cycles of running make 7. At cycle 6 (x = -2.25, 24 degrees off) it takes 7 > 6.
  EXPECT_EQ(it.cycles, 7);
  EXPECT_EQ(it.point.y, 5.0);
  EXPECT_EQ(it.point, predict_ball({-10.0, 5.0}, {1.5, 0.0}, 0.94, it.cycles));
}

}  // namespace
