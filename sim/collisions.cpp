// Ball–player and player–player collisions (spec §6.2): iterative symmetric separation,
// at most 10 passes, then v *= -0.1 once for every object that collided.
#include <algorithm>
#include <array>

#include "sim/referee/referee.hpp"
#include "sim/simulator.hpp"

namespace sim {
namespace {

/// Separates a and b symmetrically about their midpoint to distance (sa + sb) + 2 EPS, as
/// rcss's calcCollisionPos does, operation for operation: both on top of each other (equal,
/// or each within EPS of the midpoint) at a random angle and its opposite; then, while
/// rounding leaves them closer than sa + sb (squared distances compared), each offset
/// renormalised to 1.0001 times its length, at most 10 times.
void separate(Vec2 a, double sa, Vec2 b, double sb, Rng& rng, Vec2& target_a, Vec2& target_b) {
  const Vec2 m = (a + b) / 2.0;
  const double len = (sa + sb) / 2.0 + kEps;
  Vec2 off_a = a - m, off_b = b - m;
  if (a == b || (off_a.r() < kEps && off_b.r() < kEps)) {
    const double angle = rng.drand(-kPi, kPi);
    off_a = Vec2::polar(len, angle);
    off_b = Vec2::polar(len, normalize_angle(angle + kPi));
  } else {
    off_a = off_a.normalized(len);
    off_b = off_b.normalized(len);
  }
  const double contact2 = (sa + sb) * (sa + sb);
  for (int k = 0; k < 10 && ((m + off_a) - (m + off_b)).r2() < contact2; ++k) {
    off_a = off_a.normalized(off_a.r() * 1.0001);
    off_b = off_b.normalized(off_b.r() * 1.0001);
  }
  target_a = m + off_a;
  target_b = m + off_b;
}

}  // namespace

void Simulator::collisions() {
  const ServerParams& sp = model_->params.server;
  Ball& ball = world_.ball;

  // The enabled players, with their sizes, in slot order.
  std::array<int, kNumPlayers> slots{};
  std::array<double, kNumPlayers> sizes{};
  int n = 0;
  double max_size = 0.0;
  for (int slot = 0; slot < kNumPlayers; ++slot) {
    const Player& p = world_.at(slot);
    if (!p.enabled) continue;
    slots[static_cast<std::size_t>(n)] = slot;
    sizes[static_cast<std::size_t>(n)] = type_of(p).player_size;
    max_size = std::max(max_size, sizes[static_cast<std::size_t>(n)]);
    ++n;
  }

  bool ball_collided = false;
  std::array<bool, kNumPlayers> collided{};
  std::array<Vec2, kNumPlayers> accum{};
  std::array<int, kNumPlayers> counts{};

  for (int pass = 0; pass < 10; ++pass) {
    bool found = false;
    Vec2 ball_accum;
    int ball_count = 0;
    accum.fill(Vec2{});
    counts.fill(0);

    // Ball–player: every enabled player but the goalie holding the ball.
    {
      for (int k = 0; k < n; ++k) {
        const int slot = slots[static_cast<std::size_t>(k)];
        if (slot == world_.ball_holder) continue;
        Player& p = world_.at(slot);
        const double size = sizes[static_cast<std::size_t>(k)];
        const double reach = sp.ball_size + size;
        if ((ball.pos - p.pos).r2() >= reach * reach) continue;
        found = true;
        ball_collided = true;
        collided[static_cast<std::size_t>(k)] = true;
        p.state |= BALL_COLLIDE | BALL_TO_PLAYER;
        p.collided_ball = true;
        if (referee_) referee_->ball_touched(slot);
        if (world_.mode == PlayMode::PlayOn) {
          Vec2 tb, tp;
          separate(ball.pos, sp.ball_size, p.pos, size, rng_, tb, tp);
          ball_accum += tb;
          ++ball_count;
          accum[static_cast<std::size_t>(k)] += tp;
        } else {
          // Outside play_on the ball stays put and only the player is pushed.
          Vec2 off = p.pos - ball.pos;
          if (off.r() < kEps) off = Vec2::polar(1.0, rng_.drand(-kPi, kPi));
          accum[static_cast<std::size_t>(k)] += ball.pos + off.normalized(reach + kEps);
        }
        ++counts[static_cast<std::size_t>(k)];
      }
    }

    // Player–player, pairs i < j in slot order.
    const double max_reach = 2.0 * max_size;
    for (int i = 0; i < n; ++i) {
      Player& a = world_.at(slots[static_cast<std::size_t>(i)]);
      const double sa = sizes[static_cast<std::size_t>(i)];
      for (int j = i + 1; j < n; ++j) {
        Player& b = world_.at(slots[static_cast<std::size_t>(j)]);
        const double dx = a.pos.x - b.pos.x;
        if (dx >= max_reach || dx <= -max_reach) continue;  // cheap reject before the exact test
        const double sb = sizes[static_cast<std::size_t>(j)];
        if ((a.pos - b.pos).r2() >= (sa + sb) * (sa + sb)) continue;
        found = true;
        collided[static_cast<std::size_t>(i)] = collided[static_cast<std::size_t>(j)] = true;
        a.state |= PLAYER_COLLIDE;
        b.state |= PLAYER_COLLIDE;
        a.collided_player = b.collided_player = true;
        Vec2 ta, tb;
        separate(a.pos, sa, b.pos, sb, rng_, ta, tb);
        accum[static_cast<std::size_t>(i)] += ta;
        ++counts[static_cast<std::size_t>(i)];
        accum[static_cast<std::size_t>(j)] += tb;
        ++counts[static_cast<std::size_t>(j)];
      }
    }

    if (!found) break;
    // Every object that collided in this pass moves to the mean of its targets.
    if (ball_count > 0) ball.pos = ball_accum / static_cast<double>(ball_count);
    for (int k = 0; k < n; ++k)
      if (counts[static_cast<std::size_t>(k)] > 0)
        world_.at(slots[static_cast<std::size_t>(k)]).pos =
            accum[static_cast<std::size_t>(k)] / static_cast<double>(counts[static_cast<std::size_t>(k)]);
  }

  if (ball_collided) ball.vel *= -0.1;
  for (int k = 0; k < n; ++k)
    if (collided[static_cast<std::size_t>(k)])
      world_.at(slots[static_cast<std::size_t>(k)]).vel *= -0.1;
}

}  // namespace sim
