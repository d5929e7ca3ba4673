#include "agents/chaser/body_control.hpp"

#include <gtest/gtest.h>

#include "chaser_fixture.hpp"

namespace {

using namespace chaser_test;
using agents::chaser::ball_speed_for;
using agents::chaser::dash_power_budget;
using agents::chaser::face;
using agents::chaser::go_to;
using agents::chaser::kick_to_velocity;

class BodyControlTest : public ChaserFixture {
 protected:
  void SetUp() override {
    make(PlayMode::PlayOn);
    // Clear the centre, where the ball and both number 10s stand at kick-off.
    ball({0.0, 30.0});
    place(slot(Side::Left, 10), {-20.0, 30.0});
    place(slot(Side::Right, 10), {20.0, 30.0});
  }
  int kicker = slot(Side::Left, 10);
};

TEST_F(BodyControlTest, KickGivesTheWantedVelocity) {
  place(kicker, {0.0, 0.0}, 0.0);
  ball({0.5, 0.2});
  const auto& f = frame(kicker);
  const Vec2 wanted{1.5, 0.5};
  const sim::Command k = kick_to_velocity(f, f.me(), wanted);
  ASSERT_EQ(k.type, sim::CommandType::Kick);
  sim->execute(kicker, k);
  sim->step();
  changed();
  // Noise off: the ball leaves with exactly `wanted`, decayed once by the step.
  EXPECT_NEAR(w().ball.vel.x, wanted.x * 0.94, 1e-12);
  EXPECT_NEAR(w().ball.vel.y, wanted.y * 0.94, 1e-12);
}

TEST_F(BodyControlTest, KickOnTheRightSideUsesTheMirroredFrame) {
  const int r = slot(Side::Right, 10);
  place(r, {0.0, 0.0}, 180.0);
  ball({-0.5, 0.2});
  const auto& f = frame(r);
  // Own frame: the right team attacks +x there, which is -x in the global frame.
  sim->execute(r, kick_to_velocity(f, f.me(), {1.0, 0.0}));
  sim->step();
  EXPECT_NEAR(w().ball.vel.x, -0.94, 1e-12);
  EXPECT_NEAR(w().ball.vel.y, 0.0, 1e-12);
}

TEST_F(BodyControlTest, TooHardAKickStillGoesTheWantedWay) {
  place(kicker, {0.0, 0.0}, 0.0);
  ball({0.6, 0.0}, {0.0, -1.0});
  const auto& f = frame(kicker);
  const sim::Command k = kick_to_velocity(f, f.me(), {3.0, 0.0});
  EXPECT_DOUBLE_EQ(k.a, 100.0);
  sim->execute(kicker, k);
  sim->step();
  changed();
  // The sideways motion is cancelled and the rest of the kick goes along +x.
  EXPECT_NEAR(w().ball.vel.y, 0.0, 1e-12);
  EXPECT_GT(w().ball.vel.x, 1.0);
}

TEST_F(BodyControlTest, FaceTurnsOntoTheTargetDespiteInertia) {
  place(kicker, {0.0, 0.0}, 0.0, {0.5, 0.0});
  const auto& f = frame(kicker);
  // From pos + vel = (0.5, 0), the target lies 20 degrees off the body.
  const Vec2 target = Vec2{0.5, 0.0} + Vec2::polar(10.0, sim::deg2rad(20.0));
  const auto turn = face(f.me(), target, sim::deg2rad(1.0));
  ASSERT_TRUE(turn.has_value());
  EXPECT_NEAR(turn->a, 20.0 * (1.0 + 5.0 * 0.5), 1e-9);
  sim->execute(kicker, *turn);
  sim->step();
  changed();
  EXPECT_NEAR(sim::rad2deg(pl(kicker).body), 20.0, 1e-9);
  EXPECT_FALSE(face(f.me(), Vec2{10.5, 0.0}, sim::deg2rad(1.0)).has_value());
}

TEST_F(BodyControlTest, GoToDashesTurnsOrStops) {
  place(kicker, {0.0, 0.0}, 0.0);
  const auto& f = frame(kicker);
  const auto ahead = go_to(f.me(), {20.0, 0.0}, 1.0, 80.0);
  ASSERT_TRUE(ahead.has_value());
  EXPECT_EQ(ahead->type, sim::CommandType::Dash);
  EXPECT_DOUBLE_EQ(ahead->left.power, 80.0);
  const auto behind = go_to(f.me(), {-20.0, 0.0}, 1.0, 80.0);
  ASSERT_TRUE(behind.has_value());
  EXPECT_EQ(behind->type, sim::CommandType::Turn);
  EXPECT_FALSE(go_to(f.me(), {0.5, 0.5}, 1.0, 80.0).has_value());
}

TEST_F(BodyControlTest, DashesAreThrottledNearTheStaminaReserve) {
  EXPECT_DOUBLE_EQ(dash_power_budget(frame(kicker).me(), 100.0), 100.0);
  pl(kicker).stamina = 2850.0;  // 2850 - 100 < 2800: only what recovers per cycle
  changed();
  const auto& f = frame(kicker);
  EXPECT_DOUBLE_EQ(dash_power_budget(f.me(), 100.0), 45.0);
  EXPECT_DOUBLE_EQ(dash_power_budget(f.me(), 40.0), 40.0);
}

TEST(BallSpeed, TravelsTheDistanceAndArrivesAtTheEndSpeed) {
  const double v0 = ball_speed_for(20.0, 0.5, 0.94);
  EXPECT_NEAR(v0, 1.7, 1e-12);
  // Sum of v0·0.94^k while the speed is above 0.5: (v0 - 0.5)/(1 - 0.94) = 20.
  EXPECT_NEAR((v0 - 0.5) / (1.0 - 0.94), 20.0, 1e-12);
}

}  // namespace
