// The stamina rule of every dash the skills send (spec wrighteagle-agents §6.4, rcss §5):
// a dash never takes stamina down to recover_dec_thr·stamina_max (below which the server
// starts to cut the recovery for the rest of the half), with a margin above it. A dash of
// negative power costs double (rcss: a leg needs −power instead of power/2), so its power
// is held to half of what is left; a backward dash in v19 is a positive power at 180° and
// costs the same as a forward one.
#pragma once
#include "agents/skills/mover.hpp"
#include "sim/params.hpp"

namespace agents::skills {

/// Stamina kept above recover_dec_thr·stamina_max: a dash ends at least this far above it.
inline constexpr double kStaminaFloorMargin = 10.0;

/// The stamina no dash goes below: recover_dec_thr·stamina_max + kStaminaFloorMargin
/// (2410 with the defaults).
double stamina_floor(const sim::ServerParams& sp);

/// The dash power to send instead of `wanted` (its sign says forward or negative power):
/// |power| at most stamina − floor, half of that for a negative power, none at or below the
/// floor. A player that is already down there rests until it has recovered above it (a few
/// cycles: it recovers recovery·stamina_inc_max a cycle), instead of dashing on below
/// recover_dec_thr and losing recovery and effort for good. The result keeps the sign of
/// `wanted` and lies within [min_dash_power, max_dash_power].
double stamina_capped_power(const Mover& m, double wanted, const sim::ServerParams& sp);

}  // namespace agents::skills
