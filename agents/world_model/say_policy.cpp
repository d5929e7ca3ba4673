#include "agents/world_model/say_policy.hpp"

namespace agents::world_model {

SayMessage say_message(const WorldModel& wm) {
  SayMessage m;
  m.sender = wm.self().pos;
  const BallBelief& b = wm.ball();
  if (b.known && !b.lost && b.pos_age <= kMaxSayBallAge && b.pos_sigma() <= kSayMaxBallSigma) {
    m.has_ball = true;
    m.ball_pos = b.pos;
    m.ball_vel = b.vel;
    m.ball_age = b.pos_age;
    m.ball_pos_sigma = b.pos_sigma();
    m.ball_vel_sigma = b.vel_sigma();
  }
  return m;
}

std::optional<std::string> say_this_cycle(const WorldModel& wm) {
  if (wm.mode() == sim::PlayMode::BeforeKickOff || wm.mode() == sim::PlayMode::TimeOver) return std::nullopt;
  if (!wm.self().located || wm.self().red_card) return std::nullopt;
  const BallBelief& b = wm.ball();
  if (b.known && !b.lost && b.seen_age == 0) {
    const double mine = (b.pos - wm.self().pos).r();
    bool nearest = true;
    for (int unum = 1; unum <= sim::kTeamSize && nearest; ++unum) {
      if (unum == wm.unum()) continue;
      const PlayerBelief& p = wm.player(true, unum);
      if (p.seen && p.age <= kSayMateFreshCycles && (b.pos - p.pos).r() < mine) nearest = false;
    }
    if (nearest) return encode_say(say_message(wm));
  }
  if (wm.time() % sim::kTeamSize + 1 == wm.unum()) return encode_say(say_message(wm));
  return std::nullopt;
}

}  // namespace agents::world_model
