// TimeRef (spec §7.2): half time, extra halves and the end of the match.
#include "sim/referee/components.hpp"

namespace sim::referee {

void TimeRef::analyse() {
  const PlayMode pm = core_.mode();
  if (pm == PlayMode::BeforeKickOff || pm == PlayMode::TimeOver || is_stoppage_mode(pm)) return;

  const int ht = core_.half_time();
  if (ht <= 0) return;  // a negative half_time means "no time limit"
  const ServerParams& sp = core_.sp();
  const int normal_time = ht * sp.nr_normal_halfs;
  const int maximum_time = normal_time + core_.extra_half_time() * sp.nr_extra_halfs;
  const int t = core_.world().time;
  const bool level = core_.point(Side::Left) == core_.point(Side::Right);

  if (t >= maximum_time) {
    if (sp.penalty_shoot_outs && level) return;  // PenaltyRef takes over
    core_.announce("time_up");
    core_.change_mode(PlayMode::TimeOver);
    return;
  }
  if (t >= normal_time) {
    const int extra_count = (half_time_count_ + 1) - sp.nr_normal_halfs;
    if (!core_.team_enabled(Side::Left) || !core_.team_enabled(Side::Right)) {
      core_.announce("time_up_without_a_team");
      core_.change_mode(PlayMode::TimeOver);
      return;
    }
    if (sp.golden_goal && !level) {
      core_.announce("time_up");
      core_.change_mode(PlayMode::TimeOver);
      return;
    }
    if (t >= normal_time + core_.extra_half_time() * extra_count) {
      // At the end of normal time a decided match ends; otherwise another extra half.
      if (extra_count == 0 && !level) {
        core_.announce("time_up");
        core_.change_mode(PlayMode::TimeOver);
      } else {
        ++half_time_count_;
        core_.announce("time_extended");
        const Side kick_off = half_time_count_ % 2 == 0 ? Side::Left : Side::Right;
        core_.call_half_time(kick_off, half_time_count_);
        core_.place_players_in_their_field();
      }
    }
    return;
  }
  if (t >= ht * (half_time_count_ + 1)) {
    ++half_time_count_;
    const Side kick_off = half_time_count_ % 2 == 0 ? Side::Left : Side::Right;
    core_.announce("half_time");
    core_.call_half_time(kick_off, half_time_count_);
    core_.place_players_in_their_field();
  }
}

}  // namespace sim::referee
