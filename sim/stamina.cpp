// The v13+ stamina and capacity model (spec §5): recovery after each step and recoverAll.
#include <algorithm>

#include "sim/simulator.hpp"

namespace sim {

void Simulator::update_stamina(Player& p) {
  const ServerParams& sp = model_->params.server;
  const PlayerType& t = type_of(p);
  // 1. Recovery only ever decreases within a half.
  if (p.stamina <= sp.recover_dec_thr * sp.stamina_max) {
    if (p.recovery > sp.recover_min) p.recovery -= sp.recover_dec;
    p.recovery = std::max(p.recovery, sp.recover_min);
  }
  // 2./3. Effort.
  if (p.stamina <= sp.effort_dec_thr * sp.stamina_max) {
    if (p.effort > t.effort_min) p.effort -= sp.effort_dec;
    p.effort = std::max(p.effort, t.effort_min);
  }
  if (p.stamina >= sp.effort_inc_thr * sp.stamina_max) {
    if (p.effort < t.effort_max) {
      p.effort += sp.effort_inc;
      p.effort = std::min(p.effort, t.effort_max);
    }
  }
  // 4. Stamina gain, limited by the remaining capacity.
  double inc = std::min(p.recovery * t.stamina_inc_max, sp.stamina_max - p.stamina);
  if (sp.stamina_capacity >= 0.0) inc = std::min(inc, p.capacity);
  p.stamina = std::min(p.stamina + inc, sp.stamina_max);
  if (sp.stamina_capacity >= 0.0) p.capacity = std::max(0.0, p.capacity - inc);
}

void Simulator::recover(Player& p) {
  const ServerParams& sp = model_->params.server;
  p.stamina = sp.stamina_max;
  p.recovery = sp.recover_init;
  p.effort = type_of(p).effort_max;
  p.capacity = sp.stamina_capacity;
  p.hear_capacity_our = p.hear_capacity_opp = sp.hear_max;
}

void Simulator::recover_all() {
  finish_previous_step();
  for (Player& p : world_.players)
    if (p.enabled) recover(p);
}

}  // namespace sim
