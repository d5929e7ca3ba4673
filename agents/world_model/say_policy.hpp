// What a player tells its team this cycle (say_codec.hpp), decided from its own belief alone
// so that every teammate applies the same rule. Each listener fully hears one teammate
// message per cycle (hear_max = hear_decay = 1, spec §8.9), so the team should speak with
// few voices: the one who sees the ball best speaks, else players take turns.
#pragma once
#include <optional>
#include <string>

#include "agents/world_model/say_codec.hpp"
#include "agents/world_model/world_model.hpp"

namespace agents::world_model {

/// Teammates seen at most this many cycles ago count as "there" when deciding who is nearest the ball.
inline constexpr int kSayMateFreshCycles = 3;

/// What `wm` tells, whether or not it is its turn: its position and, when it saw (or heard
/// of) the ball within kMaxSayBallAge cycles with a spread under kSayMaxBallSigma, the ball.
SayMessage say_message(const WorldModel& wm);

/// The message to say this cycle, or nothing: when the player saw the ball this cycle and no
/// teammate seen within kSayMateFreshCycles is believed nearer to it; otherwise when it is its
/// turn (unum == time mod 11 + 1) and it knows where it is. Play modes where nobody moves
/// (before_kick_off, time_over) say nothing.
std::optional<std::string> say_this_cycle(const WorldModel& wm);

}  // namespace agents::world_model
