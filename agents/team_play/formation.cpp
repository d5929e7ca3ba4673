#include "agents/team_play/formation.hpp"

#include <algorithm>
#include <cmath>

#include "sim/field.hpp"

namespace agents::team_play {
namespace {

/// Distances between the lines (forward-midfield, midfield-defence) and the spacing of the
/// players inside each line (defenders, midfielders, forwards), per layout.
struct Shape {
  double fwd_to_mid, mid_to_def;
  double def_spacing, mid_spacing, fwd_spacing;
  double follow_y;  ///< share of ball.y the lines slide by
};

constexpr Shape kAttack{13.5, 10.5, 13.0, 13.0, 16.0, 0.35};
constexpr Shape kDefend{10.0, 8.0, 10.0, 10.0, 12.0, 0.45};

const Shape& shape_of(Layout layout) { return layout == Layout::Attack ? kAttack : kDefend; }

/// The defensive line never drops behind this x (in front of the goal area).
constexpr double kDeepestDefenceX = -44.0;
/// Defending, the back line stays this far behind the ball and the midfield line this far,
/// so that the opponent's ball carrier cannot play straight past them.
constexpr double kDefenceDepth = 14.0;
constexpr double kMidfieldDepth = 4.0;
/// Attacking, the forwards wait on the offside line (less the buffer) when it is this close
/// ahead of their home: they stretch the opponent's defence.
constexpr double kForwardStretch = 15.0;

}  // namespace

Role role_of(int unum) {
  if (unum <= 1) return {Line::Goalie, Flank::Centre, 0, 1};
  auto make = [](Line line, int index, int size) {
    const Flank flank = index == 0 ? Flank::Left : (index == size - 1 ? Flank::Right : Flank::Centre);
    return Role{line, flank, index, size};
  };
  if (unum <= 5) return make(Line::Defender, unum - 2, 4);
  if (unum <= 8) return make(Line::Midfielder, unum - 6, 3);
  return make(Line::Forward, unum - 9, 3);
}

sim::Vec2 home_position(int unum, sim::Vec2 ball, Layout layout) {
  const Role role = role_of(unum);
  if (role.line == Line::Goalie) return kGoalieHome;
  const Shape& s = shape_of(layout);
  // The middle line moves with the ball so that the front line is at kMaxX when the ball is
  // on the opponent's goal line (and symmetrically the back line at the other end).
  const double h_factor = (kMaxX - (s.fwd_to_mid + s.mid_to_def) / 2.0) / sim::field::kPitchHalfLength;
  const double mid_x = ball.x * h_factor + (s.mid_to_def - s.fwd_to_mid) / 2.0;
  double x = mid_x;
  double spacing = s.mid_spacing;
  if (role.line == Line::Defender) {
    x = mid_x - s.mid_to_def;
    if (layout == Layout::Defend) x = std::min(x, ball.x - kDefenceDepth);
    x = std::max(x, kDeepestDefenceX);
    spacing = s.def_spacing;
  } else if (role.line == Line::Midfielder) {
    if (layout == Layout::Defend) x = std::max(std::min(x, ball.x - kMidfieldDepth), kDeepestDefenceX + 4.0);
  } else if (role.line == Line::Forward) {
    x = mid_x + s.fwd_to_mid;
    spacing = s.fwd_spacing;
  }
  const double offset_y = (role.index - (role.line_size - 1) / 2.0) * spacing;
  const double y = std::clamp(offset_y + ball.y * s.follow_y, -kMaxY, kMaxY);
  return {std::clamp(x, -sim::field::kPitchHalfLength + 2.0, kMaxX), y};
}

sim::Vec2 strategic_position(int unum, sim::Vec2 ball, Layout layout, double offside_x) {
  sim::Vec2 p = home_position(unum, ball, layout);
  const Role role = role_of(unum);
  if (role.line == Line::Goalie) return p;
  if (role.line == Line::Forward && layout == Layout::Attack && offside_x - kOffsideBuffer - p.x < kForwardStretch)
    p.x = std::max(p.x, offside_x - kOffsideBuffer);
  p.x = std::min(p.x, offside_x - kOffsideBuffer);
  if (role.line == Line::Defender) p.x = std::min(p.x, 0.0);
  if (role.line == Line::Forward) p.x = std::max(p.x, -1.0);
  return p;
}

sim::Vec2 kick_off_position(int unum, bool our_kick_off) {
  // The layout for the ball on the centre spot, pulled back into the own half and out of
  // the centre circle (radius 9.15 m), except our kick-off's taker and its partner.
  if (our_kick_off && unum == 10) return {-0.5, 0.0};
  if (our_kick_off && unum == 9) return {-1.0, -8.0};
  sim::Vec2 p = home_position(unum, {0.0, 0.0}, Layout::Defend);
  p.x = std::min(p.x, -1.0);
  const double circle = sim::field::kCenterCircleRadius + 0.5;
  if (p.r() < circle) p = p.normalized(circle);
  return p;
}

}  // namespace agents::team_play
