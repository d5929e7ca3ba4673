// Google Benchmarks of the baseline planners per decision: UCT (1024 simulations, the
// reference and the corrected settings) and LRTDP (cold: solving from an empty table;
// warm: a persistent agent's episodes), on Taxi and on the Corridor.
// Run: tools/pitch bench-micro --benchmark_filter='Uct|Lrtdp' --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include "planner/domains/corridor.hpp"
#include "planner/domains/taxi.hpp"
#include "planner/domains/taxi_bound.hpp"
#include "planner/episode.hpp"
#include "planner/lrtdp.hpp"
#include "planner/uct.hpp"

namespace {

using planner::SplitMix64Source;
using planner::taxi::Taxi;

planner::UctOptions uct_setting(int corrected) {
  return corrected ? planner::UctOptions::corrected() : planner::UctOptions::reference();
}

// One decision of a fresh UCT (empty tables) from a fixed Taxi start; arg 0 reference, 1 corrected.
void BM_UctTaxiFreshDecision(benchmark::State& state) {
  const Taxi taxi;
  const auto s = Taxi::make_state(2, 2, 1, 3);
  SplitMix64Source rng(1);
  for (auto _ : state) {
    planner::Uct<Taxi> uct(taxi, uct_setting(static_cast<int>(state.range(0))), rng);
    benchmark::DoNotOptimize(uct.decide(s));
  }
}
BENCHMARK(BM_UctTaxiFreshDecision)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Decisions of one corrected UCT agent along seeded episodes (tables kept, as in the table).
void BM_UctTaxiPersistentDecision(benchmark::State& state) {
  const Taxi taxi;
  SplitMix64Source rng(1), env(2), starts(3);
  planner::Uct<Taxi> uct(taxi, planner::UctOptions::corrected(), rng);
  auto s = taxi.sample_start(starts);
  for (auto _ : state) {
    if (taxi.is_terminal(s)) {
      uct.new_episode();
      s = taxi.sample_start(starts);
    }
    const auto a = uct.decide(s);
    s = taxi.sample(s, a, env).next;
  }
}
BENCHMARK(BM_UctTaxiPersistentDecision)->Unit(benchmark::kMillisecond);

void BM_UctCorridorFreshDecision(benchmark::State& state) {
  const planner::Corridor corridor;
  SplitMix64Source rng(1);
  for (auto _ : state) {
    planner::Uct<planner::Corridor> uct(corridor, planner::UctOptions::corrected(), rng);
    benchmark::DoNotOptimize(uct.decide({1, 2, 0}));
  }
}
BENCHMARK(BM_UctCorridorFreshDecision)->Unit(benchmark::kMillisecond);

planner::Lrtdp<Taxi>::Options lrtdp_taxi(const Taxi& taxi) {
  planner::Lrtdp<Taxi>::Options o;
  o.heuristic = [&taxi](planner::taxi::TaxiState s) { return planner::taxi::taxi_upper_bound(taxi, s); };
  return o;
}

// The first decision of a fresh LRTDP (trials until the start state is solved).
void BM_LrtdpTaxiColdDecision(benchmark::State& state) {
  const Taxi taxi;
  const auto s = Taxi::make_state(2, 2, 1, 3);
  SplitMix64Source rng(1);
  for (auto _ : state) {
    planner::Lrtdp<Taxi> lrtdp(taxi, lrtdp_taxi(taxi), rng);
    benchmark::DoNotOptimize(lrtdp.decide(s));
  }
}
BENCHMARK(BM_LrtdpTaxiColdDecision)->Unit(benchmark::kMillisecond);

// A whole episode with a fresh LRTDP agent (the per-episode protocol).
void BM_LrtdpTaxiFreshAgentEpisode(benchmark::State& state) {
  const Taxi taxi;
  SplitMix64Source rng(1), env(2), starts(3);
  for (auto _ : state) {
    planner::Lrtdp<Taxi> lrtdp(taxi, lrtdp_taxi(taxi), rng);
    benchmark::DoNotOptimize(planner::run_episode(taxi, lrtdp, taxi.sample_start(starts), env, taxi.max_steps()));
  }
}
BENCHMARK(BM_LrtdpTaxiFreshAgentEpisode)->Unit(benchmark::kMillisecond);

// Episodes of one persistent LRTDP agent (warm after the first few).
void BM_LrtdpTaxiPersistentEpisode(benchmark::State& state) {
  const Taxi taxi;
  SplitMix64Source rng(1), env(2), starts(3);
  planner::Lrtdp<Taxi> lrtdp(taxi, lrtdp_taxi(taxi), rng);
  for (int e = 0; e < 200; ++e) planner::run_episode(taxi, lrtdp, taxi.sample_start(starts), env, taxi.max_steps());
  for (auto _ : state)
    benchmark::DoNotOptimize(planner::run_episode(taxi, lrtdp, taxi.sample_start(starts), env, taxi.max_steps()));
}
BENCHMARK(BM_LrtdpTaxiPersistentEpisode)->Unit(benchmark::kMicrosecond);

void BM_LrtdpCorridorColdDecision(benchmark::State& state) {
  const planner::Corridor corridor;
  SplitMix64Source rng(1);
  for (auto _ : state) {
    planner::Lrtdp<planner::Corridor> lrtdp(corridor, {}, rng);
    benchmark::DoNotOptimize(lrtdp.decide({1, 2, 0}));
  }
}
BENCHMARK(BM_LrtdpCorridorColdDecision)->Unit(benchmark::kMicrosecond);

}  // namespace
