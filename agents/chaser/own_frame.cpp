#include "agents/chaser/own_frame.hpp"

namespace agents::chaser {

bool OwnFrame::kickable(const PlayerView& p) const {
  if (!p.enabled) return false;
  const double area = p.kickable_area(sp().ball_size);
  return (ball - p.pos).r2() <= area * area;
}

OwnFrame make_own_frame(const AgentInput& input) {
  OwnFrame f;
  f.input = &input;
  f.side = input.side;
  f.sign = input.side == sim::Side::Right ? -1.0 : 1.0;
  f.self_unum = input.unum;
  const sim::World& w = input.world();
  f.ball = f.to_own(w.ball.pos);
  f.ball_vel = f.to_own(w.ball.vel);
  for (std::size_t slot = 0; slot < w.players.size(); ++slot) {
    // The slot, not the record, says whose player it is: slots are l1..l11, r1..r11.
    const sim::Player& p = w.players[slot];
    const sim::Side side = slot < sim::kTeamSize ? sim::Side::Left : sim::Side::Right;
    const int unum = static_cast<int>(slot % sim::kTeamSize) + 1;
    PlayerView v;
    v.enabled = p.enabled;
    v.goalie = p.goalie;
    v.unum = unum;
    v.pos = f.to_own(p.pos);
    v.vel = f.to_own(p.vel);
    v.body = f.angle_to_own(p.body);
    v.raw = &p;
    v.type = &input.type_of(p);
    auto& team = side == input.side ? f.mates : f.opps;
    team[static_cast<std::size_t>(unum - 1)] = v;
  }
  return f;
}

}  // namespace agents::chaser
