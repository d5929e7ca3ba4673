// Goal-post bounces (spec §6.3, Q9): the example of the reference traces.
#include "tests/sim/physics_fixture.hpp"

namespace sim::testing {
namespace {

class GoalPostTest : public PhysicsTest {};

TEST_F(GoalPostTest, HeadOnBallBounceFromTheTraces) {
  sim().trainer_move_ball({50.6472, 7.07}, {1.661168, 0.0});
  sim().step();
  // Hit at x = 52.44 - 0.145 = 52.295, then back by the remaining 0.013368.
  EXPECT_NEAR(ball().pos.x, 52.281632, 1e-9);
  // Q9: the nudge EPS * (cos 180, sin 180) with 180 in radians leaves the line by -8e-11.
  EXPECT_NEAR(ball().pos.y - 7.07, 1e-10 * std::sin(180.0), 1e-12);
  EXPECT_NEAR(ball().vel.x, -1.661168 * 0.94, 1e-12);
}

TEST_F(GoalPostTest, GlancingBounceKeepsTheTangentialComponent) {
  sim().trainer_move_ball({51.0, 7.0}, {2.0, 0.0});
  sim().step();
  EXPECT_LT(ball().vel.x, 0.0);
  EXPECT_LT(ball().vel.y, 0.0);  // deflected away from the post centre at y = 7.07
  EXPECT_NEAR(ball().vel.r(), 2.0 * 0.94, 1e-9);
}

TEST_F(GoalPostTest, PlayersBounceAndReportIt) {
  place(0, {51.4, -7.07}, 0.0, {1.0, 0.0});
  sim().step();
  EXPECT_LT(player().vel.x, 0.0);
  EXPECT_TRUE(player().state & POST_COLLIDE);
  EXPECT_TRUE(player().collided_post);
}

TEST_F(GoalPostTest, BallThroughTheGoalMouthIsUntouched) {
  sim().trainer_move_ball({51.5, 0.0}, {2.0, 0.0});
  sim().step();
  EXPECT_NEAR(ball().pos.x, 53.5, 1e-12);
}

}  // namespace
}  // namespace sim::testing
