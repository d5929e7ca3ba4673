// The pointing arm as sense_body and fullstate report it (spec §4.11, rcss Arm): its timer
// counts steps since the last pointto, starting at point_to_duration.
#pragma once
#include "sim/params.hpp"
#include "sim/world.hpp"

namespace sim {

struct ArmState {
  int cycles_till_movable = 0;  ///< point_to_ban - timer while not movable, else 0
  int cycles_till_expires = 0;  ///< point_to_duration - timer while pointing, else 0
  bool pointing = false;        ///< timer < point_to_duration
  Vec2 rel_target;              ///< target relative to the committed head while pointing, else (0, 0)
};

inline ArmState arm_state(const Player& p, const ServerParams& sp) {
  ArmState a;
  a.cycles_till_movable = p.arm_timer >= sp.point_to_ban ? 0 : sp.point_to_ban - p.arm_timer;
  a.pointing = p.arm_timer < sp.point_to_duration;
  a.cycles_till_expires = a.pointing ? sp.point_to_duration - p.arm_timer : 0;
  if (a.pointing) a.rel_target = (p.arm_target - p.pos).rotated(-(p.body + p.neck));
  return a;
}

}  // namespace sim
