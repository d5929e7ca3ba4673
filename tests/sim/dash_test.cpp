// dash: the two-leg model, its clamps, costs and quirks (spec §4.1, Q2-Q4).
#include <cmath>

#include "tests/sim/physics_fixture.hpp"

namespace sim::testing {
namespace {

class DashTest : public PhysicsTest {};

TEST_F(DashTest, FullForwardDashFromRest) {
  run(0, Command::dash(100.0));
  // accel = effort * 100 * 0.006 = 0.6; moved 0.6, then decayed by 0.4.
  EXPECT_DOUBLE_EQ(player().pos.x, -30.0 + 0.6);
  EXPECT_DOUBLE_EQ(player().vel.x, 0.6 * 0.4);
  // Observed on the real server: 8000 - 100 + 45 and 130600 - 45.
  EXPECT_DOUBLE_EQ(player().stamina, 7945.0);
  EXPECT_DOUBLE_EQ(player().capacity, 130555.0);
  EXPECT_EQ(player().count.dash, 1);
}

TEST_F(DashTest, NegativePowerIsClampedToZeroButCounted) {
  run(0, Command::dash(-100.0));
  EXPECT_DOUBLE_EQ(player().pos.x, -30.0);
  EXPECT_DOUBLE_EQ(player().stamina, 8000.0);
  EXPECT_EQ(player().count.dash, 1);
}

TEST_F(DashTest, DirectionRates) {
  // Side dash: rate 0.4; back dash: rate 0.7.
  run(0, Command::dash(100.0, 90.0));
  EXPECT_NEAR(player().pos.y, 0.6 * 0.4, 1e-15);
  EXPECT_NEAR(player().pos.x, -30.0, 1e-15);
  place(0, {-30.0, 0.0}, 0.0);
  run(0, Command::dash(100.0, 180.0));
  EXPECT_NEAR(player().pos.x, -30.0 - 0.6 * 0.7, 1e-15);
  place(0, {-30.0, 0.0}, 0.0);
  run(0, Command::dash(100.0, 45.0));
  const double rate45 = 0.4 + 0.6 * 0.5;
  EXPECT_NEAR(player().pos.x, -30.0 + 0.6 * rate45 * std::cos(kPi / 4), 1e-15);
}

TEST_F(DashTest, DirectionIsSteppedAndClamped) {
  run(0, Command::dash(100.0, 44.6));  // rounds to 45 with dash_angle_step 1
  const double rate45 = 0.4 + 0.6 * 0.5;
  EXPECT_NEAR(player().pos.y, 0.6 * rate45 * std::sin(kPi / 4), 1e-15);
}

TEST_F(DashTest, UnequalLegsTurnTheBody) {
  // Observed: (dash (l 100 0) (r 50 0)) turns about 28.6 degrees (omega = 0.5 rad).
  run(0, Command::dash_legs({true, 100.0, 0.0}, {true, 50.0, 0.0}));
  // omega = (v_l - v_r) . u / (2 player_size), written before the step commits the angles.
  EXPECT_NEAR(player().body, (0.6 - 0.3) / (2 * 0.3), 1e-12);
  EXPECT_NEAR(player().pos.x, -30.0 + 0.45, 1e-12);
}

TEST_F(DashTest, RightLegOnlyNeverRotatesLeftLegOnlyDoes) {
  run(0, Command::dash_legs({}, {true, 100.0, 0.0}));
  EXPECT_DOUBLE_EQ(player().body, 0.0);
  place(0, {-30.0, 0.0}, 0.0);
  run(0, Command::dash_legs({true, 100.0, 0.0}, {}));
  // v_l - v_r along the body = 0.6 (the right leg adds nothing): omega = 0.6 / 0.6 = 1 rad.
  EXPECT_NEAR(player().body, 1.0, 1e-12);
}

TEST_F(DashTest, ShortStaminaScalesTheLegsUnequally) {
  player().stamina = 20.0;  // with extra_stamina 50 the dash may use 70 of the 100 it needs
  run(0, Command::dash(100.0));
  const double cl = 70.0 * 50.0 / 100.0;
  const double cr = 70.0 * 50.0 / (cl + 50.0);
  // Each leg's power is 2 * its share; the mean acceleration is along the body.
  EXPECT_NEAR(player().pos.x, -30.0 + (2 * cl + 2 * cr) * 0.006 / 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(player().stamina, 0.0 + 0.998 * 45.0);  // floored at 0, then recovered
  EXPECT_GT(std::fabs(player().body), 1e-3);  // Q3: the body turned
}

TEST_F(DashTest, ClassicDashRespectsTheOneBodyCommandRule) {
  sim().execute(0, Command::turn(90.0));
  run(0, Command::dash(100.0));
  EXPECT_EQ(player().count.dash, 0);
  EXPECT_DOUBLE_EQ(player().pos.x, -30.0);
}

TEST_F(DashTest, BipedalDashBypassesCommandDone) {
  // Q2: after a (failed) kick the bipedal form is still accepted.
  sim().execute(0, Command::kick(100.0, 0.0));
  run(0, Command::dash_legs({true, 100.0, 0.0}, {true, 100.0, 0.0}));
  EXPECT_EQ(player().count.dash, 1);
  EXPECT_DOUBLE_EQ(player().pos.x, -30.0 + 0.6);
}

TEST_F(DashTest, SpeedIsCappedOnlyWhenAccelerating) {
  // A trainer-set velocity above the cap keeps decaying undisturbed (Q5)...
  place(0, {-30.0, 0.0}, 0.0, {2.0, 0.0});
  sim().step();
  EXPECT_DOUBLE_EQ(player().vel.x, 2.0 * 0.4);
  // ...but a dash caps the speed at player_speed_max.
  place(0, {-30.0, 0.0}, 0.0, {2.0, 0.0});
  run(0, Command::dash(100.0));
  EXPECT_DOUBLE_EQ(player().vel.x, 1.05 * 0.4);
}

TEST_F(DashTest, AccelerationIsCapped) {
  Params p = quiet_params();
  p.server.player_accel_max = 0.5;
  PlayerType t = default_player_type(p);
  SimulatorOptions o;
  o.referee_enabled = false;
  Simulator s(p, {t}, 1, o);
  s.connect(Side::Left, 1);
  s.trainer_change_mode(PlayMode::PlayOn);
  s.trainer_move_player(0, {0.0, 10.0}, 0.0, Vec2{0.0, 0.0});
  s.execute(0, Command::dash(100.0));
  s.step();
  EXPECT_DOUBLE_EQ(s.world().players[0].vel.x, 0.5 * 0.4);
}

}  // namespace
}  // namespace sim::testing
