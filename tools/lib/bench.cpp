#include "tools/lib/bench.hpp"

#include <chrono>

#include "tools/lib/world_hash.hpp"

namespace pitch {

std::vector<MatchConfig> bench_matches() {
  std::vector<MatchConfig> out;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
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
  WorldHash all;
  for (const MatchConfig& config : bench_matches()) {
    WorldHash one;
    BenchMatch m;
    m.result = run_match(config, [&](const sim::Simulator& sim) {
      one.add(sim.world());
      all.add(sim.world());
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
