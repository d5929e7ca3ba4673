#include "agents/skills/hold.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "agents/skills/opponent_reach.hpp"

namespace agents::skills {
namespace {

/// Reach margin (m) beyond which an opponent no longer lowers a place's value.
constexpr double kSafetyCap = 1.0;
/// Weight of the comfort terms below (a ball that stays, slow, no kick, in front) at places
/// with less margin than kSafetyCap: under pressure the margin decides.
constexpr double kPressedComfort = 0.25;
/// Value (in metres of margin) of a ball that stays kickable one more cycle unkicked.
constexpr double kStaysBonus = 0.1;
/// Value per m/cycle of the ball's leftover speed (negative: a slow ball is easier to keep).
constexpr double kSpeedWeight = -0.2;
/// Value of leaving the body free this cycle (no kick needed).
constexpr double kNoKickBonus = 0.05;
/// Value of a place in front of the body (times the cosine of its angle), where the next
/// kick is strongest.
constexpr double kFrontWeight = 0.05;
/// Share of the largest push at the next place that may go into stopping the ball there:
/// a faster ball could not be kept next cycle.
constexpr double kControlShare = 0.8;
/// Value lost by a place whose ball could not be kept next cycle (above any other term).
constexpr double kUncontrolledPenalty = 100.0;
/// Reach margin given to a place when no opponent is near.
constexpr double kNoOpponent = 1.0e9;

}  // namespace

HoldPlan hold_ball(const KickArea& area, const Mover& me, const BallState& ball, std::span<const Mover> opponents) {
  const sim::ServerParams& sp = area.sp();
  const sim::PlayerType& type = area.type();
  HoldPlan best;
  const sim::Vec2 rel0 = ball.pos - me.pos;
  if (rel0.r() > area.kickable_dist()) return best;
  const sim::Vec2 p1 = drifted(me, 1), p2 = drifted(me, 2);
  const double inner = area.collision_dist() + kBodyClearance;
  const double outer = area.kickable_dist() - kEdgeClearance;
  const double c = std::cos(me.body), s = std::sin(me.body);
  double best_value = -1e18;
  std::vector<ReachDisc> discs;
  for (const Mover& o : opponents) discs.push_back(reach_disc(sp, o, 1));

  // Values a ball at b next cycle (velocity v stored then); `kicked` says whether it needs a kick.
  const auto consider = [&](sim::Vec2 b, sim::Vec2 w, bool kicked) {
    const double d1 = (b - p1).r();
    if (d1 < inner || d1 > outer) return;
    double safety = kNoOpponent;
    for (const ReachDisc& d : discs) safety = std::min(safety, d.margin(b));
    const sim::Vec2 v = w * sp.ball_decay;
    const double d2 = (b + v - p2).r();
    const bool stays = d2 >= inner && d2 <= outer;
    const sim::Vec2 rel = b - p1;
    const double front = (rel.x * c + rel.y * s) / d1;
    const bool controllable =
        stays || v.r() <= kControlShare * max_kick_accel(sp, type, rel, me.body, (-v).th());
    const double comfort =
        (stays ? kStaysBonus : 0.0) + kSpeedWeight * v.r() + (kicked ? 0.0 : kNoKickBonus) + kFrontWeight * front;
    const double value = std::min(safety, kSafetyCap) + comfort * (safety >= kSafetyCap ? 1.0 : kPressedComfort) -
                         (controllable ? 0.0 : kUncontrolledPenalty);
    if (value <= best_value) return;
    const sim::Vec2 push = w - ball.vel;
    std::optional<sim::Command> cmd;
    if (kicked) {
      if (push.r() > max_kick_accel(sp, type, rel0, me.body, push.th()) * (1.0 + 1e-9)) return;
      cmd = kick_for_accel(sp, type, rel0, me.body, push);
      if (!cmd) return;
    }
    best_value = value;
    best.valid = true;
    best.kick = kicked;
    if (cmd) best.command = *cmd;
    best.ball_next = b;
    best.ball_vel_next = v;
    best.safety = safety;
  };

  consider(ball.pos + ball.vel, ball.vel, false);
  for (const KickPlace& place : area.places()) {
    const sim::Vec2 b = p1 + sim::Vec2{place.rel.x * c - place.rel.y * s, place.rel.x * s + place.rel.y * c};
    const sim::Vec2 w = b - ball.pos;
    if (w.r() > sp.ball_speed_max) continue;
    consider(b, w, true);
  }
  return best;
}

}  // namespace agents::skills
