// Pitch geometry the referees use (spec §1.2): the field constants of sim/field.hpp under
// the names the referees use, rectangles and circles with rcss's inclusive containment and
// nearest-edge rules, and the ball-relocation helpers (truncateToPitch, moveOutOfPenalty, ...).
#pragma once

#include "sim/field.hpp"
#include "sim/playmode.hpp"
#include "sim/rng.hpp"
#include "sim/vec2.hpp"

namespace sim::referee {

using field::kGoalAreaLength;
using field::kGoalAreaWidth;
using field::kGoalPostRadius;
using field::kPenaltyAreaLength;
using field::kPenaltyAreaWidth;
using field::kPitchLength;
using field::kPitchMargin;
using field::kPitchWidth;
/// The distance kept from the ball at kick-offs and free kicks: rcss CENTER_CIRCLE_R.
inline constexpr double kKickOffClearDistance = field::kCenterCircleRadius;

/// rcss RArea: an axis-aligned rectangle; "top" is the smaller y.
struct Rect {
  double left = 0.0, right = 0.0, top = 0.0, bottom = 0.0;

  static Rect from_center(Vec2 center, Vec2 size) {
    return {center.x - size.x * 0.5, center.x + size.x * 0.5, center.y - size.y * 0.5,
            center.y + size.y * 0.5};
  }
  /// Inclusive on every edge.
  bool contains(Vec2 p) const { return p.x >= left && p.x <= right && p.y >= top && p.y <= bottom; }
  /// The nearest point on the top or bottom edge (x clamped).
  Vec2 nearest_h_edge(Vec2 p) const;
  /// The nearest point on the left or right edge (y clamped).
  Vec2 nearest_v_edge(Vec2 p) const;
  /// The nearest edge point: vertical edges win only when strictly closer.
  Vec2 nearest_edge(Vec2 p) const;
  /// A uniform point: x = drand(left, right) drawn first, then y = drand(bottom, top).
  Vec2 randomize(Rng& rng) const;
};

/// rcss CArea: a circle, inclusive.
struct Circle {
  Vec2 center;
  double radius = 0.0;

  bool contains(Vec2 p) const { return (p - center).r() <= radius; }
  /// The point of the circle in the direction of p; (EPS, EPS) is used when p is the centre.
  Vec2 nearest_edge(Vec2 p) const;
};

/// x clamped to ±52.5 and y to ±34.
Vec2 truncate_to_pitch(Vec2 pos);
/// Moves a position inside `side`'s penalty area (both for NEUTRAL) to the area's front corner
/// (±(36 ∓ EPS), ±(20.16 + EPS)), the y sign from the position (y = 0 goes to −).
Vec2 move_out_of_penalty(Side side, Vec2 pos);
/// Moves a position inside `side`'s goal area (both for NEUTRAL) onto its front line ±(47 ∓ EPS).
Vec2 move_out_of_goal_area(Side side, Vec2 pos);
/// True if pos lies in `side`'s penalty area (either for NEUTRAL), enlarged by ball_size each way.
bool in_penalty_area(Side side, Vec2 pos, double ball_size);
/// rcss Referee::isPenaltyShootOut(pm, side), bug included: for side RIGHT it is true in the
/// left team's shoot-out modes too (the right flag starts out true).
bool is_penalty_shootout(PlayMode pm, Side side = Side::Neutral);

}  // namespace sim::referee
