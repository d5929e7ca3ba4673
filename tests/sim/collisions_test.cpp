// Collisions (spec §6.2).
#include "tests/sim/physics_fixture.hpp"

namespace sim::testing {
namespace {

class CollisionTest : public PhysicsTest {};

TEST_F(CollisionTest, OverlappingPlayersSeparateSymmetrically) {
  sim().connect(Side::Left, 2);
  place(1, {-10.0, 0.0}, 0.0, {0.5, 0.0});
  place(0, {-10.4, 0.0}, 0.0, {0.0, 0.0});  // overlapping by 0.2: separated at once
  EXPECT_NEAR(player(1).pos.x - player(0).pos.x, 0.6 + 2 * kEps, 1e-12);
  EXPECT_NEAR((player(0).pos.x + player(1).pos.x) / 2.0, -10.2, 1e-12);
  EXPECT_DOUBLE_EQ(player(1).vel.x, -0.05);  // v *= -0.1 once
  EXPECT_TRUE(player(0).state & PLAYER_COLLIDE);
  EXPECT_TRUE(player(1).collided_player);
}

TEST_F(CollisionTest, BallTouchSetsBothBitsAndBouncesBothObjects) {
  sim().trainer_move_ball({-29.7, 0.0}, {-0.2, 0.0});  // rolls into the player
  sim().step();
  EXPECT_EQ(player().state, STAND | BALL_COLLIDE | BALL_TO_PLAYER);  // 0x441
  EXPECT_GE((ball().pos - player().pos).r(), 0.385);
  // The ball's decayed velocity -0.188 is reversed and scaled by -0.1.
  EXPECT_NEAR(ball().vel.x, 0.0188, 1e-12);
}

TEST_F(CollisionTest, OutsidePlayOnOnlyThePlayerIsPushed) {
  sim().trainer_change_mode(PlayMode::KickOff_Left);
  sim().trainer_move_ball({-29.8, 0.0}, {0.0, 0.0});
  sim().collisions();
  EXPECT_EQ(ball().pos, Vec2(-29.8, 0.0));
  EXPECT_NEAR((ball().pos - player().pos).r(), 0.385 + kEps, 1e-12);
}

TEST_F(CollisionTest, FlagsAreClearedAfterTheStepIsRead) {
  sim().connect(Side::Left, 2);
  place(1, {-30.2, 0.0}, 0.0);
  EXPECT_TRUE(player(0).state & PLAYER_COLLIDE);
  sim().step();
  sim().step();
  EXPECT_FALSE(player(0).state & PLAYER_COLLIDE);
  EXPECT_FALSE(player(0).collided_player);
}

}  // namespace
}  // namespace sim::testing

namespace sim::testing {
namespace {

TEST_F(CollisionTest, OnlyTheHolderIgnoresAHeldBall) {
  sim().connect(Side::Left, 2, true);
  sim().trainer_change_mode(PlayMode::FreeKick_Left);
  place(1, {-45.0, 0.0}, 0.0);
  sim().trainer_move_ball({-44.615, 0.0}, {0.0, 0.0});
  world().ball_holder = 1;
  place(0, {-44.5, 0.0}, 180.0);  // overlaps the held ball
  EXPECT_TRUE(player(0).state & BALL_COLLIDE);
  EXPECT_FALSE(player(1).state & BALL_COLLIDE);
  EXPECT_NEAR((player(0).pos - ball().pos).r(), 0.385 + kEps, 1e-12);
  EXPECT_EQ(ball().pos, Vec2(-44.615, 0.0));  // outside play_on the ball stays put
}

}  // namespace
}  // namespace sim::testing
