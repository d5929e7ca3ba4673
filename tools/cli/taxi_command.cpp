// `pitch taxi`: the MAXQ-OP paper's Taxi table over the same seeded episodes for every planner.
#include <iostream>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "tools/cli/commands.hpp"
#include "tools/cli/seed_option.hpp"
#include "tools/taxi/taxi_table.hpp"

namespace pitch {

void add_taxi_command(CLI::App& app) {
  struct Args {
    std::string planner = "all";
    int episodes = 1000;
    std::uint64_t seed = 1;
    std::string walls = "standard";
    std::string cache = "persistent";
    std::string uct = "corrected";
    double uct_c = -1.0;
    int lrtdp_trials = 1000;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "taxi", "Play the Taxi table of the MAXQ-OP paper: every planner on the same seeded episodes.");
  cmd->add_option("--planner", args->planner, "maxq-op | best-first | uct | lrtdp | optimal | all")
      ->check(CLI::IsMember({"maxq-op", "best-first", "uct", "lrtdp", "optimal", "all"}));
  cmd->add_option("--episodes", args->episodes, "episodes per planner (default 1000)")->check(CLI::Range(1, 100000000));
  cmd->add_option("--seed", args->seed, "seed of the start-state, environment and planner streams (default 1)")
      ->check(seed_text());
  cmd->add_option("--walls", args->walls, "standard (Dietterich's map, cap 128) | reference2015 (v2015 one-way wall, cap 1024)")
      ->check(CLI::IsMember({"standard", "reference2015"}));
  cmd->add_option("--cache", args->cache, "persistent: one agent for all episodes (the paper) | per-episode: clear() before each")
      ->check(CLI::IsMember({"persistent", "per-episode"}));
  cmd->add_option("--uct", args->uct, "UCT settings: corrected (default) | reference (the release's; never delivers)")
      ->check(CLI::IsMember({"corrected", "reference"}));
  cmd->add_option("--uct-c", args->uct_c, "replace UCT's exploration constant c")->check(CLI::Range(0.0, 1e9));
  cmd->add_option("--lrtdp-trials", args->lrtdp_trials, "LRTDP trials per decision (default 1000)")
      ->check(CLI::Range(1, 100000000));
  cmd->add_flag("--json", args->json, "print the table as JSON (one object per planner)");
  cmd->callback([args] {
    TaxiTableConfig config;
    if (args->planner != "all") config.planners = {parse_taxi_planner(args->planner)};
    config.episodes = args->episodes;
    config.seed = args->seed;
    config.walls = args->walls == "reference2015" ? planner::taxi::TaxiWalls::Reference2015
                                                  : planner::taxi::TaxiWalls::Standard;
    config.persistent = args->cache == "persistent";
    config.uct_reference = args->uct == "reference";
    config.uct_exploration = args->uct_c;
    config.lrtdp_trials = args->lrtdp_trials;
    try {
      const TaxiTable table = run_taxi_table(config);
      if (args->json)
        std::cout << taxi_table_json(table).dump(2) << "\n";
      else
        std::cout << format_taxi_table(table);
      std::cout << std::flush;
    } catch (const std::invalid_argument& e) {
      std::cerr << "pitch taxi: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitBadInput);
    }
  });
}

}  // namespace pitch
