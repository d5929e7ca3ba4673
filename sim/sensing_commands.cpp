// Commands that do not move the body: change_view, say, pointto, attentionto,
// change_focus (spec §4.4, §4.9–§4.12).
#include <algorithm>

#include "sim/simulator.hpp"

namespace sim {
namespace {

/// Half of the current view cone, radians (synch-see 60/120/180, classic 45/90/180 degrees).
double half_view_angle(const Player& p, double visible_angle_deg) {
  double w = visible_angle_deg;
  if (p.synch_see) {
    w = p.view_width == ViewWidth::Narrow ? visible_angle_deg * 2.0 / 3.0
        : p.view_width == ViewWidth::Normal ? visible_angle_deg * 4.0 / 3.0
                                           : visible_angle_deg * 2.0;
  } else {
    w = p.view_width == ViewWidth::Narrow ? visible_angle_deg * 0.5
        : p.view_width == ViewWidth::Normal ? visible_angle_deg
                                           : visible_angle_deg * 2.0;
  }
  return deg2rad(w) * 0.5;
}

bool allowed_say_char(char ch) {
  if ((ch >= '0' && ch <= '9') || (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z')) return true;
  switch (ch) {
    case '(': case ')': case '.': case '+': case '-': case '*': case '/': case '?': case '<':
    case '>': case '_': case ' ':
      return true;
    default:
      return false;
  }
}

}  // namespace

void Simulator::do_change_view(Player& p, const Command& c) {
  if (c.high_quality.has_value() && !*c.high_quality) {
    // A low-quality request: rejected entirely in synch-see mode.
    if (p.synch_see) return;
    p.view_width = c.width;
    p.view_high = false;
  } else {
    p.view_width = c.width;
    p.view_high = true;
  }
  const double half = half_view_angle(p, model_->params.server.visible_angle);
  if (!c.high_quality.has_value()) p.focus_dir = std::clamp(p.focus_dir, -half, half);
  ++p.count.change_view;
}

void Simulator::do_say(Player& p, const Command& c) {
  if (static_cast<int>(c.message.size()) > model_->params.server.say_msg_size) return;
  for (char ch : c.message)
    if (!allowed_say_char(ch)) return;
  if (said_.empty())
    for (int slot = 0; slot < kNumPlayers; ++slot)
      say_positions_[static_cast<std::size_t>(slot)] = world_.at(slot).pos;
  said_.push_back({slot_of(p.side, p.unum), c.message});
  ++p.count.say;
}

void Simulator::do_pointto(Player& p, const Command& c) {
  const ServerParams& sp = model_->params.server;
  if (p.arm_timer < sp.point_to_ban) return;  // the arm is not movable yet
  if (c.type == CommandType::PointToOff) {
    p.arm_timer = sp.point_to_duration;
  } else {
    p.arm_target = p.pos + Vec2::polar(c.a, deg2rad(c.b)).rotated(p.body + p.neck);
    p.arm_timer = 0;
  }
  ++p.count.pointto;
}

Side Simulator::side_of_token(const Player& p, const std::string& team) const {
  const std::string& own_name = world_.team_names[static_cast<std::size_t>(side_index(p.side))];
  const std::string& opp_name = world_.team_names[static_cast<std::size_t>(side_index(opposite(p.side)))];
  if (team == "our") return p.side;
  if (team == "opp") return opposite(p.side);
  if (team == "l" || team == "left") return Side::Left;
  if (team == "r" || team == "right") return Side::Right;
  if (!own_name.empty() && team == own_name) return p.side;
  if (!opp_name.empty() && team == opp_name) return opposite(p.side);
  return Side::Neutral;
}

void Simulator::do_attentionto(Player& p, const Command& c) {
  if (c.type == CommandType::AttentionToOff) {
    p.attention_side = Side::Neutral;
    p.attention_unum = 0;
    ++p.count.attentionto;
    return;
  }
  const Side side = side_of_token(p, c.message);
  if (side == Side::Neutral || c.unum < 1 || c.unum > kTeamSize) return;
  if (side == p.side && c.unum == p.unum) return;
  if (!world_.player(side, c.unum).enabled) return;
  p.attention_side = side;
  p.attention_unum = c.unum;
  ++p.count.attentionto;
}

void Simulator::do_ear(Player& p, const Command& c) {
  // The side token reads as attentionto's; an unknown team changes nothing (rcss answers
  // (error no team with name NAME)). Without a side both are set; without a kind, both kinds
  // (the spec is silent on both defaults: the reading that sets what the words leave open).
  const Side side = c.message.empty() ? Side::Neutral : side_of_token(p, c.message);
  if (!c.message.empty() && side == Side::Neutral) return;
  for (const Side s : {Side::Left, Side::Right}) {
    if (side != Side::Neutral && s != side) continue;
    const auto k = static_cast<std::size_t>(side_index(s));
    if (c.ear_complete) p.ear_complete[k] = c.ear_on;
    if (c.ear_partial) p.ear_partial[k] = c.ear_on;
  }
}

void Simulator::do_change_focus(Player& p, const Command& c) {
  const double half = half_view_angle(p, model_->params.server.visible_angle);
  p.focus_dist = std::clamp(p.focus_dist + c.a, 0.0, 40.0);
  p.focus_dir = std::clamp(normalize_angle(p.focus_dir + deg2rad(c.b)), -half, half);
  ++p.count.change_focus;
}

}  // namespace sim
