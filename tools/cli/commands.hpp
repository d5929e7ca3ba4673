// The pitch subcommands. Each lives in its own file under tools/cli and registers
// itself on the CLI11 app; main.cpp only wires them together. A callback that fails
// throws CLI::RuntimeError(exit code) after printing its message.
#pragma once
#include "tools/exit_codes.hpp"

namespace CLI {
class App;
}

namespace pitch {

void add_match_command(CLI::App& app);    // tools/cli/match_command.cpp
void add_conform_command(CLI::App& app);  // tools/cli/conform_command.cpp
void add_bench_command(CLI::App& app);    // tools/cli/bench_command.cpp
void add_batch_command(CLI::App& app);    // tools/cli/batch_command.cpp
void add_merge_command(CLI::App& app);    // tools/cli/batch_command.cpp
void add_report_command(CLI::App& app);   // tools/cli/report_command.cpp
void add_taxi_command(CLI::App& app);     // tools/cli/taxi_command.cpp
void add_render_command(CLI::App& app);   // tools/cli/render_command.cpp
void add_stats_command(CLI::App& app);    // tools/cli/stats_command.cpp
void add_belief_command(CLI::App& app);   // tools/cli/belief_command.cpp
void add_races_command(CLI::App& app);    // tools/cli/races_command.cpp
void add_study_command(CLI::App& app);    // tools/cli/study_command.cpp

}  // namespace pitch
