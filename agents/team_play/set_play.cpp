#include "agents/team_play/set_play.hpp"

#include <cmath>

#include "agents/world_model/situation.hpp"
#include "sim/field.hpp"

namespace agents::team_play {
namespace {

namespace field = sim::field;
using world_model::Situation;

// Our corner kick: where the forwards (9, 10, 11) wait, relative to the corner's side.
constexpr std::array<sim::Vec2, 3> kCornerTargets = {{{46.0, 4.0}, {41.5, 0.0}, {45.0, -5.0}}};

sim::Vec2 push_out_of_circle(sim::Vec2 p, sim::Vec2 ball, double radius) {
  const sim::Vec2 from_ball = p - ball;
  if (from_ball.r() >= radius) return p;
  // Step back towards our own goal when standing on the ball.
  const sim::Vec2 dir = from_ball.r() < 1e-6 ? sim::Vec2{-1.0, 0.0} : from_ball;
  return ball + dir.normalized(radius);
}

bool is_goal_kick_mode(sim::PlayMode m) { return m == sim::PlayMode::GoalKick_Left || m == sim::PlayMode::GoalKick_Right; }
bool is_corner_mode(sim::PlayMode m) { return m == sim::PlayMode::CornerKick_Left || m == sim::PlayMode::CornerKick_Right; }

}  // namespace

bool in_own_penalty_area(sim::Vec2 p, double margin) {
  return p.x <= -field::kPenaltyAreaFrontX - margin && p.x >= -field::kPitchHalfLength - 1.0 &&
         std::fabs(p.y) <= field::kPenaltyAreaHalfWidth - margin;
}

bool in_their_penalty_area(sim::Vec2 p, double margin) {
  return p.x >= field::kPenaltyAreaFrontX - margin && std::fabs(p.y) <= field::kPenaltyAreaHalfWidth + margin;
}

sim::Vec2 set_play_position(int unum, sim::PlayMode mode, sim::Side side, sim::Vec2 ball, double offside_x) {
  const Situation s = world_model::situation_of(mode, side);
  const bool ours = s == Situation::OurSetPlay || s == Situation::TheirOffence;
  const Role role = role_of(unum);
  if (role.line == Line::Goalie) return kGoalieHome;
  if (ours) {
    if (is_corner_mode(mode) && role.line == Line::Forward) {
      sim::Vec2 t = kCornerTargets[static_cast<std::size_t>(role.index)];
      if (ball.y < 0.0) t.y = -t.y;  // near post first: mirror for a corner on the left
      return t;
    }
    return strategic_position(unum, ball, Layout::Attack, offside_x);
  }
  sim::Vec2 p = strategic_position(unum, ball, Layout::Defend, offside_x);
  if (is_goal_kick_mode(mode) && in_their_penalty_area(p, 1.0)) p.x = field::kPenaltyAreaFrontX - 2.0;
  return push_out_of_circle(p, ball, kSetPlayClearance);
}

int set_play_taker(const std::array<int, sim::kTeamSize>& reach_cycles, sim::PlayMode mode, bool goalie_holds) {
  if (goalie_holds || is_goal_kick_mode(mode)) return 1;
  int best = 0;
  for (int unum = 2; unum <= sim::kTeamSize; ++unum) {
    const int c = reach_cycles[static_cast<std::size_t>(unum - 1)];
    if (c < 0) continue;
    if (best == 0 || c < reach_cycles[static_cast<std::size_t>(best - 1)]) best = unum;
  }
  return best;
}

}  // namespace agents::team_play
