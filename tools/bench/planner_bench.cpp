// Google Benchmarks of the planner on Taxi (issue 4's three counts), each with the
// reference's 10 % refresh coin (arg 10) and without it (arg 0):
//   BM_MaxqOpColdDecision      a fresh agent's first decision (empty cache)
//   BM_MaxqOpPersistentEpisode one episode of an agent whose cache persists (warmed by
//                              1000 episodes first: the paper's protocol after its start)
//   BM_MaxqOpFreshAgentEpisode one episode of a fresh agent (cold start included)
// plus the best-first variant and value iteration.
// Run: tools/pitch bench-micro --benchmark_filter='MaxqOp|BestFirst|ValueIteration' --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <vector>

#include "planner/best_first.hpp"
#include "planner/domains/taxi.hpp"
#include "planner/episode.hpp"
#include "planner/maxq_op.hpp"
#include "planner/value_iteration.hpp"

namespace {

using planner::BestFirst;
using planner::MaxqOp;
using planner::SplitMix64Source;
using planner::taxi::Taxi;

MaxqOp<Taxi>::Options maxq_options(const benchmark::State& state) {
  MaxqOp<Taxi>::Options o;
  o.refresh_probability = static_cast<double>(state.range(0)) / 100.0;
  return o;
}

void BM_MaxqOpColdDecision(benchmark::State& state) {
  const Taxi taxi;
  const auto starts = taxi.start_states();
  const auto options = maxq_options(state);
  std::size_t i = 0;
  std::int64_t evaluations = 0;
  for (auto _ : state) {
    SplitMix64Source rng(i);
    MaxqOp<Taxi> agent(taxi, options, rng);
    benchmark::DoNotOptimize(agent.decide(starts[i % starts.size()]));
    evaluations += agent.stats().evaluations;
    ++i;
  }
  state.counters["evaluations"] = benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_MaxqOpColdDecision)->Arg(10)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_MaxqOpPersistentEpisode(benchmark::State& state) {
  const Taxi taxi;
  SplitMix64Source rng(1), env(2);
  MaxqOp<Taxi> agent(taxi, maxq_options(state), rng);
  for (int e = 0; e < 1000; ++e) planner::run_episode(taxi, agent, taxi.sample_start(env), env, taxi.max_steps());
  const auto before = agent.stats();
  std::int64_t steps = 0;
  for (auto _ : state) {
    const auto r = planner::run_episode(taxi, agent, taxi.sample_start(env), env, taxi.max_steps());
    steps += r.steps;
    benchmark::DoNotOptimize(r.total_reward);
  }
  const auto after = agent.stats();
  state.counters["decisions"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kAvgIterations);
  state.counters["evaluations"] =
      benchmark::Counter(static_cast<double>(after.evaluations - before.evaluations), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_MaxqOpPersistentEpisode)->Arg(10)->Arg(0)->Unit(benchmark::kMicrosecond);

void BM_MaxqOpFreshAgentEpisode(benchmark::State& state) {
  const Taxi taxi;
  const auto options = maxq_options(state);
  SplitMix64Source env(3);
  std::uint64_t seed = 0;
  std::int64_t evaluations = 0;
  for (auto _ : state) {
    SplitMix64Source rng(seed++);
    MaxqOp<Taxi> agent(taxi, options, rng);
    benchmark::DoNotOptimize(planner::run_episode(taxi, agent, taxi.sample_start(env), env, taxi.max_steps()).total_reward);
    evaluations += agent.stats().evaluations;
  }
  state.counters["evaluations"] = benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_MaxqOpFreshAgentEpisode)->Arg(10)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_BestFirstColdDecision(benchmark::State& state) {
  const Taxi taxi;
  const auto starts = taxi.start_states();
  std::size_t i = 0;
  for (auto _ : state) {
    SplitMix64Source rng(i);
    BestFirst<Taxi> agent(taxi, {}, rng);
    benchmark::DoNotOptimize(agent.decide(starts[i % starts.size()]));
    ++i;
  }
}
BENCHMARK(BM_BestFirstColdDecision)->Unit(benchmark::kMillisecond);

void BM_BestFirstPersistentEpisode(benchmark::State& state) {
  const Taxi taxi;
  SplitMix64Source rng(1), env(2);
  BestFirst<Taxi> agent(taxi, {}, rng);
  for (int e = 0; e < 1000; ++e) planner::run_episode(taxi, agent, taxi.sample_start(env), env, taxi.max_steps());
  for (auto _ : state)
    benchmark::DoNotOptimize(planner::run_episode(taxi, agent, taxi.sample_start(env), env, taxi.max_steps()).total_reward);
}
BENCHMARK(BM_BestFirstPersistentEpisode)->Unit(benchmark::kMicrosecond);

void BM_ValueIterationTaxi(benchmark::State& state) {
  const Taxi taxi;
  for (auto _ : state) benchmark::DoNotOptimize(planner::solve_values(taxi).value(0));
}
BENCHMARK(BM_ValueIterationTaxi)->Unit(benchmark::kMillisecond);

}  // namespace
