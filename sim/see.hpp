// The see message (spec §8.2–§8.7): when a player gets one, and what it holds. make_see
// (declared in sim/perceive.hpp) is the one-call form for the cycle loop; the pieces below let a
// caller drive the schedule itself (classic mode, replays) and reuse one See's storage.
#pragma once
#include "sim/percept.hpp"
#include "sim/rng.hpp"
#include "sim/simulator.hpp"

namespace sim {

/// The see interval of `p` in schedule tries: synch-see narrow 1, normal 2, wide 3 (cycles);
/// classic narrow 2, normal 4, wide 8 tries of 37.5 ms, halved (integer division) for low quality.
int see_interval(const Player& p);

/// One try of the see schedule: the counter counts the try; when it reaches the interval a see
/// is due and the counter restarts at 0. Returns whether a see is due.
bool see_try(Player& p);

/// Classic mode (pre-v18 clients that never sent (synch_see)): rcssserver tries every 37.5 ms
/// on its 10 ms clock, i.e. at 0, 40, 80 | 120, 150, 190 | 230, 270 ms of each 300 ms, so a
/// cycle holds 3, 3 or 2 tries. The cycle's commands are read at +60 ms (synch mode), so some
/// tries fall after them and before the next step.
struct ClassicSeeTries {
  int after_step = 0;      ///< tries between the step and the cycle's commands
  int after_commands = 0;  ///< tries between the commands and the next step
};
/// The tries of a cycle whose step lies `phase` (0, 1, 2) steps into the 300 ms period.
ClassicSeeTries classic_see_tries(int phase);
/// The phase make_see uses for a cycle: (time + stoppage) mod 3, i.e. the steps so far. (rcss's
/// phase also depends on the warm-up steps before round 0, which pitch does not model.)
int classic_see_phase(const World& world);

/// The see of `slot` from the current state, without touching the schedule: the view cone,
/// quantized (or Gaussian) distances, change terms, names, lines (spec §8.3–§8.7). Random
/// choices draw from `see_rng` (decide(): only when 0 < p < 1; pointing noise). `out.objects`
/// keeps its capacity, so a reused See costs no allocation.
void build_see(const Simulator& sim, int slot, Rng& see_rng, See& out);

/// make_see into a caller-owned See: runs this cycle's tries for `slot` (one in synch-see mode;
/// the after-step tries in classic mode) and builds the see into `out` when one is due.
/// Returns whether one was due. In classic mode two due tries in one part of a cycle (narrow
/// low) yield one see, as both would show the same state.
bool make_see_into(Simulator& sim, int slot, Rng& see_rng, See& out);

/// Classic mode only: the tries between the cycle's commands and the next step; such a see shows
/// the view mode just set but the body and neck committed by the last step, and carries the
/// current time. False (and no try) for synch-see players.
bool make_classic_see_after_commands(Simulator& sim, int slot, Rng& see_rng, See& out);

/// The noisy distance of the quantization model (spec §8.4): `dist` the true distance,
/// `focus_dist` the distance from the focus point, `qstep` quantize_step or quantize_step_l.
double quantized_see_distance(double dist, double focus_dist, double qstep);

}  // namespace sim
