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

  // Each object once: its direction relative to the body after this cycle's command (or
  // "always seen", inside visible_distance), and the weight of its age.
  struct Seen {
    double dir;
    bool close;
    double weight;
  };
  std::array<Seen, 2 * sim::kTeamSize> objects{};
  int n = 0;
  auto add = [&](const world_model::PlayerView& p) {
    if (!p.enabled || &p == &f.me()) return;
    const sim::Vec2 to = p.pos + p.vel - eye;
    const double w = to.r() > kFarPlayer ? 0.5 : 1.0;
    objects[static_cast<std::size_t>(n++)] = {to.th() - body_next, to.r() < sp.visible_distance,
                                              w * std::min(p.age + 1, kMaxAge)};
  };
  for (const auto& p : f.mates) add(p);
  for (const auto& p : f.opps) add(p);
  const sim::Vec2 to_ball = ball_next - eye;
  const double ball_rel = to_ball.th() - body_next;
  const bool ball_close = to_ball.r() < sp.visible_distance;

  double best_score = -1.0, best = std::clamp(ball_dir, min_neck, max_neck);
  const int steps = static_cast<int>(std::round((max_neck - min_neck) / sim::deg2rad(kNeckStepDeg)));
  for (int i = 0; i <= steps; ++i) {
    const double neck = min_neck + (max_neck - min_neck) * i / std::max(1, steps);
    auto in_view = [&](double rel, bool close) { return close || std::fabs(sim::normalize_angle(rel - neck)) <= inside; };
    const bool sees_ball = in_view(ball_rel, ball_close);
    if (must_see_ball && !sees_ball) continue;
    double score = sees_ball ? kBallWeight * std::min(f.ball_age + 1, kMaxAge) : 0.0;
    for (int k = 0; k < n; ++k) {
      const Seen& o = objects[static_cast<std::size_t>(k)];
      if (in_view(o.dir, o.close)) score += o.weight;
    }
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
