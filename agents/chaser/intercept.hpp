// Ball prediction and interception estimates (noise-free rcss motion, spec §3.4).
#pragma once
#include <optional>

#include "agents/chaser/views.hpp"

namespace agents::chaser {

/// The ball `t` cycles ahead with no kicks and no noise (p += v; v *= decay, t times).
sim::Vec2 predict_ball(sim::Vec2 pos, sim::Vec2 vel, double ball_decay, int t);

/// Cycles player `p` needs to bring its centre within `reach` of `target`: a turn when
/// the target is off its body line, then dashing at its type's top speed.
int reach_cycles(const PlayerView& p, sim::Vec2 target, double reach, const sim::ServerParams& sp);

/// An interception: the first cycle at which the player can be at the ball.
struct Interception {
  int cycles = 0;
  sim::Vec2 point;
};

/// Cycles to look ahead; beyond it the ball has nearly stopped (0.94^60 ≈ 0.024).
inline constexpr int kInterceptHorizon = 60;

/// The earliest reachable point of the ball's predicted path for player `p`.
Interception intercept(const OwnFrame& f, const PlayerView& p);

/// The same, when it comes within `limit` cycles; nothing otherwise (and the search stops
/// at `limit`, which makes "can anyone beat me?" cheap).
std::optional<Interception> intercept_within(const OwnFrame& f, const PlayerView& p, int limit);

}  // namespace agents::chaser
