// Google Benchmarks of the hot paths: sim::step over a whole match (physics + referee,
// no agents), a whole chaser match (agents + physics + referee), and the rcg writer.
// Run: tools/pitch bench-micro --benchmark_repetitions=5  (or build/tools/pitch_benchmarks)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "agents/chaser/formation.hpp"
#include "sim/log/rcg_writer.hpp"
#include "sim/simulator.hpp"
#include "tools/match/match.hpp"

namespace {

using sim::PlayMode;
using sim::Side;

// rcss defaults, but exactly 6000 cycles: no extra time, no shoot-out.
sim::Params six_thousand_cycles() {
  sim::Params p;
  p.server.nr_extra_halfs = 0;
  p.server.penalty_shoot_outs = false;
  return p;
}

// 22 players connected at the chaser's kick-off places (right side mirrored).
std::unique_ptr<sim::Simulator> kick_off_stadium(const sim::Params& params, std::uint64_t seed) {
  auto s = std::make_unique<sim::Simulator>(params, seed);
  s->set_team_name(Side::Left, "left");
  s->set_team_name(Side::Right, "right");
  for (Side side : {Side::Left, Side::Right})
    for (int unum = 1; unum <= sim::kTeamSize; ++unum) {
      s->connect(side, unum, unum == 1);
      const sim::Vec2 p = agents::chaser::kick_off_position(unum);
      s->execute(sim::slot_of(side, unum), sim::Command::move(p.x, p.y));
    }
  return s;
}

// Fixed commands instead of agents: every player dashes at 60 and turns 30 degrees every
// 10th cycle (a phase per slot), so players run in circles and meet the ball and each other.
void drive(sim::Simulator& s, int cycle, const sim::Command& dash, const sim::Command& turn) {
  for (int slot = 0; slot < sim::kNumPlayers; ++slot)
    s.execute(slot, (cycle + slot) % 10 == 0 ? turn : dash);
}

// Plays one 6000-cycle match of fixed commands; returns the steps run.
long play_fixed_commands(sim::Simulator& s) {
  const sim::Command dash = sim::Command::dash(60.0);
  const sim::Command turn = sim::Command::turn(30.0);
  long steps = 0;
  for (int cycle = 0; s.world().mode != PlayMode::TimeOver; ++cycle) {
    drive(s, cycle, dash, turn);
    if (s.world().mode == PlayMode::BeforeKickOff) s.kick_off();
    s.step();
    ++steps;
  }
  return steps;
}

/// sim::step for a whole match: 22 players, the ball, the referee; no agents.
void BM_StepMatch(benchmark::State& state) {
  const sim::Params params = six_thousand_cycles();
  long steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto s = kick_off_stadium(params, 1);
    state.ResumeTiming();
    steps += play_fixed_commands(*s);
    benchmark::DoNotOptimize(s->world().ball.pos);
  }
  state.counters["steps_per_match"] = static_cast<double>(steps) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_StepMatch)->Unit(benchmark::kMillisecond);

/// A whole chaser vs chaser match through the match runner, without a log.
void BM_ChaserMatch(benchmark::State& state) {
  pitch::MatchConfig c;
  c.read_config_files = false;
  c.overrides = {"server::nr_extra_halfs=0", "server::penalty_shoot_outs=false"};
  c.write_log = false;
  long steps = 0;
  for (auto _ : state) {
    const pitch::MatchResult r = pitch::run_match(c);
    steps += r.steps;
    benchmark::DoNotOptimize(r.score);
  }
  state.counters["steps_per_match"] = static_cast<double>(steps) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_ChaserMatch)->Unit(benchmark::kMillisecond);

/// Formatting one show line (22 players and the ball), no file.
void BM_RcgAppendShow(benchmark::State& state) {
  auto s = kick_off_stadium(six_thousand_cycles(), 1);
  s->kick_off();
  const sim::Command dash = sim::Command::dash(60.0), turn = sim::Command::turn(30.0);
  for (int cycle = 0; cycle < 500; ++cycle) {
    drive(*s, cycle, dash, turn);
    s->step();
  }
  std::string out;
  for (auto _ : state) {
    out.clear();
    sim::rcg_append_show(out, s->world(), s->params(), 6);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(out.size()));
}
BENCHMARK(BM_RcgAppendShow);

/// The game log of a whole match: header, 6000 cycles of records, close (to a file in /tmp).
void BM_RcgWriteMatch(benchmark::State& state) {
  auto s = kick_off_stadium(six_thousand_cycles(), 1);
  s->kick_off();
  const sim::Command dash = sim::Command::dash(60.0), turn = sim::Command::turn(30.0);
  for (int cycle = 0; cycle < 500; ++cycle) {
    drive(*s, cycle, dash, turn);
    s->step();
  }
  const std::string path = (std::filesystem::temp_directory_path() / "pitch_bench_writer.rcg").string();
  sim::World world = s->world();
  for (auto _ : state) {
    sim::RcgWriter w(path, 6);
    w.write_header(s->params(), s->types());
    for (int t = 1; t <= 6000; ++t) {
      world.time = t;
      w.write_cycle(world, s->params());
    }
    w.close({});
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_RcgWriteMatch)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
