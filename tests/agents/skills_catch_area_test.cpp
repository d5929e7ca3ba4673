// agents/skills/catch_area: the sure catch direction catches in the simulator, and the
// sure area is the one a fine grid of catch directions finds (types with every stretch).
#include "agents/skills/catch_area.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "move_skills_fixture.hpp"

namespace {

using namespace move_skills_test;

TEST(SkillsCatchArea, TheSureDirectionCatchesAndMatchesAGrid) {
  Solo solo(quiet_params(), true);
  const sim::ServerParams& sp = solo.sp();
  Draw draw(5);
  int caught = 0, refused = 0;
  for (int i = 0; i < 4000; ++i) {
    const int type = i % 18;
    const sim::PlayerType& t = solo.types()[static_cast<std::size_t>(type)];
    solo.place(type, {-40.0, 0.0}, draw.angle(), {0.0, 0.0});
    const Vec2 ball = solo.player().pos + draw.polar(0.0, 1.6);
    solo.set_ball(ball, {0.0, 0.0});
    const auto dir = agents::skills::sure_catch_direction(solo.mover(), ball, sp);
    // The grid: some direction on a 0.1° grid puts the ball well inside the sure area.
    const double l_min = agents::skills::sure_catch_length(t, sp);
    bool grid_inside = false;
    for (double d = sp.min_catch_angle; d <= sp.max_catch_angle && !grid_inside; d += 0.1) {
      const Vec2 q = (ball - solo.player().pos).rotated(-(solo.player().body + sim::deg2rad(d)));
      grid_inside = q.x >= 1e-3 && q.x <= l_min - 1e-3 && std::fabs(q.y) <= 0.5 * sp.catchable_area_w - 1e-3;
    }
    if (grid_inside) {
      EXPECT_TRUE(dir.has_value()) << "case " << i;
    }
    if (!dir) {
      ++refused;
      continue;
    }
    sim::Simulator probe = solo.sim();
    probe.execute(0, sim::Command::catch_ball(*dir));
    const sim::Player& g = probe.world().at(0);
    EXPECT_EQ(g.state & (sim::CATCH | sim::CATCH_FAULT), sim::CATCH) << "case " << i;
    ++caught;
  }
  EXPECT_GT(caught, 1000);
  EXPECT_GT(refused, 1000);
}

}  // namespace
