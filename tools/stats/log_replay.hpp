// The steps of a match as its rcg log shows them: the sim::World after every logged step,
// with what the statistics read and the log holds only indirectly rebuilt:
//  - enabled: the STAND bit (a red-carded player is written with his cards but off the field);
//  - yellow_cards: 1 while the YELLOW_CARD bit is set (a second yellow clears it and sets
//    RED_CARD, as the live count stops at 1 then), 0 otherwise;
//  - ball_holder: the goalie whose catch counter rose without CATCH_FAULT in a step that
//    ended in a free kick, until a kick or a tackle reaches the ball, a step starts in a
//    stoppage mode, he is sent off, or a half ends (as the simulator keeps it).
// The log leaves out the steps that end in before_kick_off (the wait before the kick-off of
// each half, spec §11.1): where show times jump, one before_kick_off world stands for them,
// holding the previous step's players and ball. Everything else is the show line's value
// (positions and velocities as written, to 1e-4).
#pragma once
#include <functional>

#include "sim/log/rcg_reader.hpp"
#include "sim/params.hpp"
#include "sim/world.hpp"

namespace pitch {

/// Calls `observe` with each step's world in log order (see above).
void replay_log(const sim::RcgLog& log, const sim::Params& params,
                const std::function<void(const sim::World&)>& observe);

}  // namespace pitch
