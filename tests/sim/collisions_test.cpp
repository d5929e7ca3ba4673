// Collisions (spec §6.2).
#include <algorithm>
#include <cmath>

#include "sim/conf_number.hpp"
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

TEST_F(CollisionTest, PlayersOnTheSameSpotPartAtARandomAngleAndItsOpposite) {
  // rcss: a at mid + polar(len, ang), b at mid + polar(len, normalize_angle(ang + pi)), the
  // angle the physics stream's next drand(-pi, pi); not b = mid - (a - mid), which differs in
  // the last bits.
  sim().connect(Side::Left, 2);
  const double len = (0.3 + 0.3) / 2.0 + kEps;
  for (int k = 0; k < 40; ++k) {
    const Vec2 mid{-30.0 + k, 0.5 * k};
    place(0, mid, 0.0);
    place(1, {-20.0, 7.0}, 0.0);
    Rng stream = sim().rng();
    place(1, mid, 0.0);  // onto player 0
    const double ang = stream.drand(-kPi, kPi);
    EXPECT_EQ(player(0).pos, mid + Vec2::polar(len, ang)) << k;
    EXPECT_EQ(player(1).pos, mid + Vec2::polar(len, normalize_angle(ang + kPi))) << k;
  }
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

// Sustained contact at an angle (spec §6.2). l1 dashes (power 100, body 20 deg) from 4.5 m into
// a standing l2 along the 20 deg line and keeps pushing it. Off the axes this contact is
// unstable: an error of one unit in the last place grows about 26 times a cycle (1e-16 at
// the first contact, 1e-8 seven cycles later; on the x axis it stays at 1e-16). So the
// replay is exact only with the server's own parameter values: an rcssserver that has read
// its server.conf holds player_size = 3 * 0.1 = 0.30000000000000004 (sim/conf_number.hpp).
// The expected states come from rcss's formulas written out here on their own: the two-leg
// dash (each leg at power 100, the mean of the two leg velocities), the speed cap, decay,
// and the separation about the midpoint to (sa + sb)/2 + EPS.
namespace sim::testing {
namespace {

struct ContactModel {
  double size;
  Vec2 a, b, va, vb;
  static double r(Vec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }
  static Vec2 normalize(Vec2 v, double l) {
    const double k = l / std::max(r(v), kEps);
    return {v.x * k, v.y * k};
  }
  bool cycle(double body, const PlayerType& t) {
    const double edp = std::fabs(1.0 * 100.0 * 1.0 * t.dash_power_rate);
    const Vec2 leg{edp * std::cos(body), edp * std::sin(body)};
    const Vec2 vl{va.x + leg.x, va.y + leg.y};
    const Vec2 mean{(vl.x + vl.x) / 2.0, (vl.y + vl.y) / 2.0};
    const Vec2 accel{mean.x - va.x, mean.y - va.y};
    va = {va.x + accel.x, va.y + accel.y};
    const double s = r(va);
    if (s > t.player_speed_max) va = {va.x * (t.player_speed_max / s), va.y * (t.player_speed_max / s)};
    a = {a.x + va.x, a.y + va.y};
    b = {b.x + vb.x, b.y + vb.y};
    va = {va.x * t.player_decay, va.y * t.player_decay};
    vb = {vb.x * t.player_decay, vb.y * t.player_decay};
    bool hit = false;
    for (int pass = 0; pass < 10; ++pass) {
      const Vec2 d{a.x - b.x, a.y - b.y};
      if (d.x * d.x + d.y * d.y >= std::pow(size + size, 2)) break;
      hit = true;
      const Vec2 mid{(a.x + b.x) / 2.0, (a.y + b.y) / 2.0};
      const double len = (size + size) / 2.0 + kEps;
      const Vec2 oa = normalize({a.x - mid.x, a.y - mid.y}, len);
      const Vec2 ob = normalize({b.x - mid.x, b.y - mid.y}, len);
      a = {mid.x + oa.x, mid.y + oa.y};
      b = {mid.x + ob.x, mid.y + ob.y};
    }
    if (hit) {
      va = {va.x * -0.1, va.y * -0.1};
      vb = {vb.x * -0.1, vb.y * -0.1};
    }
    return hit;
  }
};

/// The dash line of the off-axis contact.
const double kContactBody = 20.0 * (kPi / 180.0);

/// l1 (slot 0) 4.5 m behind a standing l2 (slot 1, connected here) along the 20° line; the
/// model of `size` starts from the same places.
ContactModel place_for_contact(Simulator& s, double size) {
  s.connect(Side::Left, 2);
  const Vec2 l2{0.0, 10.0};
  const Vec2 l1{l2.x - 4.5 * std::cos(kContactBody), l2.y - 4.5 * std::sin(kContactBody)};
  s.trainer_move_player(1, l2, 90.0, {});
  s.trainer_move_player(0, l1, 20.0, {});
  return ContactModel{size, l1, l2, {0.0, 0.0}, {0.0, 0.0}};
}

class OffAxisContactTest : public PhysicsTest {
 protected:
  OffAxisContactTest() : PhysicsTest(as_read_from_conf(quiet_params())) {}
};

TEST_F(OffAxisContactTest, SustainedContactAt20DegreesIsExact) {
  const PlayerType& t = sim().type_of(player());
  ASSERT_EQ(t.player_size, 3 * 0.1);  // as the server's conf reader holds 0.3
  const double body = kContactBody;
  ContactModel m = place_for_contact(sim(), t.player_size);
  int contacts = 0;
  for (int c = 0; c < 14; ++c) {
    sim().execute(0, Command::dash(100.0));
    sim().step();
    const bool hit = m.cycle(body, t);
    contacts += hit ? 1 : 0;
    EXPECT_EQ(hit, player(0).collided_player) << "cycle " << c;
    EXPECT_EQ(player(0).pos.x, m.a.x) << "cycle " << c;
    EXPECT_EQ(player(0).pos.y, m.a.y) << "cycle " << c;
    EXPECT_EQ(player(1).pos.x, m.b.x) << "cycle " << c;
    EXPECT_EQ(player(1).pos.y, m.b.y) << "cycle " << c;
    EXPECT_EQ(player(0).vel.x, m.va.x) << "cycle " << c;
    EXPECT_EQ(player(0).vel.y, m.va.y) << "cycle " << c;
  }
  EXPECT_EQ(contacts, 10);  // contact from the fifth cycle on
}

// The same run with player_size 0.3, the nearest double, drifts off the model: the property
// the exact test above depends on.
TEST_F(CollisionTest, OffAxisContactAmplifiesOneUlpOfSize) {
  const PlayerType& t = sim().type_of(player());
  ASSERT_EQ(t.player_size, 0.3);
  const double body = kContactBody;
  ContactModel m = place_for_contact(sim(), 3 * 0.1);
  double first = 0.0, last = 0.0;
  for (int c = 0; c < 12; ++c) {
    sim().execute(0, Command::dash(100.0));
    sim().step();
    m.cycle(body, t);
    const double err = std::max(std::fabs(player(0).pos.x - m.a.x), std::fabs(player(0).pos.y - m.a.y));
    if (c == 4) first = err;  // the first contact
    last = err;
  }
  EXPECT_GT(first, 0.0);
  EXPECT_LT(first, 1e-15);
  EXPECT_GT(last, 1e-9);  // seven cycles of contact later
}

}  // namespace
}  // namespace sim::testing
