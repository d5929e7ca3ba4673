#include "agents/chaser/look.hpp"

#include <algorithm>
#include <cmath>

#include "agents/world_model/action_model.hpp"

namespace agents::chaser {

std::optional<sim::Command> look_at_ball(const OwnFrame& f, const std::optional<sim::Command>& body) {
  const PlayerView& me = f.me();
  const sim::ServerParams& sp = f.sp();
  const double min_neck = sim::deg2rad(sp.minneckang), max_neck = sim::deg2rad(sp.maxneckang);
  double target = 0.0;
  if (!f.ball_known || f.ball_lost) {
    // Swing to the far end of the range: with the body turning too, the cone sweeps round.
    target = f.neck > 0.0 ? min_neck : max_neck;
  } else {
    double next_body = me.body;
    if (body && body->type == sim::CommandType::Turn)
      next_body = world_model::turned_body(*me.type, sp, me.body, body->a, me.vel.r());
    const sim::Vec2 to = (f.ball + f.ball_vel) - (me.pos + me.vel);
    target = std::clamp(sim::normalize_angle(to.th() - next_body), min_neck, max_neck);
  }
  const double moment = sim::rad2deg(target - f.neck);
  if (std::fabs(moment) < 1.0) return std::nullopt;
  return sim::Command::turn_neck(moment);
}

std::optional<sim::Command> choose_view(const OwnFrame& f) {
  const bool near = f.ball_known && !f.ball_lost && (f.ball - f.me().pos).r() < kNarrowViewDistance;
  const sim::ViewWidth wanted = near ? sim::ViewWidth::Narrow : sim::ViewWidth::Normal;
  if (wanted == f.view_width) return std::nullopt;
  return sim::Command::change_view(wanted);
}

}  // namespace agents::chaser
