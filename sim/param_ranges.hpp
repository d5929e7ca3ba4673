// The valid ranges of the parameters whose bad values would break the simulation
// (a zero step, a decay above 1, a probability of 2, an empty type table, a
// minimum above its maximum). Parameters without a rule accept any value of their kind.
#pragma once
#include <span>
#include <string>
#include <string_view>

#include "sim/param_table.hpp"

namespace sim {

/// The allowed interval of one parameter.
enum class ParamRange {
  Positive,     ///< > 0
  NonNegative,  ///< >= 0
  Unit,         ///< in [0, 1]
  AtLeastOne,   ///< >= 1
  TypeCount,    ///< in [1, 1000]: the size of the player-type table
  HalfSeconds,  ///< in [1, 86400]: a half of a day at most (0 would never end: rcss's "no time limit")
  ExtraSeconds, ///< in [0, 86400]: an extra half
  HalfCount,    ///< in [0, 100]: halves of a match
  StepMs,       ///< in [1, 32767]: rcss sends simulator_step to monitors as a 16-bit integer
  SlowDown,     ///< in [1, 100]
  WaitCycles,   ///< in [0, 10000]: the referee's waits (kick-off, penalty phases)
  KickCount,    ///< in [0, 100]: penalty kicks
};

/// The longest match pitch plays, normal and extra halves together, in cycles (a default
/// match is 6000): longer ones are refused by validate() before the first step.
inline constexpr double kMaxMatchCycles = 1000000.0;

struct ParamRangeRule {
  ParamSection section;
  std::string_view name;
  ParamRange range;
};

/// Two parameters that must satisfy low <= high (minpower <= maxpower, ...).
struct ParamOrderRule {
  ParamSection section;
  std::string_view low;
  std::string_view high;
};

/// Every single-parameter rule.
std::span<const ParamRangeRule> param_range_rules();

/// Every ordered pair.
std::span<const ParamOrderRule> param_order_rules();

/// "must be > 0", "must be in [0, 1]", ...
std::string_view range_description(ParamRange range);

/// Why `value` is out of range for `info` ("must be in [0, 1]"), or empty when it is
/// allowed or the parameter has no rule.
std::string range_violation(const ParamInfo& info, double value);

}  // namespace sim
