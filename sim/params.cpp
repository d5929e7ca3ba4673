#include "sim/params.hpp"

#include <algorithm>

namespace sim {
namespace {

// (int)(seconds * 1000 / (simulator_step / slow_down_factor) + 0.5), held inside int: validate()
// refuses the values that reach the bounds (a zero step gives +inf, NaN gives 0).
int cycles_of(int seconds, int simulator_step, int slow_down_factor) {
  const double v = seconds * 1000.0 / (simulator_step / static_cast<double>(slow_down_factor)) + 0.5;
  if (!(v == v)) return 0;
  return static_cast<int>(std::clamp(v, -2147483648.0, 2147483647.0));
}

}  // namespace

int ServerParams::half_time_cycles() const { return cycles_of(half_time, simulator_step, slow_down_factor); }

int ServerParams::extra_half_time_cycles() const {
  return cycles_of(extra_half_time, simulator_step, slow_down_factor);
}

}  // namespace sim
