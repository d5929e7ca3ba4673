#include "agents/team_play/vision.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "agents/world_model/action_model.hpp"

namespace agents::team_play {
namespace {

/// Neck directions tried, this many degrees apart.
constexpr double kNeckStepDeg = 10.0;
/// Weight of the ball's age against one player's.
constexpr double kBallWeight = 6.0;
/// Ages count up to this many cycles (an object unseen for longer is as stale as can be).
constexpr int kMaxAge = 20;
/// Players further than this count half.
constexpr double kFarPlayer = 30.0;
/// The most neck directions tried (a neck range of 360° in kNeckStepDeg steps).
constexpr int kMaxNeckSteps = 36;

double next_body(const world_model::OwnFrame& f, const std::optional<sim::Command>& body) {
  const world_model::PlayerView& me = f.me();
  if (body && body->type == sim::CommandType::Turn)
    return world_model::turned_body(*me.type, f.sp(), me.body, body->a, me.vel.r());
  return me.body;
}

}  // namespace

double best_neck_direction(const world_model::OwnFrame& f, const std::optional<sim::Command>& body) {
  const sim::ServerParams& sp = f.sp();
  const world_model::PlayerView& me = f.me();
  const double min_neck = sim::deg2rad(sp.minneckang), max_neck = sim::deg2rad(sp.maxneckang);
  const double body_next = next_body(f, body);
  const sim::Vec2 eye = me.pos + me.vel;
  if (!f.ball_known || f.ball_lost) return f.neck > 0.0 ? min_neck : max_neck;  // sweep for it
  const double half = f.wm->view_half_angle(sp);
  // Slightly inside the cone's edge, for the belief's slack.
  const double inside = std::max(0.0, half - sim::deg2rad(5.0));
  const sim::Vec2 ball_next = f.ball + f.ball_vel;
  const double ball_dir = sim::normalize_angle((ball_next - eye).th() - body_next);
  const double ball_dist = (ball_next - eye).r();
  const bool must_see_ball = f.ball_age + 1 >= kBallSeeEvery || ball_dist < kNearBallDistance;

  // The neck directions tried, kNeckStepDeg apart over the neck's range; each object adds
  // its weight to the directions that keep it inside the cone (|rel - neck| <= inside,
  // round the circle either way; "always seen" within visible_distance), as a running sum.
  const int steps = std::clamp(static_cast<int>(std::round((max_neck - min_neck) / sim::deg2rad(kNeckStepDeg))), 1,
                               kMaxNeckSteps);
  const double step = (max_neck - min_neck) / steps;
  using Deltas = std::array<double, kMaxNeckSteps + 2>;
  Deltas delta{}, ball_delta{};  // the players' weights; the ball's, on its own (it may have to be seen)
  auto add = [&](Deltas& into, sim::Vec2 to, double weight) {
    if (to.r() < sp.visible_distance) {
      into[0] += weight;
      into[static_cast<std::size_t>(steps + 1)] -= weight;
      return;
    }
    const double c = sim::normalize_angle(to.th() - body_next - min_neck);
    for (const double centre : {c, c + 2.0 * sim::kPi}) {
      const int lo = std::max(0, static_cast<int>(std::ceil((centre - inside) / step)));
      const int hi = std::min(steps, static_cast<int>(std::floor((centre + inside) / step)));
      if (lo > hi) continue;
      into[static_cast<std::size_t>(lo)] += weight;
      into[static_cast<std::size_t>(hi + 1)] -= weight;
    }
  };
  for (const auto* team : {&f.mates, &f.opps})
    for (const auto& p : *team) {
      if (!p.enabled || &p == &f.me()) continue;
      const sim::Vec2 to = p.pos + p.vel - eye;
      add(delta, to, (to.r() > kFarPlayer ? 0.5 : 1.0) * std::min(p.age + 1, kMaxAge));
    }
  add(ball_delta, ball_next - eye, 1.0);

  double best_score = -1.0, best = std::clamp(ball_dir, min_neck, max_neck);
  double players = 0.0, ball_in = 0.0;
  for (int i = 0; i <= steps; ++i) {
    players += delta[static_cast<std::size_t>(i)];
    ball_in += ball_delta[static_cast<std::size_t>(i)];
    const double neck = min_neck + step * i;
    const bool sees_ball = ball_in > 0.5;
    if (must_see_ball && !sees_ball) continue;
    double score = (sees_ball ? kBallWeight * std::min(f.ball_age + 1, kMaxAge) : 0.0) + players;
    // Ties go to the direction nearer the ball.
    score -= 1e-3 * std::fabs(sim::normalize_angle(neck - ball_dir));
    if (score > best_score) {
      best_score = score;
      best = neck;
    }
  }
  return best;
}

std::optional<sim::Command> choose_neck(const world_model::OwnFrame& f, const std::optional<sim::Command>& body) {
  const double target = best_neck_direction(f, body);
  const double moment = sim::rad2deg(target - f.neck);
  if (std::fabs(moment) < 1.0) return std::nullopt;
  return sim::Command::turn_neck(moment);
}

std::optional<sim::Command> choose_view(const world_model::OwnFrame& f) {
  const bool near = f.ball_known && !f.ball_lost && (f.ball - f.me().pos).r() < kNearBallDistance;
  const sim::ViewWidth wanted = near ? sim::ViewWidth::Narrow : sim::ViewWidth::Normal;
  if (wanted == f.view_width) return std::nullopt;
  return sim::Command::change_view(wanted);
}

}  // namespace agents::team_play
