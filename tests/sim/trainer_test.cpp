// The trainer's (offline coach's) moves (spec rcss-protocol §6.3).
#include <cmath>

#include "sim/perceive.hpp"
#include "tests/sim/physics_fixture.hpp"

namespace sim::testing {
namespace {

class TrainerMoveTest : public PhysicsTest {};

TEST_F(TrainerMoveTest, BodyAngleIsClampedNotNormalised) {
  // Recorded on rcssserver 19.0.0 (a trace outside the project): (move (player Right 2) -35 -2
  // 185 0 0) left body 180, so that (kick 100 0) sent the ball along -x; normalising would
  // give -175.
  place(0, {-35.0, -2.0}, 185.0);
  EXPECT_EQ(player().body, kPi);
  EXPECT_EQ(player().body_pending, kPi);
  place(0, {-35.0, -2.0}, -270.0);
  EXPECT_EQ(player().body, -kPi);
  place(0, {-35.0, -2.0}, 179.5);
  EXPECT_EQ(player().body, deg2rad(179.5));  // inside the bounds: as given
  place(0, {-35.0, -2.0}, -180.0);
  EXPECT_EQ(player().body, -kPi);
}

TEST_F(TrainerMoveTest, ClampedBodyKicksAlongMinusX) {
  place(0, {-35.0, -2.0}, 185.0);
  sim().trainer_move_ball({-35.5, -2.0}, {0.0, 0.0});
  run(0, Command::kick(100.0, 0.0));
  EXPECT_LT(ball().vel.x, -1.0);
  EXPECT_LE(std::fabs(ball().vel.y), 1e-15 * std::fabs(ball().vel.x));  // only sin(pi)'s rounding
  const SenseBody s = make_sense_body(sim(), 0);
  EXPECT_EQ(s.speed_dir, -180);  // rcss: (speed 0 -180)
}

TEST_F(TrainerMoveTest, BoundsAreTheMomentParameters) {
  Params p = quiet_params();
  p.server.maxmoment = 90.0;
  p.server.minmoment = -45.0;
  SimulatorOptions options;
  options.referee_enabled = false;
  Simulator s(p, std::vector<PlayerType>{default_player_type(p)}, 7, options);
  s.connect(Side::Left, 1, false);
  s.trainer_move_player(0, {0.0, 0.0}, 120.0, std::nullopt);
  EXPECT_EQ(s.world().at(0).body, deg2rad(90.0));
  s.trainer_move_player(0, {0.0, 0.0}, -120.0, std::nullopt);
  EXPECT_EQ(s.world().at(0).body, deg2rad(-45.0));
}

}  // namespace
}  // namespace sim::testing
