// A frame: what one picture of a match shows, taken from the world state. The
// renderer (later) draws a Frame; keeping it a plain copy means drawing never
// reaches back into a running simulation.
#pragma once
#include <array>
#include <string>

#include "sim/world.hpp"

namespace render {

/// One player as drawn.
struct FramePlayer {
  sim::Side side = sim::Side::Left;
  int unum = 1;
  bool enabled = false;
  bool goalie = false;
  sim::Vec2 pos;
  double body_deg = 0.0;  ///< global body direction, degrees
};

/// One picture of a match.
struct Frame {
  int time = 0;
  sim::PlayMode mode = sim::PlayMode::BeforeKickOff;
  std::array<std::string, 2> team_names;
  std::array<int, 2> score{0, 0};
  sim::Vec2 ball;
  std::array<FramePlayer, sim::kNumPlayers> players;
};

/// Copies what a picture shows out of the world state.
Frame make_frame(const sim::World& world);

}  // namespace render
