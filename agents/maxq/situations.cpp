#include "agents/maxq/situations.hpp"

#include "agents/team_play/formation.hpp"
#include "sim/field.hpp"
#include "sim/player_type.hpp"
#include "sim/rng.hpp"

namespace agents::maxq {

std::vector<PlannedSituation> sample_situations(std::uint64_t seed, int count, int depth, const sim::ServerParams& sp) {
  static const sim::PlayerType type;
  namespace field = sim::field;
  sim::Rng rng(seed, 0);
  std::vector<PlannedSituation> out;
  for (int n = 0; n < count; ++n) {
    PlannedSituation ps;
    ps.setup.sp = &sp;
    ps.setup.attack_depth = depth;
    SoccerState& s = ps.root;
    const sim::Vec2 ball{rng.drand(-45.0, 45.0), rng.drand(-30.0, 30.0)};
    for (int i = 0; i < kPlayers; ++i) {
      const bool mate = i < kOpponentBase;
      const int unum = (mate ? i : i - kOpponentBase) + 1;
      // Their homes in their frame: our frame turned by pi.
      const sim::Vec2 home = mate ? team_play::home_position(unum, ball, team_play::Layout::Attack)
                                  : -team_play::home_position(unum, -ball, team_play::Layout::Defend);
      s.pos[static_cast<std::size_t>(i)] = home + sim::Vec2{rng.drand(-4.0, 4.0), rng.drand(-4.0, 4.0)};
      PlayerInfo& info = ps.setup.players[static_cast<std::size_t>(i)];
      info.known = true;
      info.goalie = unum == 1;
      info.speed = type.player_speed_max;
      info.reach = info.goalie ? 1.6 : type.kickable_area(sp.ball_size);
    }
    int holder = 1;
    for (int i = 1; i < sim::kTeamSize; ++i)
      if ((s.pos[static_cast<std::size_t>(i)] - ball).r() < (s.pos[static_cast<std::size_t>(holder)] - ball).r()) holder = i;
    s.pos[static_cast<std::size_t>(holder)] = ball;
    s.holder = s.actor = holder;
    s.ball = ball;
    s.phase = Phase::Ours;
    s.key = SoccerDomain::hash(s);
    out.push_back(ps);
  }
  return out;
}

}  // namespace agents::maxq
