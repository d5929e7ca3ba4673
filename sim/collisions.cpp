// Ball–player and player–player collisions (spec §6.2): iterative symmetric separation,
// at most 10 passes, then v *= -0.1 once for every object that collided.
#include <array>

#include "sim/referee.hpp"
#include "sim/simulator.hpp"

namespace sim {
namespace {

/// Separates a and b symmetrically about their midpoint to distance (sa + sb) + 2 EPS.
void separate(Vec2 a, double sa, Vec2 b, double sb, Rng& rng, Vec2& target_a, Vec2& target_b) {
  const Vec2 m = (a + b) * 0.5;
  const double len = (sa + sb) * 0.5 + kEps;
  Vec2 off_a, off_b;
  if ((a - b).r() < kEps) {
    off_a = Vec2::polar(len, rng.drand(-kPi, kPi));
    off_b = -off_a;
  } else {
    off_a = (a - m).normalized(len);
    off_b = (b - m).normalized(len);
  }
  for (int k = 0; k < 10 && ((m + off_a) - (m + off_b)).r() < sa + sb; ++k) {
    off_a *= 1.0001;
    off_b *= 1.0001;
  }
  target_a = m + off_a;
  target_b = m + off_b;
}

}  // namespace

void Simulator::collisions() {
  const ServerParams& sp = params_.server;
  Ball& ball = world_.ball;
  bool ball_collided = false;
  std::array<bool, kNumPlayers> collided{};
  Vec2 ball_accum;
  int ball_count = 0;

  for (int pass = 0; pass < 10; ++pass) {
    bool found = false;
    ball_accum = {0.0, 0.0};
    ball_count = 0;
    for (Player& p : world_.players) {
      p.pos_accum = {0.0, 0.0};
      p.accum_count = 0;
    }

    // Ball–player.
    if (world_.ball_holder < 0) {
      for (int slot = 0; slot < kNumPlayers; ++slot) {
        Player& p = world_.players[static_cast<std::size_t>(slot)];
        if (!p.enabled) continue;
        const double size = type_of(p).player_size;
        const double reach = sp.ball_size + size;
        if ((ball.pos - p.pos).r2() >= reach * reach) continue;
        found = true;
        ball_collided = true;
        collided[static_cast<std::size_t>(slot)] = true;
        p.state |= BALL_COLLIDE | BALL_TO_PLAYER;
        p.collided_ball = true;
        if (referee_) referee_->ball_touched(slot);
        if (world_.mode == PlayMode::PlayOn) {
          Vec2 tb, tp;
          separate(ball.pos, sp.ball_size, p.pos, size, rng_, tb, tp);
          ball_accum += tb;
          ++ball_count;
          p.pos_accum += tp;
          ++p.accum_count;
        } else {
          Vec2 off = p.pos - ball.pos;
          if (off.r() < kEps) off = Vec2::polar(1.0, rng_.drand(-kPi, kPi));
          p.pos_accum += ball.pos + off.normalized(reach + kEps);
          ++p.accum_count;
        }
      }
    }

    // Player–player.
    for (int i = 0; i < kNumPlayers; ++i) {
      Player& a = world_.players[static_cast<std::size_t>(i)];
      if (!a.enabled) continue;
      const double sa = type_of(a).player_size;
      for (int j = i + 1; j < kNumPlayers; ++j) {
        Player& b = world_.players[static_cast<std::size_t>(j)];
        if (!b.enabled) continue;
        const double sb = type_of(b).player_size;
        if ((a.pos - b.pos).r2() >= (sa + sb) * (sa + sb)) continue;
        found = true;
        collided[static_cast<std::size_t>(i)] = collided[static_cast<std::size_t>(j)] = true;
        a.state |= PLAYER_COLLIDE;
        b.state |= PLAYER_COLLIDE;
        a.collided_player = b.collided_player = true;
        Vec2 ta, tb;
        separate(a.pos, sa, b.pos, sb, rng_, ta, tb);
        a.pos_accum += ta;
        ++a.accum_count;
        b.pos_accum += tb;
        ++b.accum_count;
      }
    }

    if (!found) break;
    if (ball_count > 0) ball.pos = ball_accum / static_cast<double>(ball_count);
    for (Player& p : world_.players)
      if (p.accum_count > 0) p.pos = p.pos_accum / static_cast<double>(p.accum_count);
  }

  if (ball_collided) ball.vel *= -0.1;
  for (int slot = 0; slot < kNumPlayers; ++slot)
    if (collided[static_cast<std::size_t>(slot)]) world_.players[static_cast<std::size_t>(slot)].vel *= -0.1;
}

}  // namespace sim
