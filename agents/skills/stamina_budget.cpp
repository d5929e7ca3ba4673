#include "agents/skills/stamina_budget.hpp"

#include <algorithm>
#include <cmath>

namespace agents::skills {
namespace {

/// Stamina a negative-power dash uses per unit of |power| (both legs need −power each,
/// against power/2 each for a positive power).
constexpr double kNegativePowerCost = 2.0;

}  // namespace

double stamina_floor(const sim::ServerParams& sp) {
  return sp.recover_dec_thr * sp.stamina_max + kStaminaFloorMargin;
}

double stamina_capped_power(const Mover& m, double wanted, const sim::ServerParams& sp) {
  const double power = std::clamp(wanted, sp.min_dash_power, sp.max_dash_power);
  const double budget = std::max(0.0, m.stamina - stamina_floor(sp));
  if (power < 0.0) return -std::min(-power, budget / kNegativePowerCost);
  return std::min(power, budget);
}

}  // namespace agents::skills
