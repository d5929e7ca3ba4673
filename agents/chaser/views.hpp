// The shared views of the belief the chaser reasons on (agents/world_model: the own frame and
// the play mode as one side reads it), named in the chaser's namespace.
#pragma once
#include "agents/world_model/own_frame.hpp"
#include "agents/world_model/situation.hpp"

namespace agents::chaser {

using world_model::is_goal_kick;
using world_model::is_kick_off;
using world_model::kForgetCycles;
using world_model::make_own_frame;
using world_model::offside_line;
using world_model::OwnFrame;
using world_model::PlayerView;
using world_model::Situation;
using world_model::situation_of;

}  // namespace agents::chaser
