#include "sim/params.hpp"

namespace sim {

int ServerParams::half_time_cycles() const {
  return static_cast<int>(half_time * 1000.0 / (simulator_step / static_cast<double>(slow_down_factor)) + 0.5);
}

int ServerParams::extra_half_time_cycles() const {
  return static_cast<int>(extra_half_time * 1000.0 / (simulator_step / static_cast<double>(slow_down_factor)) + 0.5);
}

}  // namespace sim
