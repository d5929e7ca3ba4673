#include "render/frame.hpp"

#include <algorithm>

#include <cmath>

#include "sim/arm_state.hpp"

namespace render {
namespace {

// The logged view angle (spec §4.9): classic V/2, V, 2V; synch-see 2V/3, 4V/3, 2V.
double view_angle_deg(const sim::Player& p, double visible_angle) {
  switch (p.view_width) {
    case sim::ViewWidth::Narrow: return p.synch_see ? visible_angle * 2.0 / 3.0 : visible_angle * 0.5;
    case sim::ViewWidth::Normal: return p.synch_see ? visible_angle * 4.0 / 3.0 : visible_angle;
    case sim::ViewWidth::Wide: return visible_angle * 2.0;
  }
  return visible_angle;
}

const sim::PlayerType& type_of(int id, const std::vector<sim::PlayerType>& types, const sim::PlayerType& fallback) {
  if (id >= 0 && static_cast<std::size_t>(id) < types.size()) return types[static_cast<std::size_t>(id)];
  return fallback;
}

void set_type(FramePlayer& fp, const sim::PlayerType& t, const sim::Params& params) {
  fp.size = t.player_size;
  fp.kickable_area = t.kickable_area(params.server.ball_size);
  fp.stamina_max = params.server.stamina_max;
}

}  // namespace

Frame make_frame(const sim::World& world) {
  return make_frame(world, sim::Params{}, {});
}

Frame make_frame(const sim::World& world, const sim::Params& params, const std::vector<sim::PlayerType>& types) {
  const sim::PlayerType fallback = sim::default_player_type(params);
  Frame f;
  f.time = world.time;
  f.stoppage = world.stoppage;
  f.mode = world.mode;
  f.team_names = world.team_names;
  f.score = world.score;
  f.has_penalties = world.pen_taken;
  f.pen_score = world.pen_score;
  f.pen_miss = world.pen_miss;
  f.ball = world.ball.pos;
  f.ball_vel = world.ball.vel;
  f.ball_size = params.server.ball_size;
  f.goal_width = params.server.goal_width;
  for (std::size_t i = 0; i < world.players.size(); ++i) {
    const sim::Player& p = world.players[i];
    FramePlayer& fp = f.players[i];
    fp.side = p.side;
    fp.unum = p.unum;
    fp.enabled = p.enabled;
    fp.goalie = p.goalie;
    fp.pos = p.pos;
    fp.body_deg = sim::rad2deg(p.body);
    fp.type = p.type;
    fp.vel = p.vel;
    fp.neck_deg = sim::rad2deg(p.neck);
    fp.view_width_deg = view_angle_deg(p, params.server.visible_angle);
    fp.view_high = p.view_high;
    fp.stamina = p.stamina;
    fp.effort = p.effort;
    fp.recovery = p.recovery;
    // The world keeps goalie and cards in fields; a log keeps them as state bits.
    fp.state = p.state | (p.goalie ? sim::GOALIE : 0u) | (p.yellow_cards > 0 ? sim::YELLOW_CARD : 0u) |
               (p.red_card ? sim::RED_CARD : 0u);
    fp.pointing = p.enabled && sim::arm_state(p, params.server).pointing;  // timer < point_to_duration
    fp.point_to = p.arm_target;
    set_type(fp, type_of(p.type, types, fallback), params);
  }
  return f;
}

Frame make_frame(const sim::RcgFrame& r, const sim::Params& params, const std::vector<sim::PlayerType>& types) {
  const sim::PlayerType fallback = sim::default_player_type(params);
  Frame f;
  f.time = r.time;
  f.stoppage = r.stoppage;
  f.mode = r.mode;
  f.team_names = r.team_names;
  f.score = r.score;
  f.has_penalties = r.has_penalties;
  f.pen_score = r.pen_score;
  f.pen_miss = r.pen_miss;
  f.ball = {r.ball_x, r.ball_y};
  f.ball_vel = {r.ball_vx, r.ball_vy};
  f.ball_size = params.server.ball_size;
  f.goal_width = params.server.goal_width;
  for (int i = 0; i < sim::kNumPlayers; ++i) {
    const sim::RcgPlayer& p = r.players[static_cast<std::size_t>(i)];
    FramePlayer& fp = f.players[static_cast<std::size_t>(i)];
    fp.side = i < sim::kTeamSize ? sim::Side::Left : sim::Side::Right;
    fp.unum = i % sim::kTeamSize + 1;
    fp.enabled = p.state != 0;  // a disconnected slot is logged with state 0
    fp.goalie = (p.state & sim::GOALIE) != 0;
    fp.pos = {p.x, p.y};
    fp.body_deg = p.body;
    fp.type = p.type;
    fp.vel = {p.vx, p.vy};
    fp.neck_deg = p.neck;
    fp.view_width_deg = p.view_width;
    fp.view_high = p.view_high;
    fp.stamina = p.stamina;
    fp.effort = p.effort;
    fp.recovery = p.recovery;
    fp.state = p.state;
    fp.pointing = p.pointing;
    fp.point_to = {p.point_x, p.point_y};
    set_type(fp, type_of(p.type, types, fallback), params);
  }
  return f;
}

BallTrail::BallTrail(std::size_t length, int max_gap, double max_step)
    : length_(length), max_gap_(max_gap), max_step_(max_step) {}

void BallTrail::clear() {
  points_.clear();
  last_time_ = -1;
}

void BallTrail::apply(Frame& frame) {
  if (last_time_ >= 0 && (frame.time < last_time_ || frame.time - last_time_ > max_gap_)) points_.clear();
  if (!points_.empty()) {
    // A collision pushes the ball by less than a player's and the ball's sizes (< 1 m).
    constexpr double kCollisionSlack = 1.0;
    const double reach = max_step_ * std::max(frame.time - last_time_, 0) + kCollisionSlack;
    if ((frame.ball - points_.back()).r() > reach) points_.clear();
  }
  // A stoppage repeat with the ball where it was is the same instant: not a new trail point.
  const bool same_instant = !points_.empty() && frame.time == last_time_ && points_.back() == frame.ball;
  const std::size_t n = points_.size() - (same_instant ? 1 : 0);
  frame.ball_trail.assign(points_.begin(), points_.begin() + static_cast<std::ptrdiff_t>(n));
  if (!same_instant && length_ > 0) {
    points_.push_back(frame.ball);
    while (points_.size() > length_) points_.pop_front();
  }
  last_time_ = frame.time;
}

}  // namespace render
