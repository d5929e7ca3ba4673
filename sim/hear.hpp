// hear (spec §8.9, rcss AudioSenderPlayerv8): what one listener hears of the says of the cycle
// just simulated. Its own messages come first, then the other players' in the server's order of
// delivery: the attentionto target's messages first, the rest in a uniformly random order; each
// full message from a teammate (an opponent) uses hear_decay of the listener's teammate
// (opponent) capacity, and a message beyond capacity is dropped, or sent in the short form
// when partial hearing is on for the speaker's side.
#pragma once
#include <array>
#include <vector>

#include "sim/percept.hpp"
#include "sim/rng.hpp"
#include "sim/simulator.hpp"

namespace sim {

/// The listener's (ear ...) settings, by the speaker's side (rcss default: complete on, partial off);
/// the ear command sets them in the Player (Simulator::do_ear).
struct Ear {
  std::array<bool, 2> complete{true, true};  ///< [left, right]
  std::array<bool, 2> partial{false, false};
};

/// Referee announcements as (hear T referee MSG), in the order they were made.
void append_referee_hears(const std::vector<RefereeMessage>& announcements, std::vector<Hear>& out);

/// Appends to `out` what player `slot` hears of sim.said(). The range test (audio_cut_dist)
/// measures between `say_pos` (the players' positions when the says were made); the direction
/// uses the post-step positions and the listener's body. Random choices draw from `rng` (the
/// listener's see stream), and the listener's hear capacities are used up in the world.
void make_hears(Simulator& sim, int slot, const std::array<Vec2, kNumPlayers>& say_pos, const Ear& ear,
                Rng& rng, std::vector<Hear>& out);

}  // namespace sim
