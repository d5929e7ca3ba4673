// The vision choice of agents/team_play on constructed beliefs, and the catch chance of
// agents/skills/catch against the simulator's catch.
#include <gtest/gtest.h>

#include <cmath>

#include "agents/skills/catch.hpp"
#include "agents/team_play/vision.hpp"
#include "agents/world_model/world_model.hpp"
#include "sim/player_type.hpp"
#include "sim/simulator.hpp"

namespace {

namespace wm = agents::world_model;
using sim::Vec2;

struct VisionScene {
  sim::Params params;
  std::vector<sim::PlayerType> types{sim::default_player_type(params)};
  agents::AgentInput input;
  wm::WorldModel model{sim::Side::Left, 5};
  wm::OwnFrame f;

  VisionScene() {
    input.params = &params;
    input.types = &types;
    input.unum = 5;
    f.input = &input;
    f.wm = &model;
    f.self_unum = 5;
    for (int u = 1; u <= 11; ++u) {
      for (auto* team : {&f.mates, &f.opps}) {
        wm::PlayerView& p = (*team)[static_cast<std::size_t>(u - 1)];
        p.unum = u;
        p.type = &types[0];
      }
    }
    wm::PlayerView& me = f.mates[4];
    me.enabled = true;
    me.pos = {0.0, 0.0};
    me.body = 0.0;
    f.ball_known = true;
  }
  // The head direction (relative to the body) the choice makes.
  double neck() { return agents::team_play::best_neck_direction(f, std::nullopt); }
  // True when the cone of a head at `neck` (normal view: 60 degrees each side) shows `at`.
  static bool shows(double neck, Vec2 at) { return std::fabs(sim::normalize_angle(at.th() - neck)) <= sim::deg2rad(60.0); }
};

TEST(TeamPlayVision, AnUnseenBallIsKeptInView) {
  VisionScene s;
  s.f.ball = {30.0, 30.0};  // 45 degrees left of the body, far
  s.f.ball_age = 3;
  // Stale players on the other side tempt the head away.
  for (int u = 1; u <= 6; ++u) {
    wm::PlayerView& o = s.f.opps[static_cast<std::size_t>(u - 1)];
    o.enabled = true;
    o.age = 15;
    o.pos = {20.0, -25.0 + u};
  }
  EXPECT_TRUE(VisionScene::shows(s.neck(), s.f.ball));
}

TEST(TeamPlayVision, ASeenFarBallLetsTheHeadLookWhereTheBeliefIsOldest) {
  VisionScene s;
  s.f.ball = {40.0, 0.0};
  s.f.ball_age = 0;
  for (int u = 1; u <= 6; ++u) {
    wm::PlayerView& o = s.f.opps[static_cast<std::size_t>(u - 1)];
    o.enabled = true;
    o.age = 15;
    o.pos = {-10.0 + u, -25.0};  // behind-left of the body, out of the ball's cone
  }
  const double n = s.neck();
  EXPECT_TRUE(VisionScene::shows(n, s.f.opps[0].pos));
  EXPECT_LT(n, 0.0);
  // A near ball is kept in view even when seen now.
  s.f.ball = {5.0, 8.0};
  EXPECT_TRUE(VisionScene::shows(s.neck(), s.f.ball));
}

TEST(TeamPlayVision, TheViewIsNarrowNearTheBall) {
  VisionScene s;
  s.f.view_width = sim::ViewWidth::Normal;
  s.f.ball = {5.0, 0.0};
  auto c = agents::team_play::choose_view(s.f);
  ASSERT_TRUE(c.has_value());
  s.f.view_width = sim::ViewWidth::Narrow;
  EXPECT_FALSE(agents::team_play::choose_view(s.f).has_value());
  s.f.ball = {40.0, 0.0};
  EXPECT_TRUE(agents::team_play::choose_view(s.f).has_value());
}

// The chance agrees with the simulator's catch: sure inside l_min, never outside l_max.
TEST(SkillsCatch, ChanceAgreesWithTheSimulatorsCatch) {
  sim::Params p;
  p.server.catch_probability = 1.0;
  p.player.allow_mult_default_type = true;
  for (const double dist : {0.5, 1.0, 1.15, 1.5, 3.0}) {
    for (const double rel_deg : {0.0, 60.0, -85.0, 135.0}) {
      sim::Simulator s(p, 3);
      s.connect(sim::Side::Left, 1, true);
      s.trainer_change_mode(sim::PlayMode::PlayOn);
      const int g = sim::slot_of(sim::Side::Left, 1);
      s.trainer_move_player(g, {-45.0, 0.0}, 0.0, {});
      const Vec2 ball = Vec2{-45.0, 0.0} + Vec2::polar(dist, sim::deg2rad(rel_deg));
      s.trainer_move_ball(ball, {});
      agents::skills::Mover m;
      m.pos = {-45.0, 0.0};
      m.type = &s.types()[0];
      m.goalie = true;
      const agents::skills::CatchChance c = agents::skills::catch_chance(p.server, m, ball);
      s.execute(g, {sim::Command::catch_ball(c.dir_deg)});
      const bool caught = s.world().ball_holder == g;
      if (c.probability >= 1.0) {
        EXPECT_TRUE(caught) << dist << " " << rel_deg;
      }
      if (c.probability <= 0.0) {
        EXPECT_FALSE(caught) << dist << " " << rel_deg;
      }
    }
  }
  // Straight ahead within the area: sure.
  agents::skills::Mover m;
  const sim::PlayerType t = sim::default_player_type(p);
  m.type = &t;
  EXPECT_EQ(agents::skills::catch_chance(p.server, m, {1.0, 0.0}).probability, 1.0);
  EXPECT_EQ(agents::skills::catch_chance(p.server, m, {1.0, 0.0}).dir_deg, 0.0);
  // Directly behind, beyond the area's half width: no catch direction reaches it.
  EXPECT_EQ(agents::skills::catch_chance(p.server, m, {-1.5, 0.0}).probability, 0.0);
}

}  // namespace

namespace {

TEST(WorldModelOwnFrame, OffsideLineIsTheSecondLastOpponentAtLeastTheBallAndHalfway) {
  agents::world_model::OwnFrame f;
  f.ball = {-10.0, 0.0};
  EXPECT_EQ(agents::world_model::offside_line(f), 0.0);  // nobody known: the half-way line
  const double xs[] = {48.0, 20.0, 30.0, -5.0};
  for (std::size_t i = 0; i < std::size(xs); ++i) {
    f.opps[i].enabled = true;
    f.opps[i].pos = {xs[i], 0.0};
  }
  f.opps[5].pos = {50.0, 0.0};  // not known: left out
  EXPECT_EQ(agents::world_model::offside_line(f), 30.0);
  f.ball = {35.0, 0.0};
  EXPECT_EQ(agents::world_model::offside_line(f), 35.0);
}

}  // namespace
