// Google Benchmarks of the ball skills' kick planning per call: KickTo over a fixed set of
// seeded random situations (all player types, mixed speeds, with and without three
// opponents near), the 1/2/3-kick speed limits, a clear, a hold, and building a type's
// KickArea.
// Run: tools/pitch bench-micro --benchmark_filter='Kick|Clear|Hold'
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "agents/skills/clear.hpp"
#include "agents/skills/hold.hpp"
#include "agents/skills/kick_to.hpp"
#include "sim/player_type.hpp"
#include "sim/rng.hpp"

namespace {

using agents::skills::BallState;
using agents::skills::KickArea;
using agents::skills::KickTarget;
using agents::skills::Mover;

/// One kick request with its world.
struct Situation {
  std::size_t type = 0;
  Mover me;
  BallState ball;
  KickTarget target;
  double speed = 0.0;
  std::vector<Mover> opponents;
};

/// The parameters, types and areas shared by all situations.
struct Setting {
  sim::Params params;
  std::vector<sim::PlayerType> types;
  std::vector<std::unique_ptr<KickArea>> areas;
  std::vector<Situation> situations;

  explicit Setting(bool with_opponents) {
    params.player.random_seed = 12345;
    types = sim::generate_player_types(params, 0);
    for (const auto& t : types) areas.push_back(std::make_unique<KickArea>(params.server, t));
    sim::Rng rng(1, 0);
    for (int k = 0; k < 256; ++k) {
      Situation s;
      s.type = static_cast<std::size_t>(rng.irand(static_cast<int>(types.size())));
      const sim::PlayerType& t = types[s.type];
      s.me.type = &t;
      s.me.body = 2.0 * sim::kPi * rng.uniform01();
      s.me.vel = sim::Vec2::polar(0.4 * rng.uniform01(), 2.0 * sim::kPi * rng.uniform01());
      const double near = t.player_size + params.server.ball_size + 0.02;
      const double far = t.kickable_area(params.server.ball_size) - 0.02;
      s.ball.pos = sim::Vec2::polar(near + (far - near) * rng.uniform01(), 2.0 * sim::kPi * rng.uniform01());
      s.ball.vel = sim::Vec2::polar(1.5 * rng.uniform01(), 2.0 * sim::kPi * rng.uniform01());
      s.target = KickTarget::toward(2.0 * sim::kPi * rng.uniform01());
      s.speed = 0.3 + 2.7 * rng.uniform01();
      if (with_opponents)
        for (int o = 0; o < 3; ++o) {
          Mover m;
          m.type = &types[static_cast<std::size_t>(rng.irand(static_cast<int>(types.size())))];
          m.pos = sim::Vec2::polar(2.0 + 2.0 * rng.uniform01(), 2.0 * sim::kPi * rng.uniform01());
          s.opponents.push_back(m);
        }
      situations.push_back(std::move(s));
    }
  }
};

// One KickTo plan; arg 0: no opponents, 1: three opponents 2 to 4 m away.
void BM_KickTo(benchmark::State& state) {
  const Setting setting(state.range(0) != 0);
  std::size_t k = 0;
  for (auto _ : state) {
    const Situation& s = setting.situations[k++ % setting.situations.size()];
    benchmark::DoNotOptimize(
        agents::skills::kick_to(*setting.areas[s.type], s.me, s.ball, s.target, s.speed, s.opponents));
  }
}
BENCHMARK(BM_KickTo)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The fastest first speeds in 1, 2 and 3 kicks toward one direction.
void BM_MaxKickSpeeds(benchmark::State& state) {
  const Setting setting(state.range(0) != 0);
  std::size_t k = 0;
  for (auto _ : state) {
    const Situation& s = setting.situations[k++ % setting.situations.size()];
    benchmark::DoNotOptimize(
        agents::skills::max_kick_speeds(*setting.areas[s.type], s.me, s.ball, s.target, s.opponents));
  }
}
BENCHMARK(BM_MaxKickSpeeds)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// A clear over 19 directions within ±90 degrees (up to 3 kicks each) with three opponents near.
void BM_ClearBall(benchmark::State& state) {
  const Setting setting(true);
  std::size_t k = 0;
  for (auto _ : state) {
    const Situation& s = setting.situations[k++ % setting.situations.size()];
    benchmark::DoNotOptimize(agents::skills::clear_ball(*setting.areas[s.type], s.me, s.ball, s.opponents,
                                                        s.target.dir, 0.5 * sim::kPi));
  }
}
BENCHMARK(BM_ClearBall)->Unit(benchmark::kMicrosecond);

// One cycle of holding the ball with three opponents near.
void BM_HoldBall(benchmark::State& state) {
  const Setting setting(true);
  std::size_t k = 0;
  for (auto _ : state) {
    const Situation& s = setting.situations[k++ % setting.situations.size()];
    benchmark::DoNotOptimize(agents::skills::hold_ball(*setting.areas[s.type], s.me, s.ball, s.opponents));
  }
}
BENCHMARK(BM_HoldBall)->Unit(benchmark::kMicrosecond);

// Building one type's grid of ball places.
void BM_KickAreaBuild(benchmark::State& state) {
  sim::Params params;
  const sim::PlayerType t = sim::default_player_type(params);
  for (auto _ : state) benchmark::DoNotOptimize(KickArea(params.server, t));
}
BENCHMARK(BM_KickAreaBuild)->Unit(benchmark::kMicrosecond);

}  // namespace
