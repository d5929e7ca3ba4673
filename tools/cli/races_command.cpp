// `pitch races`: the planner's race against the simulator — passes kicked as `maxq` kicks
// them, raced with the interception skill, the advantage table and the fitted logistic of
// race_probability (README, "The planner's race").
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "tools/cli/commands.hpp"
#include "tools/cli/seed_option.hpp"
#include "tools/races/races.hpp"

namespace pitch {

void add_races_command(CLI::App& app) {
  auto options = std::make_shared<RaceOptions>();
  CLI::App* cmd = app.add_subcommand(
      "races", "Race simulated passes as maxq kicks them and fit the race's logistic in the cycle advantage.");
  cmd->add_option("--passes", options->passes, "passes raced (default 20000)")->check(CLI::Range(1, 100000000));
  cmd->add_option("--seed", options->seed, "seed of the situations, the noise and the player types (default 1)")
      ->check(seed_text());
  cmd->add_option("--hetero", options->hetero_share,
                  "share of the players of a random heterogeneous type, the others type 0 (default 0.5)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--tail-share", options->tail_share,
                  "share of the passes beyond the race's clamp that are raced (default 0.35)")
      ->check(CLI::Range(0.0, 1.0));
  auto csv = std::make_shared<std::string>();
  cmd->add_option("--csv", *csv, "also write every pass to this file (advantage,p,end,opponents,kicks,cycles)");
  cmd->callback([options, csv] {
    const auto start = std::chrono::steady_clock::now();
    const RaceData data = simulate_passes(*options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!csv->empty()) {
      std::ofstream out(*csv);
      out << races_csv(data.passes);
      if (!out) {
        std::cerr << "pitch races: cannot write " << *csv << "\n";
        throw CLI::RuntimeError(kExitBadInput);
      }
    }
    std::cout << format_races(*options, data, seconds) << std::flush;
  });
}

}  // namespace pitch
