// Google Benchmarks of the movement skills (agents/skills): the interception table for 22
// players (reported per player; players anywhere on the pitch, or all within 20 m of the
// ball), one reach search, one NavTo command. Random but seeded situations: players moving,
// partly tired, all 18 player types; the ball within 25 m of the middle, rolling at up to
// 3 m/cycle.
// Run: build/tools/pitch_benchmarks --benchmark_filter=Skills
#include <benchmark/benchmark.h>

#include <vector>

#include "agents/skills/intercept_table.hpp"
#include "agents/skills/nav_to.hpp"
#include "agents/skills/reach.hpp"
#include "sim/player_type.hpp"
#include "sim/rng.hpp"

namespace {

/// Situations cycled through by each benchmark.
constexpr int kSituations = 256;

struct Situation {
  agents::skills::BallState ball;
  std::vector<agents::skills::TablePlayer> players;
};

/// Shared by the benchmarks: the parameters, the 18 types and the situations.
struct Bench {
  sim::Params params;
  std::vector<sim::PlayerType> types = sim::generate_player_types(params, 2026);
  std::vector<Situation> situations;       ///< players anywhere on the pitch
  std::vector<Situation> near_situations;  ///< the same players within 20 m of the ball

  Bench() {
    sim::Rng rng(7, 0);
    auto uniform = [&](double lo, double hi) { return rng.drand(lo, hi); };
    auto polar = [&](double r_hi) { return sim::Vec2::polar(uniform(0.0, r_hi), uniform(-sim::kPi, sim::kPi)); };
    for (int i = 0; i < kSituations; ++i) {
      Situation s;
      s.ball = {polar(25.0), polar(3.0)};
      for (int k = 0; k < sim::kNumPlayers; ++k) {
        agents::skills::TablePlayer p;
        const sim::PlayerType& t = types[static_cast<std::size_t>((i + k) % 18)];
        p.mover.type = &t;
        p.mover.pos = {uniform(-50.0, 50.0), uniform(-32.0, 32.0)};
        p.mover.vel = polar(t.player_speed_max * t.player_decay);
        p.mover.body = uniform(-sim::kPi, sim::kPi);
        p.mover.stamina = uniform(2500.0, 8000.0);
        p.mover.effort = t.effort_max;
        p.mover.goalie = k == 0 || k == sim::kTeamSize;
        p.teammate = k < sim::kTeamSize;
        p.self = k == 5;
        p.age = k == 5 ? 0 : rng.irand(3);
        if (p.mover.goalie)
          p.catch_zone = agents::skills::CatchZone{{k == 0 ? -52.5 : 36.0, -20.16}, {k == 0 ? -36.0 : 52.5, 20.16}};
        s.players.push_back(p);
      }
      Situation near = s;
      for (agents::skills::TablePlayer& p : near.players) p.mover.pos = s.ball.pos + polar(20.0);
      situations.push_back(std::move(s));
      near_situations.push_back(std::move(near));
    }
  }
};

const Bench& bench() {
  static const Bench b;
  return b;
}

void table_benchmark(benchmark::State& state, const std::vector<Situation>& situations) {
  const Bench& b = bench();
  agents::skills::InterceptTable table;
  std::size_t i = 0;
  for (auto _ : state) {
    const Situation& s = situations[i++ % situations.size()];
    table.build(s.ball, s.players, b.params.server);
    benchmark::DoNotOptimize(table.ordered().data());
  }
  state.counters["per_player"] = benchmark::Counter(static_cast<double>(sim::kNumPlayers),
                                                    benchmark::Counter::kIsIterationInvariantRate |
                                                        benchmark::Counter::kInvert);
}

void BM_SkillsInterceptTable(benchmark::State& state) { table_benchmark(state, bench().situations); }
BENCHMARK(BM_SkillsInterceptTable)->Unit(benchmark::kMicrosecond);

void BM_SkillsInterceptTableNear(benchmark::State& state) { table_benchmark(state, bench().near_situations); }
BENCHMARK(BM_SkillsInterceptTableNear)->Unit(benchmark::kMicrosecond);

void BM_SkillsReach(benchmark::State& state) {
  const Bench& b = bench();
  std::size_t i = 0;
  for (auto _ : state) {
    const Situation& s = b.situations[i % b.situations.size()];
    const agents::skills::TablePlayer& p = s.players[i % s.players.size()];
    ++i;
    benchmark::DoNotOptimize(agents::skills::reach(p.mover, {s.ball.pos, 1.0, false}, b.params.server).cycles);
  }
}
BENCHMARK(BM_SkillsReach)->Unit(benchmark::kMicrosecond);

void BM_SkillsNavTo(benchmark::State& state) {
  const Bench& b = bench();
  std::size_t i = 0;
  for (auto _ : state) {
    const Situation& s = b.situations[i % b.situations.size()];
    const agents::skills::TablePlayer& p = s.players[i % s.players.size()];
    ++i;
    benchmark::DoNotOptimize(agents::skills::nav_to(p.mover, s.ball.pos, 1.0, 100.0, b.params.server).type);
  }
}
BENCHMARK(BM_SkillsNavTo)->Unit(benchmark::kMicrosecond);

}  // namespace
