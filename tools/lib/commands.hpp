// The pitch subcommands. Each lives in its own file under tools/lib and registers
// itself on the CLI11 app; main.cpp only wires them together. A callback that fails
// throws CLI::RuntimeError(exit code) after printing its message.
#pragma once

namespace CLI {
class App;
}

namespace pitch {

/// Exit codes shared by every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFail = 1;       ///< the command ran and found a failure (e.g. a FAIL row)
inline constexpr int kExitBadInput = 2;   ///< bad config, argument, log or result file

void add_match_command(CLI::App& app);    // tools/lib/match_command.cpp
void add_conform_command(CLI::App& app);  // tools/lib/conform_command.cpp
void add_bench_command(CLI::App& app);    // tools/lib/bench_command.cpp
void add_batch_command(CLI::App& app);    // tools/lib/batch_command.cpp
void add_merge_command(CLI::App& app);    // tools/lib/batch_command.cpp
void add_report_command(CLI::App& app);   // tools/lib/report_command.cpp
void add_taxi_command(CLI::App& app);     // tools/lib/taxi_command.cpp
void add_render_command(CLI::App& app);   // tools/lib/render_command.cpp

}  // namespace pitch
