// pitch: the command line. Parses, calls a library, prints.
#include <CLI/CLI.hpp>

#include "tools/cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"pitch: a deterministic in-process RoboCup 2D soccer simulator"};
  app.require_subcommand(1);
  pitch::add_match_command(app);
  pitch::add_conform_command(app);
  pitch::add_bench_command(app);
  pitch::add_batch_command(app);
  pitch::add_merge_command(app);
  pitch::add_report_command(app);
  pitch::add_taxi_command(app);
  pitch::add_render_command(app);
  pitch::add_stats_command(app);
  pitch::add_belief_command(app);
  pitch::add_races_command(app);
  pitch::add_study_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    // A subcommand's callback ends with a non-zero exit code (it printed why).
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : pitch::kExitBadInput;
  }
  return 0;
}
