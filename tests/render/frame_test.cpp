#include "render/frame.hpp"

#include <gtest/gtest.h>

#include "sim/player_type.hpp"
#include "sim/log/rcg_reader.hpp"

namespace {

TEST(Frame, CopiesWhatAPictureShows) {
  sim::World w;
  w.time = 42;
  w.mode = sim::PlayMode::PlayOn;
  w.team_names = {"alpha", "beta"};
  w.score = {2, 1};
  w.ball.pos = {1.5, -2.0};
  sim::Player& p = w.player(sim::Side::Right, 1);
  p.side = sim::Side::Right;
  p.unum = 1;
  p.enabled = true;
  p.goalie = true;
  p.pos = {50.0, 3.0};
  p.body = sim::kPi / 2;

  const render::Frame f = render::make_frame(w);
  EXPECT_EQ(f.time, 42);
  EXPECT_EQ(f.mode, sim::PlayMode::PlayOn);
  EXPECT_EQ(f.team_names[1], "beta");
  EXPECT_EQ(f.score[0], 2);
  EXPECT_EQ(f.ball, sim::Vec2(1.5, -2.0));
  const render::FramePlayer& fp = f.players[sim::slot_of(sim::Side::Right, 1)];
  EXPECT_EQ(fp.side, sim::Side::Right);
  EXPECT_TRUE(fp.enabled);
  EXPECT_TRUE(fp.goalie);
  EXPECT_TRUE(fp.has(sim::GOALIE));
  EXPECT_EQ(fp.pos, sim::Vec2(50.0, 3.0));
  EXPECT_DOUBLE_EQ(fp.body_deg, 90.0);
  EXPECT_FALSE(f.players[0].enabled);
}

TEST(Frame, FromAWorldWithItsParamsAndTypes) {
  sim::Params params;
  params.server.stamina_max = 9000.0;
  params.server.visible_angle = 90.0;
  params.server.ball_size = 0.1;
  params.server.goal_width = 20.0;
  std::vector<sim::PlayerType> types(2, sim::default_player_type(params));
  types[1].id = 1;
  types[1].player_size = 0.4;
  types[1].kickable_margin = 0.8;
  sim::World w;
  w.ball.vel = {0.5, -0.25};
  w.stoppage = 3;
  sim::Player& p = w.player(sim::Side::Left, 7);
  p.side = sim::Side::Left;
  p.unum = 7;
  p.enabled = true;
  p.type = 1;
  p.neck = -sim::kPi / 4;
  p.view_width = sim::ViewWidth::Narrow;
  p.synch_see = true;
  p.view_high = false;
  p.stamina = 4321.0;
  p.state = sim::STAND | sim::KICK;
  p.yellow_cards = 1;
  p.vel = {0.1, 0.2};
  p.arm_timer = 3;  // pointed three steps ago
  p.arm_target = {30.0, -12.0};
  sim::Player& q = w.player(sim::Side::Left, 8);
  q.enabled = true;
  q.type = 5;  // not among the types: the default type
  q.view_width = sim::ViewWidth::Wide;
  q.red_card = true;
  q.arm_timer = params.server.point_to_duration;  // not pointing
  sim::Player& s = w.player(sim::Side::Left, 9);
  s.enabled = true;
  s.synch_see = false;
  s.view_width = sim::ViewWidth::Normal;

  const render::Frame f = render::make_frame(w, params, types);
  EXPECT_EQ(f.stoppage, 3);
  EXPECT_EQ(f.ball_vel, sim::Vec2(0.5, -0.25));
  EXPECT_DOUBLE_EQ(f.ball_size, 0.1);
  EXPECT_DOUBLE_EQ(f.goal_width, 20.0);
  const render::FramePlayer& fp = f.players[sim::slot_of(sim::Side::Left, 7)];
  EXPECT_EQ(fp.type, 1);
  EXPECT_DOUBLE_EQ(fp.size, 0.4);
  EXPECT_DOUBLE_EQ(fp.kickable_area, 0.4 + 0.1 + 0.8);
  EXPECT_DOUBLE_EQ(fp.neck_deg, -45.0);
  EXPECT_DOUBLE_EQ(fp.head_deg(), fp.body_deg - 45.0);
  EXPECT_DOUBLE_EQ(fp.view_width_deg, 60.0);  // synch-see narrow: 2V/3
  EXPECT_FALSE(fp.view_high);
  EXPECT_DOUBLE_EQ(fp.stamina, 4321.0);
  EXPECT_DOUBLE_EQ(fp.stamina_max, 9000.0);
  EXPECT_TRUE(fp.has(sim::KICK));
  EXPECT_TRUE(fp.has(sim::YELLOW_CARD));
  EXPECT_FALSE(fp.has(sim::RED_CARD));
  EXPECT_EQ(fp.vel, sim::Vec2(0.1, 0.2));
  EXPECT_TRUE(fp.pointing);
  EXPECT_EQ(fp.point_to, sim::Vec2(30.0, -12.0));
  const render::FramePlayer& fq = f.players[sim::slot_of(sim::Side::Left, 8)];
  EXPECT_DOUBLE_EQ(fq.size, params.server.player_size);
  EXPECT_DOUBLE_EQ(fq.view_width_deg, 180.0);
  EXPECT_TRUE(fq.has(sim::RED_CARD));
  EXPECT_FALSE(fq.pointing);
  EXPECT_DOUBLE_EQ(f.players[sim::slot_of(sim::Side::Left, 9)].view_width_deg, 90.0);  // classic normal: V
}

TEST(Frame, FromAShowLineOfTheRealServersLog) {
  const sim::RcgLog log = sim::read_rcg(std::string(PITCH_TEST_DATA) + "/rcg/helios-vs-helios-600cycles.rcg.gz");
  const sim::Params params = sim::params_from_log(log);
  const std::vector<sim::PlayerType> types = sim::player_types_from_log(log);
  std::size_t i = 0;
  while (log.frames[i].time != 400) ++i;
  const render::Frame f = render::make_frame(log.frames[i], params, types);
  EXPECT_EQ(f.time, 400);
  EXPECT_EQ(f.mode, log.frames[i].mode);
  EXPECT_EQ(f.team_names[0], "HELIOS_L");
  EXPECT_EQ(f.ball, sim::Vec2(-34.9678, 32.1636));
  EXPECT_EQ(f.ball_vel, sim::Vec2(-0.5383, -0.1944));
  // (l 2) 11 0x1 -35.1344 4.5535 -0.3073 0.0318 177.517 -88 (v h 120) ... (s 7544.97 ...)
  const render::FramePlayer& l2 = f.players[1];
  EXPECT_TRUE(l2.enabled);
  EXPECT_FALSE(l2.goalie);
  EXPECT_EQ(l2.type, 11);
  EXPECT_EQ(l2.state, 0x1u);
  EXPECT_EQ(l2.pos, sim::Vec2(-35.1344, 4.5535));
  EXPECT_DOUBLE_EQ(l2.body_deg, 177.517);
  EXPECT_DOUBLE_EQ(l2.neck_deg, -88.0);
  EXPECT_DOUBLE_EQ(l2.view_width_deg, 120.0);
  EXPECT_TRUE(l2.view_high);
  EXPECT_DOUBLE_EQ(l2.stamina, 7544.97);
  EXPECT_DOUBLE_EQ(l2.stamina_max, 8000.0);
  EXPECT_DOUBLE_EQ(l2.size, types[11].player_size);
  EXPECT_DOUBLE_EQ(l2.kickable_area, types[11].kickable_area(params.server.ball_size));
  // (l 1) 0 0x9: the goalie.
  EXPECT_TRUE(f.players[0].goalie);
  EXPECT_EQ(f.players[0].type, 0);
  EXPECT_EQ(f.players[sim::kTeamSize].unum, 1);
  EXPECT_EQ(f.players[sim::kTeamSize].side, sim::Side::Right);
}

TEST(BallTrail, KeepsTheLastPositionsOldestFirst) {
  render::BallTrail trail(3);
  render::Frame f;
  std::vector<sim::Vec2> seen;
  for (int t = 0; t < 6; ++t) {
    f.time = t;
    f.ball = {1.0 * t, 0.0};
    trail.apply(f);
    const std::size_t n = std::min<std::size_t>(t, 3);
    ASSERT_EQ(f.ball_trail.size(), n) << t;
    for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(f.ball_trail[k].x, t - static_cast<double>(n) + k) << t;
  }
}

TEST(BallTrail, StartsOverWhenTheRefereePlacesTheBall) {
  render::BallTrail trail(10);
  render::Frame f;
  for (int t = 100; t <= 103; ++t) {  // a shot rolling into the goal, 2.5 m a cycle
    f.time = t;
    f.ball = {45.0 + 2.5 * (t - 100), 0.0};
    trail.apply(f);
  }
  ASSERT_EQ(f.ball_trail.size(), 3u);
  f.stoppage = 1;  // the kick-off placement, at the same instant
  f.ball = {0.0, 0.0};
  trail.apply(f);
  EXPECT_TRUE(f.ball_trail.empty());
  f.time = 104;
  f.stoppage = 0;
  f.ball = {0.5, 0.0};
  trail.apply(f);
  ASSERT_EQ(f.ball_trail.size(), 1u);
  EXPECT_EQ(f.ball_trail[0], sim::Vec2(0.0, 0.0));
  // A fast ball seen two cycles apart is still one flight: 5.9 m in two cycles.
  f.time = 106;
  f.ball = {6.4, 0.0};
  trail.apply(f);
  EXPECT_EQ(f.ball_trail.size(), 2u);
  // A drop ball 20 m away two cycles later is not.
  f.time = 108;
  f.ball = {6.4, 20.0};
  trail.apply(f);
  EXPECT_TRUE(f.ball_trail.empty());
}

TEST(BallTrail, StoppageRepeatsAddNothingAndSeeksStartOver) {
  render::BallTrail trail(10, 5);
  render::Frame f;
  f.time = 10;
  f.ball = {1, 1};
  trail.apply(f);
  f.stoppage = 1;  // the same instant again
  trail.apply(f);
  EXPECT_TRUE(f.ball_trail.empty());
  f.time = 11;
  f.stoppage = 0;
  f.ball = {2, 1};
  trail.apply(f);
  ASSERT_EQ(f.ball_trail.size(), 1u);
  EXPECT_EQ(f.ball_trail[0], sim::Vec2(1, 1));
  f.time = 9;  // backwards
  trail.apply(f);
  EXPECT_TRUE(f.ball_trail.empty());
  f.time = 30;  // a jump past max_gap
  trail.apply(f);
  EXPECT_TRUE(f.ball_trail.empty());
  f.time = 31;
  trail.apply(f);
  EXPECT_EQ(f.ball_trail.size(), 1u);
  trail.clear();
  f.time = 32;
  trail.apply(f);
  EXPECT_TRUE(f.ball_trail.empty());
}

}  // namespace
