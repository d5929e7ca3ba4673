#include "tools/lib/world_hash.hpp"

#include <gtest/gtest.h>

namespace {

TEST(WorldHash, IsFnv1a64) {
  pitch::WorldHash empty;
  EXPECT_EQ(empty.value(), 0xCBF29CE484222325ull);
  pitch::WorldHash a;
  a.add_bytes("a", 1);
  EXPECT_EQ(a.value(), 0xAF63DC4C8601EC8Cull);
  pitch::WorldHash foobar;
  foobar.add_bytes("foobar", 6);
  EXPECT_EQ(foobar.value(), 0x85944171F73967E8ull);
}

TEST(WorldHash, SeesEveryStateChange) {
  sim::World w;
  pitch::WorldHash h0;
  h0.add(w);
  const auto changed = [&](auto&& change) {
    sim::World v = w;
    change(v);
    pitch::WorldHash h;
    h.add(v);
    return h.value() != h0.value();
  };
  EXPECT_TRUE(changed([](sim::World& v) { v.time = 1; }));
  EXPECT_TRUE(changed([](sim::World& v) { v.mode = sim::PlayMode::PlayOn; }));
  EXPECT_TRUE(changed([](sim::World& v) { v.score[1] = 1; }));
  EXPECT_TRUE(changed([](sim::World& v) { v.ball.vel.y = 1e-300; }));
  EXPECT_TRUE(changed([](sim::World& v) { v.players[21].pos.x = -0.0; }));  // sign of zero counts
  EXPECT_TRUE(changed([](sim::World& v) { v.players[5].stamina -= 1.0; }));
  EXPECT_TRUE(changed([](sim::World& v) { v.players[0].state = sim::KICK; }));
  EXPECT_FALSE(changed([](sim::World& v) { v.team_names[0] = "other"; }));  // names are not behaviour
}

}  // namespace
