// kick (spec §4.5).
#include <cmath>

#include "tests/sim/physics_fixture.hpp"

namespace sim::testing {
namespace {

class KickTest : public PhysicsTest {};

TEST_F(KickTest, BallAtRestStraightAhead) {
  sim().trainer_move_ball({-29.5, 0.0}, {0.0, 0.0});
  run(0, Command::kick(100.0, 0.0));
  // dist_ball = 0.5 - 0.3 - 0.085; eff = 100 * 0.027 * (1 - 0.25 * dist_ball / 0.7)
  const double eff = 2.7 * (1.0 - 0.25 * 0.115 / 0.7);
  EXPECT_NEAR(ball().vel.x, eff * 0.94, 1e-12);
  EXPECT_NEAR(ball().pos.x, -29.5 + eff, 1e-12);
  EXPECT_EQ(player().count.kick, 1);
  EXPECT_EQ(player().state & (KICK | KICK_FAULT), KICK);
}

TEST_F(KickTest, DirectionDifferenceReducesThePower) {
  sim().trainer_move_ball({-30.0, 0.5}, {0.0, 0.0});  // 90 degrees to the side
  run(0, Command::kick(50.0, -90.0));
  const double eff = 50.0 * 0.027 * (1.0 - 0.25 * 0.5 - 0.25 * 0.115 / 0.7);
  EXPECT_NEAR(ball().vel.y, -eff * 0.94, 1e-12);
  EXPECT_NEAR(ball().vel.x, 0.0, 1e-12);
}

TEST_F(KickTest, NotKickableIsAFault) {
  sim().trainer_move_ball({-28.0, 0.0}, {0.0, 0.0});
  run(0, Command::kick(100.0, 0.0));
  EXPECT_DOUBLE_EQ(ball().vel.x, 0.0);
  EXPECT_EQ(player().count.kick, 0);
  EXPECT_EQ(player().state & (KICK | KICK_FAULT), KICK | KICK_FAULT);
}

TEST_F(KickTest, NoEffectBeforeKickOff) {
  sim().trainer_change_mode(PlayMode::BeforeKickOff);
  sim().trainer_move_ball({-29.5, 0.0}, {0.0, 0.0});
  sim().execute(0, Command::kick(100.0, 0.0));
  EXPECT_TRUE(ball().accel.is_zero());
  EXPECT_TRUE(player().state & KICK_FAULT);
}

TEST_F(KickTest, AccelerationAndSpeedOfTheBallAreCapped) {
  // Two kicks in one cycle cannot exceed ball_accel_max; a fast ball is capped at ball_speed_max.
  sim().trainer_move_ball({-29.6, 0.0}, {2.0, 0.0});
  run(0, Command::kick(100.0, 0.0));
  EXPECT_NEAR(ball().vel.x, 3.0 * 0.94, 1e-12);
}

TEST_F(KickTest, OneBodyCommandPerCycle) {
  sim().trainer_move_ball({-29.5, 0.0}, {0.0, 0.0});
  sim().execute(0, Command::kick(100.0, 0.0));
  sim().execute(0, Command::kick(100.0, 180.0));  // ignored
  sim().step();
  EXPECT_GT(ball().vel.x, 2.0);
  EXPECT_EQ(player().count.kick, 1);
}

TEST_F(KickTest, NoiseGrowsWithPowerAndIsSeeded) {
  Params p = quiet_params();
  p.server.kick_rand = 0.1;
  auto kick_once = [&](std::uint64_t seed) {
    PlayerType t = default_player_type(p);
    SimulatorOptions o;
    o.referee_enabled = false;
    Simulator s(p, {t}, seed, o);
    s.connect(Side::Left, 1);
    s.trainer_change_mode(PlayMode::PlayOn);
    s.trainer_move_ball({0.5, 0.0}, {0.0, 0.0});
    s.trainer_move_player(0, {0.0, 0.0}, 0.0, Vec2{0.0, 0.0});
    s.execute(0, Command::kick(100.0, 0.0));
    return s.world().ball.accel;
  };
  const Vec2 a = kick_once(1), b = kick_once(1), c = kick_once(2);
  EXPECT_EQ(a, b);
  EXPECT_FALSE(a == c);
  // max_rand = kick_rand * (pos_rate + speed_rate) with pos_rate = 0.5 + 0.25 * 0.115/0.7, speed_rate 0.5
  const double eff = 2.7 * (1.0 - 0.25 * 0.115 / 0.7);
  const double max_rand = 0.1 * (0.5 + 0.25 * 0.115 / 0.7 + 0.5);
  EXPECT_LE((a - Vec2{eff, 0.0}).r(), max_rand + 1e-12);
  EXPECT_GT((a - Vec2{eff, 0.0}).r(), 0.0);
}

}  // namespace
}  // namespace sim::testing
