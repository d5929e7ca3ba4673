#include "agents/chaser/formation.hpp"

#include <algorithm>
#include <array>

namespace agents::chaser {
namespace {

// Index unum-1. Home positions are for the ball on the centre spot.
constexpr std::array<sim::Vec2, 11> kHome = {{
    {-50.0, 0.0},                                                // 1 goalie (unused)
    {-20.0, -20.0}, {-22.0, -7.0}, {-22.0, 7.0}, {-20.0, 20.0},  // 2-5 defenders
    {-5.0, -22.0}, {-7.0, -8.0}, {-7.0, 8.0}, {-5.0, 22.0},      // 6-9 midfielders
    {10.0, -6.0}, {10.0, 6.0},                                   // 10-11 forwards
}};

constexpr std::array<sim::Vec2, 11> kKickOff = {{
    {-50.0, 0.0},
    {-35.0, -20.0}, {-36.0, -7.0}, {-36.0, 7.0}, {-35.0, 20.0},
    {-18.0, -22.0}, {-18.0, -8.0}, {-18.0, 8.0}, {-18.0, 22.0},
    {-0.5, 0.0}, {-8.0, 6.0},
}};

// How far the block follows the ball: most of the ball's x, a little of its y.
constexpr double kFollowX = 0.55;
constexpr double kFollowY = 0.3;

}  // namespace

sim::Vec2 kick_off_position(int unum) { return kKickOff[static_cast<std::size_t>(unum - 1)]; }

sim::Vec2 formation_position(int unum, sim::Vec2 ball, double offside_line) {
  const sim::Vec2 home = kHome[static_cast<std::size_t>(unum - 1)];
  double x = home.x + kFollowX * ball.x;
  double y = home.y + kFollowY * ball.y;
  x = std::clamp(x, -47.0, 47.0);
  x = std::min(x, offside_line - 0.5);
  y = std::clamp(y, -32.0, 32.0);
  return {x, y};
}

}  // namespace agents::chaser
