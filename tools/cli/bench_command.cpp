// `pitch bench`: plays the bench matches and prints their signatures and the time.
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "tools/match/bench.hpp"
#include "tools/cli/commands.hpp"

namespace pitch {

void add_bench_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "bench", "Play the fixed seeded bench matches and print the behaviour signature and the time.");
  cmd->callback([] {
    try {
      const BenchResult b = run_bench();
      for (const BenchMatch& m : b.matches) {
        const MatchResult& r = m.result;
        std::cout << fmt::format("match seed {}: {} {} - {} {}  cycles {}  steps {}  signature {:016x}\n", r.seed,
                                 r.teams[0], r.score[0], r.score[1], r.teams[1], r.cycles, r.steps, m.signature);
      }
      std::cout << fmt::format("signature {:016x}  matches {}  steps {}  positions {}  wall {:.3f} s  ({:.0f} steps/s)\n",
                               b.signature, b.matches.size(), b.steps, b.positions, b.wall_seconds,
                               b.wall_seconds > 0 ? b.steps / b.wall_seconds : 0.0)
                << std::flush;
    } catch (const std::exception& e) {
      std::cerr << "pitch bench: failed: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitFail);
    }
  });
}

}  // namespace pitch
