// BallStuckRef (spec §7.6): a drop ball when the ball stays put in play_on.
#include "sim/referee/components.hpp"

namespace sim::referee {

void BallStuckRef::analyse() {
  const ServerParams& sp = core_.sp();
  if (sp.ball_stuck_area <= 0.0 || sp.drop_ball_time <= 0) return;
  const Vec2 ball = core_.world().ball.pos;
  if (core_.mode() != PlayMode::PlayOn) {
    last_ball_pos_ = ball;
    counter_ = 0;
    return;
  }
  if ((ball - last_ball_pos_).r2() <= sp.ball_stuck_area * sp.ball_stuck_area) {
    if (++counter_ >= sp.drop_ball_time) {
      last_ball_pos_ = ball;
      counter_ = 0;
      core_.award_drop_ball(ball);
    }
  } else {
    last_ball_pos_ = ball;
    counter_ = 0;
  }
}

}  // namespace sim::referee
