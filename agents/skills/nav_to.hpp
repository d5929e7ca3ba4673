// NavTo (spec wrighteagle-agents §6.3 GoToPoint, §6.4): the one body command that moves a
// player toward a point, taken from the reach model, so that its arrival agrees with the
// model's count. The model chooses among turning, dashing forward, turning the back and
// dashing backward, and dashing sideways in any rcss direction (omni-dash) where that is
// faster; every dash is capped by the stamina rule (stamina_budget.hpp). Once within the
// precision the command holds the player at the point.
#pragma once
#include "agents/skills/mover.hpp"
#include "agents/skills/reach.hpp"
#include "sim/command.hpp"
#include "sim/params.hpp"

namespace agents::skills {

/// The command and the plan it starts.
struct NavPlan {
  sim::Command command;
  Reach reach;  ///< cycles 0: arrived, and the command holds the player near the point
};

/// The command toward `goal`. Arrived: a dash that puts the next position nearest the point
/// (within the stamina cap). Beyond the reach horizon (no plan arrives): a turn toward the
/// point when it lies more than 30° off the body, else a dash toward it.
NavPlan nav_plan(const Mover& me, const ReachGoal& goal, const sim::ServerParams& sp, const DashPolicy& policy = {});

/// The command toward `goal` to be met at cycle `deadline` (an interception: the ball is
/// there then), from the plan reach_by finds; as nav_plan when there is none.
NavPlan nav_plan_by(const Mover& me, const ReachGoal& goal, int deadline, const sim::ServerParams& sp,
                    const DashPolicy& policy = {});

/// NavTo(point, precision, power): the command that brings the centre within `precision`
/// of `point`, dashing at most `power` (stamina-capped).
inline sim::Command nav_to(const Mover& me, sim::Vec2 point, double precision, double power,
                           const sim::ServerParams& sp) {
  DashPolicy policy;
  policy.power = power;
  return nav_plan(me, ReachGoal{point, precision, false}, sp, policy).command;
}

}  // namespace agents::skills
