// The belief's uncertainty: the variance of the ball and of every other player grows while
// they are unseen, as the rcss motion (and what a player could run) allows, and a see sets
// it back to what the see's quantization leaves; unnamed sightings keep their tracks.
#include <gtest/gtest.h>

#include <cmath>

#include "agents/world_model/motion_variance.hpp"
#include "agents/world_model/player_belief.hpp"
#include "agents/world_model/world_model.hpp"
#include "chaser_fixture.hpp"

namespace {

using namespace chaser_test;
namespace wm = agents::world_model;

TEST(MotionVariance, AStepMovesTheVelocitysSpreadIntoThePosition) {
  wm::MotionVariance v{0.01, 0.04, 0.0};
  v.step(0.5, 0.0);
  // p += v: 0.01 + 0.04; cov = 0.04, then the decay: cov 0.02, vel 0.01.
  EXPECT_NEAR(v.pos, 0.05, 1e-12);
  EXPECT_NEAR(v.cov, 0.02, 1e-12);
  EXPECT_NEAR(v.vel, 0.01, 1e-12);
  v.step(0.5, 0.0);
  EXPECT_NEAR(v.pos, 0.05 + 2 * 0.02 + 0.01, 1e-12);
  // A cap on the velocity's variance.
  wm::MotionVariance c{0.0, 10.0, 0.0};
  c.step(1.0, 0.0, 2.0);
  EXPECT_NEAR(c.pos, 2.0, 1e-12);
  EXPECT_NEAR(c.vel, 2.0, 1e-12);
  // rcss motion noise: a radius uniform in [0, rand·|v|]: E[r²]/2 = (rand·|v|)²/6.
  EXPECT_NEAR(wm::motion_noise_variance(0.05, 2.0), 0.01 / 6.0, 1e-15);
}

TEST(BallBelief, VarianceGrowsWhileUnseenAndASeeSetsItToItsQuantization) {
  wm::BallBelief b;
  sim::SeenObject seen;
  seen.kind = sim::SeenKind::Ball;
  seen.dist = 20.0;
  seen.dir = 10;
  seen.has_change = true;
  seen.dist_change = 0.4;
  seen.dir_change = 0.5;
  const wm::Pose self{{0.0, 0.0}, 0.0};
  b.observe(seen, self, {}, 0.1, 0.94, 0.01, 0.0);
  // At 20 m the log step leaves about ±1 m (the radial spread dominates), own variance added.
  const double seen_var = b.var.pos;
  EXPECT_GT(seen_var, 0.01);
  EXPECT_LT(seen_var, 0.5);
  EXPECT_GT(b.var.vel, 0.0);
  EXPECT_LT(b.var.vel, 0.05);
  double last = seen_var;
  for (int c = 0; c < 10; ++c) {
    b.predict(0.94, 0.05, 3.0);
    EXPECT_GT(b.var.pos, last) << c;
    EXPECT_LE(b.var.vel, wm::max_velocity_variance(3.0));
    last = b.var.pos;
  }
  // Seen again where predicted: the variance is back near the see's own.
  seen.dist = sim::quantize((b.pos - self.pos).r(), 0.1);
  seen.dir = static_cast<int>(std::lround(sim::rad2deg(b.pos.th())));
  b.observe(seen, self, {}, 0.1, 0.94, 0.01, 0.0);
  EXPECT_LT(b.var.pos, 2.0 * seen_var);
  EXPECT_LT(b.var.pos, last);
  EXPECT_EQ(b.seen_age, 0);
}

TEST(PlayerBelief, AnUnseenPlayersSpreadGrowsAtMostAsFastAsItCanRun) {
  wm::PlayerBelief p;
  sim::SeenObject seen;
  seen.kind = sim::SeenKind::Player;
  seen.dist = 10.0;
  seen.dir = 0;
  wm::observe(p, seen, wm::Pose{{0.0, 0.0}, 0.0}, {}, 0.1, 0.0, 0.0, 0.0);
  EXPECT_LT(p.pos_sigma(), 0.4);
  const wm::PlayerMotion m{0.4, 0.6, 1.05, 0.1};
  double last = p.var.pos;
  for (int c = 1; c <= 20; ++c) {
    wm::predict(p, m);
    EXPECT_GT(p.var.pos, last);
    // No faster than running flat out the whole time, in each coordinate.
    EXPECT_LE(p.pos_sigma(), 0.4 + m.speed_max * c) << c;
    last = p.var.pos;
  }
  // After 20 cycles it may be metres away.
  EXPECT_GT(p.pos_sigma(), 3.0);
}

class UncertaintyTest : public ChaserFixture {
 protected:
  void SetUp() override { params = quiet_params(false); }
  // One cycle of one watching player: it updates on its percept, then the world steps.
  void watch(wm::WorldModel& model, int s) {
    model.update(input(s));
    sim->step();
    changed();
  }
};

TEST_F(UncertaintyTest, OpponentAndBallVarianceGrowWhileUnseenAndShrinkWhenSeen) {
  make(PlayMode::PlayOn);
  const int s = slot(Side::Left, 6);
  const int opp = slot(Side::Right, 9);
  place(s, {-20.0, 0.0}, 0.0);
  place(opp, {-8.0, 2.0}, 180.0);
  ball({-12.0, -3.0});
  wm::WorldModel model(Side::Left, 6);
  for (int c = 0; c < 4; ++c) watch(model, s);
  const wm::PlayerBelief& o = model.player(false, 9);
  ASSERT_TRUE(o.seen);
  ASSERT_TRUE(model.ball().known);
  const double opp_seen = o.var.pos, ball_seen = model.ball().var.pos;
  EXPECT_LT(std::sqrt(opp_seen), 0.6);
  EXPECT_LT(std::sqrt(ball_seen), 0.5);
  // Both within a few standard deviations of the truth.
  EXPECT_LT((o.pos - pl(opp).pos).r(), 3.0 * std::sqrt(2.0 * opp_seen) + 0.05);
  EXPECT_LT((model.ball().pos - w().ball.pos).r(), 3.0 * std::sqrt(2.0 * ball_seen) + 0.05);

  // Turned away: neither is seen, and both spreads grow every cycle.
  place(s, {-20.0, 0.0}, 180.0);
  double o_last = opp_seen, b_last = ball_seen;
  for (int c = 0; c < 8; ++c) {
    watch(model, s);
    if (c == 0) continue;  // the see that shows the turn may still come from before it
    EXPECT_GT(o.age, 0);
    EXPECT_GT(o.var.pos, o_last) << c;
    EXPECT_GT(model.ball().var.pos, b_last) << c;
    o_last = o.var.pos;
    b_last = model.ball().var.pos;
  }
  EXPECT_GT(o.age, 5);
  EXPECT_GT(std::sqrt(o_last), 1.5);

  // Facing them again: a see brings it back to what a see leaves.
  place(s, {-20.0, 0.0}, 0.0);
  for (int c = 0; c < 4 && !(c > 0 && o.age == 0); ++c) watch(model, s);
  EXPECT_EQ(o.age, 0);
  EXPECT_LT(o.var.pos, 2.0 * opp_seen);
  EXPECT_LT(model.ball().var.pos, 2.0 * ball_seen);
}

TEST_F(UncertaintyTest, FarPlayersWithoutNumbersKeepTheirTracks) {
  // Beyond unum_far_length (20 m) the see drops the number now and then, beyond
  // team_far_length (40 m) the team as well: such sightings still update a track.
  make(PlayMode::PlayOn);
  const int s = slot(Side::Left, 2);
  place(s, {-25.0, 0.0}, 0.0);
  ball({-25.0, 30.0});
  wm::WorldModel model(Side::Left, 2);
  int unnamed_cycles = 0;
  for (int c = 0; c < 30; ++c) {
    const agents::AgentInput in = input(s);
    if (in.percept->see)
      for (const sim::SeenObject& o : in.percept->see->objects)
        if (o.kind == sim::SeenKind::Player && o.unum == 0) {
          ++unnamed_cycles;
          break;
        }
    watch(model, s);
  }
  ASSERT_GT(unnamed_cycles, 5);
  // Every opponent in front, up to 60 m away, is tracked, and near its true place.
  int tracked = 0;
  for (int unum = 1; unum <= sim::kTeamSize; ++unum) {
    const wm::PlayerBelief& p = model.player(false, unum);
    const sim::Player& truth = pl(slot(Side::Right, unum));
    const Vec2 rel = truth.pos - pl(s).pos;
    if (std::fabs(rel.th()) > sim::deg2rad(50.0) || rel.r() > 60.0) continue;
    ++tracked;
    ASSERT_TRUE(p.seen) << unum;
    EXPECT_LT((p.pos - truth.pos).r(), 3.0 + 3.0 * p.pos_sigma()) << unum;
  }
  EXPECT_GE(tracked, 5);
}

}  // namespace
