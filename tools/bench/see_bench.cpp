// Google Benchmarks of the see message: building it for all 22 players at kick-off (the
// worst cycle: everyone gets one), the schedule-driven cycle (normal view: half of them), and
// formatting one see as text (debugging/protocol work only).
// Run: build/tools/pitch_benchmarks --benchmark_filter=See
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <memory>

#include "agents/chaser/formation.hpp"
#include "sim/see.hpp"
#include "sim/text/see_text.hpp"
#include "sim/simulator.hpp"

namespace {

using sim::Side;

// 22 players at the chaser's kick-off places (the right side mirrored), each facing the ball
// at the centre spot with the default normal (120 degree, synch-see) view.
std::unique_ptr<sim::Simulator> kick_off_stadium() {
  const sim::Params params;
  auto s = std::make_unique<sim::Simulator>(params, 1);
  s->set_team_name(Side::Left, "left");
  s->set_team_name(Side::Right, "right");
  for (Side side : {Side::Left, Side::Right})
    for (int unum = 1; unum <= sim::kTeamSize; ++unum) {
      s->connect(side, unum, unum == 1);
      sim::Player& p = s->world().player(side, unum);
      const sim::Vec2 own = agents::chaser::kick_off_position(unum);
      p.pos = {own.x * sim::side_sign(side), own.y * sim::side_sign(side)};
      p.body = p.body_pending = (sim::Vec2{0.0, 0.0} - p.pos).th();
    }
  return s;
}

void BM_SeeBuild22KickOff(benchmark::State& state) {
  auto s = kick_off_stadium();
  std::array<sim::Rng, sim::kNumPlayers> rngs;
  for (int i = 0; i < sim::kNumPlayers; ++i) rngs[static_cast<std::size_t>(i)] = sim::Rng(1, sim::StreamId::SeeNoiseBase, i);
  std::array<sim::See, sim::kNumPlayers> sees;
  std::size_t objects = 0;
  for (auto _ : state) {
    for (int slot = 0; slot < sim::kNumPlayers; ++slot)
      sim::build_see(*s, slot, rngs[static_cast<std::size_t>(slot)], sees[static_cast<std::size_t>(slot)]);
    objects = 0;
    for (const sim::See& v : sees) objects += v.objects.size();
    benchmark::DoNotOptimize(sees.data());
  }
  state.SetItemsProcessed(state.iterations() * sim::kNumPlayers);
  state.counters["objects_per_see"] = static_cast<double>(objects) / sim::kNumPlayers;
}
BENCHMARK(BM_SeeBuild22KickOff);

void BM_SeeCycle22KickOff(benchmark::State& state) {
  auto s = kick_off_stadium();
  std::array<sim::Rng, sim::kNumPlayers> rngs;
  for (int i = 0; i < sim::kNumPlayers; ++i) rngs[static_cast<std::size_t>(i)] = sim::Rng(1, sim::StreamId::SeeNoiseBase, i);
  std::array<sim::See, sim::kNumPlayers> sees;
  for (auto _ : state) {
    for (int slot = 0; slot < sim::kNumPlayers; ++slot)
      sim::make_see_into(*s, slot, rngs[static_cast<std::size_t>(slot)], sees[static_cast<std::size_t>(slot)]);
    benchmark::DoNotOptimize(sees.data());
  }
  state.SetItemsProcessed(state.iterations() * sim::kNumPlayers);
}
BENCHMARK(BM_SeeCycle22KickOff);

void BM_SeeFormat(benchmark::State& state) {
  auto s = kick_off_stadium();
  sim::Rng rng(1, sim::StreamId::SeeNoiseBase, 5);
  sim::See see;
  sim::build_see(*s, 5, rng, see);
  const sim::SeeTextStyle style = sim::see_text_style(*s, 5);
  std::string text;
  for (auto _ : state) {
    text.clear();
    sim::append_see(text, see, style);
    benchmark::DoNotOptimize(text.data());
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_SeeFormat);

}  // namespace
