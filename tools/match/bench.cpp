#include "tools/match/bench.hpp"

#include <chrono>

#include "sim/match.hpp"
#include "sim/state_hash.hpp"

namespace pitch {

std::vector<MatchConfig> bench_matches() {
  std::vector<MatchConfig> out;
  // Seeds whose short matches score (0-1, 1-2, 2-0), so that goals, kick-offs after them and
  // both teams' attacks are in the signature.
  for (std::uint64_t seed : {5u, 7u, 12u}) {
    MatchConfig c;
    c.left_team = "chaser";
    c.right_team = "chaser";
    c.seed = seed;
    // Fixed parameters, independent of whatever configs/ holds: the signature must
    // change only when behaviour does.
    c.read_config_files = false;
    c.overrides = {"server::half_time=30", "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false"};
    c.write_log = false;
    out.push_back(c);
  }
  return out;
}

BenchResult run_bench() {
  const auto started = std::chrono::steady_clock::now();
  BenchResult bench;
  sim::Fnv1a64 all;
  for (const MatchConfig& config : bench_matches()) {
    sim::Fnv1a64 one;
    BenchMatch m;
    m.result = run_match(config, [&](const sim::Simulator& sim) {
      const std::uint64_t h = sim::state_hash(sim);
      one.add_u64(h);
      all.add_u64(h);
    });
    m.signature = one.value();
    bench.steps += m.result.steps;
    bench.matches.push_back(m);
  }
  bench.signature = all.value();
  bench.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return bench;
}

}  // namespace pitch
