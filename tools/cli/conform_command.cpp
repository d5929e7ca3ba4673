// `pitch conform PATH...`: replays recorded rcssserver traces and prints one row per segment.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "tools/cli/commands.hpp"
#include "tools/conform/conform.hpp"

namespace pitch {

void add_conform_command(CLI::App& app) {
  struct Args {
    std::vector<std::string> paths;
    conform::Options options;
    bool json = false;
    bool failures_only = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "conform",
      "Replay recorded rcssserver traces (.jsonl) and compare every cycle with the simulation: states, and the "
      "sense_body and hear messages each player received");
  cmd->add_option("paths", args->paths, "trace files or directories of .jsonl traces")->required();
  cmd->add_flag("--json", args->json, "machine-readable output");
  cmd->add_flag("--failures", args->failures_only, "list only the failing rows");
  cmd->add_option("--tolerance", args->options.tolerance,
                  "largest accepted error of positions, velocities, angles (deg) and stamina terms")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--alpha", args->options.alpha, "significance level of the KS tests of noise-on traces")
      ->capture_default_str()
      ->check(CLI::Range(1e-12, 0.5));
  cmd->add_option("--noise-seed", args->options.noise_seed,
                  "noise-on traces: repetition k runs with physics seed noise-seed + k")
      ->capture_default_str();
  cmd->add_flag("--params-from-conf", args->options.params_from_conf,
                "the server had read its own server.conf: replay the header's parameters as rcssserver's "
                "conf reader holds them (0.94 -> 0.9400000000000001); tests/data/rcss/collisions.jsonl is one");
  cmd->callback([args] {
    const int rc = conform::run_conform(args->paths, args->options, args->json, args->failures_only, std::cout,
                                        std::cerr);
    if (rc != kExitOk) throw CLI::RuntimeError(rc);
  });
}

}  // namespace pitch
