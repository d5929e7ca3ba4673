#include "tools/match/bench.hpp"

#include <bit>
#include <chrono>
#include <iterator>
#include <utility>

#include "agents/maxq/situations.hpp"
#include "sim/match.hpp"
#include "sim/state_hash.hpp"

namespace pitch {

std::vector<MatchConfig> bench_matches() {
  std::vector<MatchConfig> out;
  // chaser vs chaser on seeds whose short matches score, so that goals, kick-offs after them
  // and both teams' attacks are in the signature; then the rule-based team against the
  // chaser and against itself, so that every decision of theirs shows too.
  // The MAXQ-OP team, at its defaults and in plain maxq-op search, against the rules team and
  // itself, so that its decisions show as well.
  const std::pair<const char*, const char*> teams[] = {{"chaser", "chaser"}, {"chaser", "chaser"}, {"chaser", "chaser"},
                                                       {"rules", "chaser"},  {"rules", "rules"},   {"maxq", "rules"},
                                                       {"maxq:search=maxq-op", "maxq"}};
  const std::uint64_t seeds[] = {5u, 7u, 12u, 3u, 4u, 6u, 8u};
  for (std::size_t i = 0; i < std::size(seeds); ++i) {
    MatchConfig c;
    c.left_team = teams[i].first;
    c.right_team = teams[i].second;
    c.seed = seeds[i];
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
  // The planner's choices on a fixed set of positions, at every depth: behaviour and value.
  static const sim::ServerParams sp;
  agents::maxq::Planners planners;
  for (int depth = 1; depth <= 4; ++depth) {
    agents::maxq::MaxqOptions o;
    o.depth = depth;
    for (const agents::maxq::PlannedSituation& ps : agents::maxq::sample_situations(7, kBenchPositions, depth, sp)) {
      const agents::maxq::Plan p = planners.plan(ps, o);
      all.add_u64(static_cast<std::uint64_t>(p.behaviour));
      all.add_u64(std::bit_cast<std::uint64_t>(p.value));
      ++bench.positions;
    }
  }
  bench.signature = all.value();
  bench.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return bench;
}

}  // namespace pitch
