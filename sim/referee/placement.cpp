// The player placements the referees share: placePlayersInField, placePlayersInTheirField
// (spec §7.3) and clearPlayersFromBall (spec §7.6).
#include <cmath>

#include "sim/referee/core.hpp"

namespace sim::referee {

void Core::place_players_in_field() {
  const Rect field = Rect::from_center(
      {0.0, 0.0}, {kPitchLength + kPitchMargin * 2.0, kPitchWidth + kPitchMargin * 2.0});
  for (Player& p : world().players) {
    if (!p.enabled) continue;
    if (!field.contains(p.pos)) p.pos = field.nearest_edge(p.pos);
  }
}

void Core::place_players_in_their_field() {
  const Rect left_half = Rect::from_center({-kPitchLength / 4.0, 0.0}, {kPitchLength / 2.0, kPitchWidth});
  const Rect right_half = Rect::from_center({kPitchLength / 4.0, 0.0}, {kPitchLength / 2.0, kPitchWidth});
  const PlayMode pm = mode();
  // In kick-off modes a player in the wrong half steps back onto the centre line; before
  // kick-off it goes to a random point of its own half.
  const bool kick_off_offside = sp().forbid_kick_off_offside &&
                                (pm == PlayMode::KickOff_Left || pm == PlayMode::KickOff_Right);
  for (Player& p : world().players) {
    if (!p.enabled) continue;
    const double size = player_size(p);
    if (p.side == Side::Left && p.pos.x > 0.0) {
      p.pos = kick_off_offside ? Vec2(-size, p.pos.y) : left_half.randomize(rng());
    } else if (p.side == Side::Right && p.pos.x < 0.0) {
      p.pos = kick_off_offside ? Vec2(size, p.pos.y) : right_half.randomize(rng());
    }
    if (p.side != kick_off_side_) {
      const Circle centre{{0.0, 0.0}, kKickOffClearDistance + size};
      if (centre.contains(p.pos)) p.pos = centre.nearest_edge(p.pos);
    }
  }
}

void Core::clear_players_from_ball(Side side) {
  const PlayMode pm = mode();
  const Vec2 ball0 = world().ball.pos;
  const bool foul_left = pm == PlayMode::Foul_Charge_Left || pm == PlayMode::Foul_Push_Left;
  const bool foul_right = pm == PlayMode::Foul_Charge_Right || pm == PlayMode::Foul_Push_Right;
  const bool short_distance =
      pm == PlayMode::IllegalDefense_Left || pm == PlayMode::IllegalDefense_Right ||
      pm == PlayMode::Back_Pass_Left || pm == PlayMode::Back_Pass_Right ||
      (foul_left && in_penalty_area(Side::Left, ball0, sp().ball_size)) ||
      (foul_right && in_penalty_area(Side::Right, ball0, sp().ball_size));
  const double clear_dist = short_distance ? kGoalAreaLength : kKickOffClearDistance;
  // Indirect restarts: defenders may stand on their goal line.
  const bool indirect = pm == PlayMode::Back_Pass_Left || pm == PlayMode::Back_Pass_Right || foul_left ||
                        foul_right || pm == PlayMode::IndFreeKick_Left || pm == PlayMode::IndFreeKick_Right;
  const double max_x = kPitchLength * 0.5 + kPitchMargin;
  const double max_y = kPitchWidth * 0.5 + kPitchMargin;
  const bool ball_at_corner =
      std::fabs(ball0.x) > max_x - clear_dist && std::fabs(ball0.y) > max_y - clear_dist;

  for (int loop = 0; loop < 10; ++loop) {
    bool moved = false;
    for (int slot = 0; slot < kNumPlayers; ++slot) {
      Player& p = player(slot);
      if (!p.enabled) continue;
      if (side != Side::Neutral && p.side != side) continue;
      if (indirect && std::fabs(p.pos.x) >= kPitchLength * 0.5) continue;
      // The ball is read afresh: the collisions of an earlier pass may have called a new restart.
      const Vec2 ball = world().ball.pos;
      const double size = player_size(p);
      if (!Circle{ball, clear_dist + size}.contains(p.pos)) continue;

      Vec2 np = Circle{ball, clear_dist + size + 1.0e-5}.nearest_edge(p.pos);
      if (ball_at_corner && std::fabs(np.x) > kPitchLength * 0.5 && std::fabs(np.y) > kPitchWidth * 0.5)
        np = (np - ball).rotated(kPi) + ball;  // mirrored through the ball
      if (indirect && std::fabs(np.x) > kPitchLength * 0.5) {
        // Slide along the ray from the ball back onto the goal line.
        const double tangent = (np.y - ball.y) / (np.x - ball.x);
        np.x = kPitchLength * 0.5 * (np.x > 0.0 ? 1.0 : -1.0);
        np.y = ball.y + tangent * (np.x - ball.x);
      }
      if (std::fabs(np.x) > max_x) {
        const double r = clear_dist + size;
        const double theta = std::acos((max_x - std::fabs(ball.x)) / r);
        const double dy = std::fabs(r * std::sin(theta));
        np.x = np.x < 0.0 ? -max_x : max_x;
        np.y = ball.y + (np.y < ball.y ? -dy - 1.0e-5 : dy + 1.0e-5);
      }
      if (std::fabs(np.y) > max_y) {
        const double r = clear_dist + size;
        const double theta = std::acos((max_y - std::fabs(ball.y)) / r);
        const double dx = std::fabs(r * std::sin(theta));
        np.x = ball.x + (np.x < ball.x ? -dx - 1.0e-5 : dx + 1.0e-5);
        np.y = np.y < 0.0 ? -max_y : max_y;
      }
      if (std::fabs(np.x) > max_x || std::fabs(np.y) > max_y) np = (np - ball).rotated(kPi) + ball;

      // Player::place: position set, velocity and acceleration cleared.
      p.pos = np;
      p.vel = {0.0, 0.0};
      p.accel = {0.0, 0.0};
      moved = true;
    }
    if (!moved) break;
    collisions();
  }
}

}  // namespace sim::referee
