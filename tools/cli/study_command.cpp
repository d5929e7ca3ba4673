// `pitch study`: variants of a team against one opponent, a batch each, one table.
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "tools/batch/study.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/seed_option.hpp"
#include "tools/match/overrides.hpp"

namespace pitch {

void add_study_command(CLI::App& app) {
  auto c = std::make_shared<StudyConfig>();
  CLI::App* cmd = app.add_subcommand(
      "study",
      "Play each --variant against --against in a batch of its own (the same seeds for every variant) and print\n"
      "one table: wins, the win rate with its 95 % interval, goals and the variant's decision CPU time.\n"
      "E.g. the depth study: --variant maxq:depth=1 --variant maxq:depth=2 --variant maxq:depth=3 "
      "--variant maxq:depth=4 --against rules.");
  cmd->add_option("--variant", c->variants, "team A of one batch (repeat for each variant)")->required();
  cmd->add_option("--against", c->against, "team B of every batch")->capture_default_str();
  cmd->add_option("--matches,-n", c->matches, "matches per variant")->check(CLI::Range(1, 1000000))->capture_default_str();
  cmd->add_option("--seed", c->seed, "run seed of every batch")->check(seed_text())->capture_default_str();
  cmd->add_option("--jobs,-j", c->jobs, "worker threads (0: all cores)")->check(CLI::Range(0, 4096))->capture_default_str();
  cmd->add_option("--out-dir", c->out_dir, "where the results files go: DIR/variant-K.jsonl")->capture_default_str();
  cmd->add_flag("--resume", c->resume, "continue the batches whose results files exist");
  cmd->add_option("--config-dir", c->config_dir, "directory holding server.conf and player.conf");
  cmd->allow_extras();
  cmd->callback([cmd, c] {
    try {
      c->overrides = parameter_overrides(cmd->remaining());
    } catch (const std::invalid_argument& e) {
      std::cerr << "pitch study: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitBadInput);
    }
    try {
      std::size_t variant = 0;
      int last_done = 0;
      const auto rows = run_study(*c, [&](const MatchRow&, int done, int total) {
        if (done < last_done) ++variant;
        last_done = done;
        if (done % 10 == 0 || done == total)
          std::cerr << fmt::format("pitch study: variant {} of {}: {}/{} matches\n", variant + 1, c->variants.size(),
                                   done, total);
      });
      std::cout << format_study(rows);
      for (std::size_t k = 0; k < c->variants.size(); ++k)
        std::cout << fmt::format("  results of {}: {}\n", c->variants[k], study_file(*c, static_cast<int>(k)));
    } catch (const MatchInputError& e) {
      std::cerr << "pitch study: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitBadInput);
    } catch (const ResultFileError& e) {
      std::cerr << "pitch study: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitBadInput);
    } catch (const std::invalid_argument& e) {
      std::cerr << "pitch study: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitBadInput);
    } catch (const std::exception& e) {
      std::cerr << "pitch study: failed: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitFail);
    }
  });
}

}  // namespace pitch
