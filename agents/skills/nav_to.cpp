#include "agents/skills/nav_to.hpp"

#include <cmath>

#include "agents/skills/body_physics.hpp"

namespace agents::skills {
namespace {

/// Without a plan, a point further off the body than this (rad) is turned to first.
constexpr double kFallbackTurnAngle = sim::deg2rad(30.0);

sim::Command dash_command(const Mover& me, const ReachGoal& goal, const DashPolicy& policy,
                          const sim::ServerParams& sp) {
  const DashStep d = dash_toward(me, goal.point, goal.radius, Hemisphere::Any, policy, sp);
  return sim::Command::dash(d.power, d.dir);
}

/// The command that starts plan `r`: its first command; the hold when arrived (or idle:
/// what is sent is then ignored); a fallback when there is no plan.
NavPlan command_for(const Mover& me, const ReachGoal& goal, const Reach& r, const sim::ServerParams& sp,
                    const DashPolicy& policy) {
  NavPlan plan;
  plan.reach = r;
  if (r.first) {
    plan.command = *r.first;
  } else if (r.reachable()) {
    plan.command = dash_command(me, goal, policy, sp);
  } else {
    const sim::Vec2 to = goal.point - (me.pos + me.vel);
    const double error = sim::normalize_angle(to.th() - me.body);
    plan.command = std::fabs(error) > kFallbackTurnAngle ? sim::Command::turn(turn_moment(me, error, sp))
                                                          : dash_command(me, goal, policy, sp);
  }
  return plan;
}

}  // namespace

NavPlan nav_plan(const Mover& me, const ReachGoal& goal, const sim::ServerParams& sp, const DashPolicy& policy) {
  return command_for(me, goal, reach(me, goal, sp, policy, kReachHorizon), sp, policy);
}

NavPlan nav_plan_by(const Mover& me, const ReachGoal& goal, int deadline, const sim::ServerParams& sp,
                    const DashPolicy& policy) {
  const Reach r = reach_by(me, goal, deadline, sp, policy);
  if (!r.reachable()) return nav_plan(me, goal, sp, policy);
  return command_for(me, goal, r, sp, policy);
}

}  // namespace agents::skills
