// fullstate (spec §8.8), filled into an existing struct so that a percept sent every cycle
// reuses its buffers; make_fullstate (sim/perceive.hpp) is the by-value form.
#pragma once
#include "sim/percept.hpp"
#include "sim/simulator.hpp"

namespace sim {

/// The whole true state as player `slot` gets it when server::fullstate_l/r is on for its side.
void fill_fullstate(const Simulator& sim, int slot, FullState& out);

/// True when server::fullstate_l (left) or fullstate_r (right) is on for that side.
bool fullstate_on(const ServerParams& sp, Side side);

}  // namespace sim
