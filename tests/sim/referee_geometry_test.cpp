// Pitch geometry of the referees: areas, nearest edges, ball relocation helpers (spec §1.2, §7).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/referee/geometry.hpp"

namespace {

using namespace sim::referee;
using sim::Side;
using sim::Vec2;

TEST(RefereeGeometry, RectNearestEdgePrefersHorizontalOnTies) {
  const Rect r{35.7, 52.8, -20.46, 20.46};  // the right penalty area grown by a player size
  // 0.46 from the bottom, 4.3 from the left: the bottom edge, x kept.
  const Vec2 e = r.nearest_edge({40.0, 20.0});
  EXPECT_DOUBLE_EQ(e.x, 40.0);
  EXPECT_DOUBLE_EQ(e.y, 20.46);
  // 0.2 from the left, 10 from the top: the left edge.
  const Vec2 v = r.nearest_edge({35.9, -10.0});
  EXPECT_DOUBLE_EQ(v.x, 35.7);
  EXPECT_DOUBLE_EQ(v.y, -10.0);
  // Equal distances go to the horizontal edge (the test is strict).
  const Rect sq{0.0, 2.0, 0.0, 2.0};
  const Vec2 t = sq.nearest_edge({0.5, 0.5});
  EXPECT_DOUBLE_EQ(t.x, 0.5);
  EXPECT_DOUBLE_EQ(t.y, 0.0);
}

TEST(RefereeGeometry, RectIsInclusive) {
  const Rect r = Rect::from_center({0.0, 0.0}, {115.0, 78.0});
  EXPECT_TRUE(r.contains({57.5, 39.0}));
  EXPECT_FALSE(r.contains({57.5000001, 0.0}));
}

TEST(RefereeGeometry, CircleNearestEdge) {
  const Circle c{{0.0, 0.0}, 9.45};
  const Vec2 e = c.nearest_edge({0.3, 3.0});
  EXPECT_NEAR(e.x, 0.9403101447484398, 1e-12);  // the kick-off example of spec §7.5 (trace value)
  EXPECT_NEAR(e.y, 9.403101447484397, 1e-12);
  EXPECT_NEAR(e.r(), 9.45, 1e-12);
  // The centre itself goes along (EPS, EPS), i.e. 45 degrees.
  const Vec2 z = c.nearest_edge({0.0, 0.0});
  EXPECT_NEAR(z.x, 9.45 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(z.y, 9.45 / std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(c.contains({9.45, 0.0}));
}

TEST(RefereeGeometry, TruncateToPitch) {
  const Vec2 p = truncate_to_pitch({-60.0, 40.0});
  EXPECT_EQ(p, Vec2(-52.5, 34.0));
  EXPECT_EQ(truncate_to_pitch({3.0, -35.0}), Vec2(3.0, -34.0));
}

TEST(RefereeGeometry, MoveOutOfPenaltyGoesToTheFrontCorner) {
  const Vec2 l = move_out_of_penalty(Side::Left, {-45.0, 3.0});
  EXPECT_DOUBLE_EQ(l.x, -36.0 + 1e-10);
  EXPECT_DOUBLE_EQ(l.y, 20.16 + 1e-10);
  const Vec2 r = move_out_of_penalty(Side::Neutral, {40.0, 0.0});  // y = 0 goes to the top corner
  EXPECT_DOUBLE_EQ(r.x, 36.0 - 1e-10);
  EXPECT_DOUBLE_EQ(r.y, -20.16 - 1e-10);
  // The other side's area is left alone.
  EXPECT_EQ(move_out_of_penalty(Side::Right, {-45.0, 3.0}), Vec2(-45.0, 3.0));
}

TEST(RefereeGeometry, MoveOutOfGoalAreaKeepsY) {
  const Vec2 p = move_out_of_goal_area(Side::Right, {50.0, -2.0});
  EXPECT_DOUBLE_EQ(p.x, 47.0 - 1e-10);
  EXPECT_DOUBLE_EQ(p.y, -2.0);
  EXPECT_EQ(move_out_of_goal_area(Side::Left, {50.0, -2.0}), Vec2(50.0, -2.0));
}

TEST(RefereeGeometry, PenaltyAreaIsGrownByTheBall) {
  EXPECT_TRUE(in_penalty_area(Side::Left, {-35.915, 20.245}, 0.085));
  EXPECT_FALSE(in_penalty_area(Side::Left, {-35.9, 0.0}, 0.085));
  EXPECT_FALSE(in_penalty_area(Side::Left, {40.0, 0.0}, 0.085));
  EXPECT_TRUE(in_penalty_area(Side::Neutral, {40.0, 0.0}, 0.085));
}

TEST(RefereeGeometry, ShootoutModesWithTheRightSideQuirk) {
  EXPECT_TRUE(is_penalty_shootout(sim::PlayMode::PenaltySetup_Left));
  EXPECT_TRUE(is_penalty_shootout(sim::PlayMode::PenaltyMiss_Right, Side::Right));
  EXPECT_FALSE(is_penalty_shootout(sim::PlayMode::PenaltyMiss_Right, Side::Left));
  // rcss starts the right flag at true: a left mode also counts for the right side.
  EXPECT_TRUE(is_penalty_shootout(sim::PlayMode::PenaltyReady_Left, Side::Right));
  EXPECT_FALSE(is_penalty_shootout(sim::PlayMode::PlayOn));
  EXPECT_FALSE(is_penalty_shootout(sim::PlayMode::PK_Left));
}

}  // namespace
