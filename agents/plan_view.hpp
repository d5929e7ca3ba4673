// What a planning agent can show of its last decision (for `pitch match --overlay plan`): the
// options it valued at the top of its search, each with its target and value, the chosen one
// marked. Global frame (the pitch as the renderer draws it).
#pragma once
#include <string>
#include <vector>

#include "sim/vec2.hpp"

namespace agents {

struct PlanView {
  struct Option {
    enum class Kind { Pass, Shot, Dribble, Other };
    Kind kind = Kind::Other;
    std::string label;  ///< e.g. "pass 11 lead 2"
    sim::Vec2 to;       ///< the target (the ball's or the player's)
    double value = 0.0; ///< the planner's Q of the option
    bool chosen = false;
  };
  int unum = 0;
  bool holder = false;  ///< the agent had the ball at its feet
  sim::Vec2 from;       ///< the agent (the ball when it holds it)
  std::vector<Option> options;  ///< best first
};

}  // namespace agents
