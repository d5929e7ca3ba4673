#include "sim/referee/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace sim::referee {

Vec2 Rect::nearest_h_edge(Vec2 p) const {
  return {std::min(std::max(p.x, left), right),
          std::fabs(p.y - top) < std::fabs(p.y - bottom) ? top : bottom};
}

Vec2 Rect::nearest_v_edge(Vec2 p) const {
  return {std::fabs(p.x - left) < std::fabs(p.x - right) ? left : right,
          std::min(std::max(p.y, top), bottom)};
}

Vec2 Rect::nearest_edge(Vec2 p) const {
  if (std::min(std::fabs(p.x - left), std::fabs(p.x - right)) <
      std::min(std::fabs(p.y - top), std::fabs(p.y - bottom)))
    return nearest_v_edge(p);
  return nearest_h_edge(p);
}

Vec2 Rect::randomize(Rng& rng) const {
  // rcss draws drand(left, right) and drand(bottom, top); drand swaps reversed bounds.
  const double x = rng.drand(left, right);
  const double y = rng.drand(bottom, top);
  return {x, y};
}

Vec2 Circle::nearest_edge(Vec2 p) const {
  Vec2 dif = p - center;
  if (dif.x == 0.0 && dif.y == 0.0) dif = Vec2(kEps, kEps);
  return center + dif.normalized(radius);
}

Vec2 truncate_to_pitch(Vec2 pos) {
  pos.x = std::max(std::min(pos.x, kPitchLength * 0.5), -kPitchLength * 0.5);
  pos.y = std::max(std::min(pos.y, kPitchWidth * 0.5), -kPitchWidth * 0.5);
  return pos;
}

Vec2 move_out_of_penalty(Side side, Vec2 pos) {
  const double front = kPitchLength * 0.5 - kPenaltyAreaLength;  // 36
  const double half_w = kPenaltyAreaWidth * 0.5;
  if (side != Side::Right && pos.x <= -front && std::fabs(pos.y) <= half_w) {
    pos.x = -front + kEps;
    pos.y = pos.y > 0.0 ? half_w + kEps : -half_w - kEps;
  }
  if (side != Side::Left && pos.x >= front && std::fabs(pos.y) <= half_w) {
    pos.x = front - kEps;
    pos.y = pos.y > 0.0 ? half_w + kEps : -half_w - kEps;
  }
  return pos;
}

Vec2 move_out_of_goal_area(Side side, Vec2 pos) {
  const double front = kPitchLength * 0.5 - kGoalAreaLength;  // 47
  const double half_w = kGoalAreaWidth * 0.5;
  if (side != Side::Right && pos.x <= -front && std::fabs(pos.y) <= half_w) pos.x = -front + kEps;
  if (side != Side::Left && pos.x >= front && std::fabs(pos.y) <= half_w) pos.x = front - kEps;
  return pos;
}

bool in_penalty_area(Side side, Vec2 pos, double ball_size) {
  const Vec2 size(kPenaltyAreaLength + ball_size * 2.0, kPenaltyAreaWidth + ball_size * 2.0);
  const double cx = kPitchLength * 0.5 - kPenaltyAreaLength * 0.5;
  if (side != Side::Right && Rect::from_center({-cx, 0.0}, size).contains(pos)) return true;
  if (side != Side::Left && Rect::from_center({cx, 0.0}, size).contains(pos)) return true;
  return false;
}

bool is_penalty_shootout(PlayMode pm, Side side) {
  bool left = false;
  bool right = true;  // as in rcss: the right flag starts out true
  switch (pm) {
    case PlayMode::PenaltySetup_Left: case PlayMode::PenaltyReady_Left:
    case PlayMode::PenaltyTaken_Left: case PlayMode::PenaltyMiss_Left:
    case PlayMode::PenaltyScore_Left:
      left = true;
      break;
    case PlayMode::PenaltySetup_Right: case PlayMode::PenaltyReady_Right:
    case PlayMode::PenaltyTaken_Right: case PlayMode::PenaltyMiss_Right:
    case PlayMode::PenaltyScore_Right:
      right = true;
      break;
    default:
      return false;
  }
  if (side == Side::Neutral) return left || right;
  if (side == Side::Left) return left;
  return right;
}

}  // namespace sim::referee
