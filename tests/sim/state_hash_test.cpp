#include "sim/state_hash.hpp"

#include <gtest/gtest.h>

namespace {

TEST(Fnv1a64, KnownValues) {
  sim::Fnv1a64 empty;
  EXPECT_EQ(empty.value(), 0xCBF29CE484222325ull);
  sim::Fnv1a64 a;
  a.add_bytes("a", 1);
  EXPECT_EQ(a.value(), 0xAF63DC4C8601EC8Cull);
  sim::Fnv1a64 foobar;
  foobar.add_bytes("foobar", 6);
  EXPECT_EQ(foobar.value(), 0x85944171F73967E8ull);
}

TEST(StateHash, SeesTheBitsOfEveryWorldChange) {
  const sim::World w;
  const std::uint64_t h0 = sim::state_hash(w);
  const auto changed = [&](auto&& change) {
    sim::World v = w;
    change(v);
    return sim::state_hash(v) != h0;
  };
  EXPECT_TRUE(changed([](sim::World& v) { v.time = 1; }));
  EXPECT_TRUE(changed([](sim::World& v) { v.mode = sim::PlayMode::PlayOn; }));
  EXPECT_TRUE(changed([](sim::World& v) { v.score[1] = 1; }));
  EXPECT_TRUE(changed([](sim::World& v) { v.ball.vel.y = 1e-300; }));
  EXPECT_TRUE(changed([](sim::World& v) { v.players[21].pos.x = -0.0; }));  // sign of zero counts
  EXPECT_TRUE(changed([](sim::World& v) { v.players[5].stamina -= 1.0; }));
  EXPECT_TRUE(changed([](sim::World& v) { v.players[0].state = sim::KICK; }));
  EXPECT_TRUE(changed([](sim::World& v) { v.team_names[0] = "other"; }));
  EXPECT_FALSE(changed([](sim::World&) {}));
  // Strings are length-prefixed: moving a character between two names changes the hash.
  sim::World ab = w, a_b = w;
  ab.team_names = {"ab", ""};
  a_b.team_names = {"a", "b"};
  EXPECT_NE(sim::state_hash(ab), sim::state_hash(a_b));
}

}  // namespace
