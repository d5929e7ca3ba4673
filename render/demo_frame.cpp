#include "render/demo_frame.hpp"

namespace render {

Frame kickoff_frame() {
  Frame f;
  f.time = 0;
  f.mode = sim::PlayMode::KickOff_Left;
  f.team_names = {"pitch_L", "pitch_R"};
  f.ball = {0.0, 0.0};
  // Left: 4-4-2 (unums 1..11); right: 4-3-3, mirrored onto x > 0.
  const double left[11][2] = {{-50, 0},  {-36, -20}, {-38, -7}, {-38, 7},  {-36, 20}, {-22, -22},
                              {-24, -7}, {-24, 7},   {-22, 22}, {-0.6, -0.4}, {-10, 8}};
  const double right[11][2] = {{50, 0},  {36, 20}, {38, 7},   {38, -7}, {36, -20}, {24, 12},
                               {22, 0},  {24, -12}, {10, 18}, {10, 0},  {10, -18}};
  for (int i = 0; i < sim::kNumPlayers; ++i) {
    FramePlayer& p = f.players[static_cast<std::size_t>(i)];
    const bool r = i >= sim::kTeamSize;
    const int k = i % sim::kTeamSize;
    p.side = r ? sim::Side::Right : sim::Side::Left;
    p.unum = k + 1;
    p.enabled = true;
    p.goalie = k == 0;
    p.pos = r ? sim::Vec2(right[k][0], right[k][1]) : sim::Vec2(left[k][0], left[k][1]);
    p.body_deg = r ? 180.0 : 0.0;
    p.neck_deg = (k % 3 - 1) * 30.0;
    p.view_width_deg = k % 4 == 0 ? 60.0 : (k % 4 == 3 ? 180.0 : 120.0);
    p.stamina = 8000.0 - 700.0 * k;
    p.state = sim::STAND | (p.goalie ? sim::GOALIE : 0u);
  }
  f.players[9].state |= sim::KICK;                       // l10 takes the kick-off
  f.players[10].state |= sim::YELLOW_CARD;               // l11 booked
  f.players[sim::kTeamSize + 6].state |= sim::TACKLE;    // r7 tackling
  f.players[sim::kTeamSize + 9].state |= sim::PLAYER_COLLIDE;  // r10 collided
  return f;
}

}  // namespace render
