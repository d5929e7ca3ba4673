#include "render/frame.hpp"

#include <gtest/gtest.h>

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
  EXPECT_EQ(fp.pos, sim::Vec2(50.0, 3.0));
  EXPECT_DOUBLE_EQ(fp.body_deg, 90.0);
  EXPECT_FALSE(f.players[0].enabled);
}

}  // namespace
