// turn and turn_neck (spec §4.2, §4.3).
#include "tests/sim/physics_fixture.hpp"

namespace sim::testing {
namespace {

class TurnTest : public PhysicsTest {};

TEST_F(TurnTest, TurnAtRestAndItsClamp) {
  run(0, Command::turn(90.0));
  EXPECT_NEAR(player().body, kPi / 2, 1e-15);
  EXPECT_EQ(player().count.turn, 1);
  run(0, Command::turn(250.0));  // clamped to 180
  EXPECT_NEAR(player().body, -kPi / 2, 1e-15);
}

TEST_F(TurnTest, InertiaWhileMoving) {
  place(0, {-30.0, 0.0}, 0.0, {1.0, 0.0});
  run(0, Command::turn(90.0));
  // moment / (1 + inertia_moment * |v|) = 90 / 6
  EXPECT_NEAR(player().body, deg2rad(15.0), 1e-15);
}

TEST_F(TurnTest, PendingUntilTheStep) {
  sim().execute(0, Command::turn(60.0));
  EXPECT_DOUBLE_EQ(player().body, 0.0);
  EXPECT_NEAR(player().body_pending, deg2rad(60.0), 1e-15);
  sim().step();
  EXPECT_NEAR(player().body, deg2rad(60.0), 1e-15);
}

TEST_F(TurnTest, RightPlayersStartWithPendingZero) {
  // Q1: only the committed body angle is pi at connection.
  sim().connect(Side::Right, 1);
  const Player& r = sim().world().player(Side::Right, 1);
  EXPECT_DOUBLE_EQ(r.body, kPi);
  sim().step();
  EXPECT_DOUBLE_EQ(r.body, 0.0);
}

TEST_F(TurnTest, NeckIsClampedAndOncePerCycle) {
  sim().execute(0, Command::turn_neck(120.0));
  sim().execute(0, Command::turn_neck(-30.0));  // ignored: one turn_neck per cycle
  sim().step();
  EXPECT_NEAR(player().neck, kPi / 2, 1e-15);
  EXPECT_EQ(player().count.turn_neck, 1);
  run(0, Command::turn_neck(-200.0));  // moment clamped to -180, angle to -90
  EXPECT_NEAR(player().neck, -kPi / 2, 1e-15);
}

TEST_F(TurnTest, TurnNeckDoesNotUseTheBodyCommand) {
  sim().execute(0, Command::turn_neck(30.0));
  run(0, Command::turn(30.0));
  EXPECT_NEAR(player().body, deg2rad(30.0), 1e-15);
  EXPECT_NEAR(player().neck, deg2rad(30.0), 1e-15);
}

}  // namespace
}  // namespace sim::testing
