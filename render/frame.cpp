#include "render/frame.hpp"

namespace render {

Frame make_frame(const sim::World& world) {
  Frame f;
  f.time = world.time;
  f.mode = world.mode;
  f.team_names = world.team_names;
  f.score = world.score;
  f.ball = world.ball.pos;
  for (std::size_t i = 0; i < world.players.size(); ++i) {
    const sim::Player& p = world.players[i];
    f.players[i] = {p.side, p.unum, p.enabled, p.goalie, p.pos, sim::rad2deg(p.body)};
  }
  return f;
}

}  // namespace render
