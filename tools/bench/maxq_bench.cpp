// Google Benchmarks of the `maxq` team's planner: one ball holder's decision on sampled
// situations (agents/maxq/situations.hpp), per search depth (the analogue of Table 1 of
// Zhang & Chen 2013), best-first and plain MAXQ-OP at the default node budget.
// Run: tools/pitch bench-micro --benchmark_filter=Maxq --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include "agents/maxq/situations.hpp"

namespace {

using namespace agents::maxq;

void decide(benchmark::State& state, Search search) {
  static const sim::ServerParams sp;
  const int depth = static_cast<int>(state.range(0));
  const auto situations = sample_situations(7, 64, depth, sp);
  MaxqOptions o;
  o.depth = depth;
  o.search = search;
  Planners planners;  // as the agent keeps them
  std::size_t i = 0;
  std::int64_t models = 0;
  for (auto _ : state) {
    const Plan p = planners.plan(situations[i % situations.size()], o);
    benchmark::DoNotOptimize(p.behaviour);
    models += p.models;
    ++i;
  }
  state.counters["models"] = benchmark::Counter(static_cast<double>(models), benchmark::Counter::kAvgIterations);
}

void BM_MaxqHolderDecision(benchmark::State& state) { decide(state, Search::BestFirst); }
BENCHMARK(BM_MaxqHolderDecision)->DenseRange(1, 4)->Unit(benchmark::kMicrosecond);

void BM_MaxqOpHolderDecision(benchmark::State& state) { decide(state, Search::MaxqOp); }
BENCHMARK(BM_MaxqOpHolderDecision)->Arg(3)->Unit(benchmark::kMicrosecond);

}  // namespace
