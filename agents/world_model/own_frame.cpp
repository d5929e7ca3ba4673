#include "agents/world_model/own_frame.hpp"

#include <algorithm>

namespace agents::world_model {

bool OwnFrame::kickable(const PlayerView& p) const {
  if (!p.enabled) return false;
  const double area = p.kickable_area(sp().ball_size);
  return (ball - p.pos).r2() <= area * area;
}

OwnFrame make_own_frame(const AgentInput& input, const world_model::WorldModel& wm) {
  OwnFrame f;
  f.input = &input;
  f.wm = &wm;
  f.side = input.side;
  f.sign = input.side == sim::Side::Right ? -1.0 : 1.0;
  f.self_unum = input.unum;
  f.play_mode = wm.mode();
  f.our_goalie_holds = wm.our_goalie_holds();
  f.shootout_goal_x = wm.play().shootout_goal_x;

  const world_model::BallBelief& b = wm.ball();
  f.ball = f.to_own(b.pos);
  f.ball_vel = f.to_own(b.vel);
  f.ball_known = b.known;
  f.ball_lost = b.lost;
  f.ball_age = b.pos_age;

  const world_model::SelfBelief& s = wm.self();
  f.catch_ban = s.catch_ban;
  f.located = s.located;
  f.neck = s.neck;
  f.view_width = s.view_width;
  for (int unum = 1; unum <= sim::kTeamSize; ++unum) {
    const std::size_t i = static_cast<std::size_t>(unum - 1);
    PlayerView& m = f.mates[i];
    m.unum = unum;
    m.type = &input.teammate_type(unum);
    m.effort = m.type->effort_max;
    if (unum == input.unum) {
      m.enabled = !s.red_card;
      m.goalie = input.goalie;
      m.pos = f.to_own(s.pos);
      m.vel = f.to_own(s.vel);
      m.body = f.angle_to_own(s.body);
      m.stamina = s.stamina;
      m.recovery = s.recovery;
      m.effort = s.effort;
    } else {
      const world_model::PlayerBelief& p = wm.teammates()[i];
      m.enabled = p.seen && p.age <= kForgetCycles;
      // The team's own line-up: unum 1 is our goalie (Team::make_squad).
      m.goalie = p.goalie || unum == 1;
      m.pos = f.to_own(p.pos);
      m.vel = f.to_own(p.vel);
      m.body = f.angle_to_own(p.body);
      m.age = p.age;
      m.action = p.action;
    }
    const world_model::PlayerBelief& o = wm.opponents()[i];
    PlayerView& v = f.opps[i];
    v.unum = unum;
    const int type = wm.opponent_type(unum);
    v.type = &input.type(type >= 0 ? type : 0);
    v.effort = v.type->effort_max;
    v.enabled = o.seen && o.age <= kForgetCycles;
    v.goalie = o.goalie;
    v.pos = f.to_own(o.pos);
    v.vel = f.to_own(o.vel);
    v.body = f.angle_to_own(o.body);
    v.age = o.age;
    v.action = o.action;
  }
  return f;
}

double offside_line(const OwnFrame& f) {
  // The two largest opponent x, starting from 0 as the referee does.
  double first = 0.0, second = 0.0;
  for (const PlayerView& p : f.opps) {
    if (!p.enabled) continue;
    if (p.pos.x > first) {
      second = first;
      first = p.pos.x;
    } else if (p.pos.x > second) {
      second = p.pos.x;
    }
  }
  return std::max(second, f.ball.x);
}

}  // namespace agents::world_model
