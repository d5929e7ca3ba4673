// `pitch belief`: plays one match and prints how far every agent's belief was from the true
// world, cycle by cycle (tools/match/belief_error.hpp).
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "tools/cli/commands.hpp"
#include "tools/cli/seed_option.hpp"
#include "tools/match/belief_error.hpp"
#include "tools/match/overrides.hpp"

namespace pitch {

void add_belief_command(CLI::App& app) {
  auto config = std::make_shared<MatchConfig>();
  CLI::App* cmd = app.add_subcommand(
      "belief", "Play one match (no game log) and measure every agent's belief against the true world every cycle:\n"
                "own position, ball, teammates, opponents; median and p95 error, for all cycles, those seen this\n"
                "cycle and those not seen for 5 cycles or more. Parameters are overridden as for `pitch match`.");
  cmd->add_option("--left", config->left_team, "left team")->capture_default_str();
  cmd->add_option("--right", config->right_team, "right team")->capture_default_str();
  cmd->add_option("--seed", config->seed, "match seed")->check(seed_text())->capture_default_str();
  auto say = std::make_shared<bool>(false);
  cmd->add_flag("--say", *say,
                "every agent with a belief also says agents::world_model::say_this_cycle's message (as a team would)");
  cmd->add_option("--config-dir", config->config_dir,
                  "directory holding server.conf and player.conf (default: configs/ of the repository)");
  cmd->allow_extras();
  cmd->callback([cmd, config, say] {
    try {
      config->overrides = parameter_overrides(cmd->remaining());
    } catch (const std::invalid_argument& e) {
      std::cerr << "pitch belief: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitBadInput);
    }
    try {
      const BeliefReport report = measure_belief(*config, *say);
      std::cout << format_belief_report(report) << std::flush;
    } catch (const MatchInputError& e) {
      std::cerr << "pitch belief: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitBadInput);
    } catch (const std::exception& e) {
      std::cerr << "pitch belief: failed: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitFail);
    }
  });
}

}  // namespace pitch
