// `pitch batch`: many seeded matches on worker threads, a results file, a summary.
// `pitch merge`: the summary of several shard files, as one machine would print it.
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "tools/batch/batch.hpp"
#include "tools/batch/batch_progress.hpp"
#include "tools/batch/batch_stats.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/seed_option.hpp"
#include "tools/match/overrides.hpp"

namespace pitch {
namespace {

// Exit status of a run stopped by SIGINT / SIGTERM (the shell's 128 + SIGINT).
constexpr int kExitInterrupted = 130;

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) {
  g_stop = true;
  static const char msg[] = "\npitch batch: stopping: the running matches finish and are written "
                            "(again to abandon them; then --resume)\n";
  const ssize_t ignored = ::write(STDERR_FILENO, msg, sizeof msg - 1);
  (void)ignored;
}

// SIGINT / SIGTERM set the stop flag once; the handler resets itself (SA_RESETHAND), so a
// second signal ends the process at once. Rows already written are complete lines either way.
class StopSignals {
 public:
  StopSignals() {
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

// The rcss-style parameter overrides among the arguments CLI11 did not recognise.
std::vector<std::string> parameter_overrides(const std::vector<std::string>& extras, const char* command) {
  try {
    return pitch::parameter_overrides(extras);
  } catch (const std::invalid_argument& e) {
    std::cerr << "pitch " << command << ": " << e.what() << "\n";
    throw CLI::RuntimeError(kExitBadInput);
  }
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw std::runtime_error(path + ": cannot write");
}

struct BatchArgs {
  BatchConfig config;
  std::string shard = "1/1";
  std::string summary_json;
};

void run_batch_command(CLI::App* cmd, BatchArgs& args) {
  BatchConfig& config = args.config;
  config.run.overrides = parameter_overrides(cmd->remaining(), "batch");
  try {
    config.run.shard = parse_shard(args.shard);
  } catch (const std::invalid_argument& e) {
    std::cerr << "pitch batch: --shard " << e.what() << "\n";
    throw CLI::RuntimeError(kExitBadInput);
  }
  if (config.jobs < 0) {
    std::cerr << "pitch batch: --jobs " << config.jobs << ": need 0 (all cores) or more\n";
    throw CLI::RuntimeError(kExitBadInput);
  }
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  std::unique_ptr<BatchProgressDisplay> display;
  BatchOutcome outcome;
  try {
    StopSignals signals;
    g_stop = false;
    auto on_resume = [&](const BatchOutcome& o) {
      if (o.dropped_truncated)
        std::cerr << "pitch batch: " << config.out
                  << ": the last line was incomplete (a killed run); dropped it, that match is played again\n";
      if (o.resumed > 0)
        std::cerr << fmt::format("pitch batch: {}: resuming: {} matches finished, {} to play\n", config.out,
                                 o.resumed, o.planned);
      const int total = shard_size(config.run.matches, config.run.shard);
      display = std::make_unique<BatchProgressDisplay>(stderr, terminal, total);
      for (const MatchRow& r : o.rows) display->count_resumed(r);
    };
    outcome = run_batch(
        config, [&](const MatchRow& row, int done, int) { display->finished(row, done); }, &g_stop, on_resume);
    if (display) display->close();
  } catch (const MatchInputError& e) {
    std::cerr << "pitch batch: " << e.what() << "\n";
    throw CLI::RuntimeError(kExitBadInput);
  } catch (const ResultFileError& e) {
    std::cerr << "pitch batch: " << e.what() << "\n";
    throw CLI::RuntimeError(kExitBadInput);
  } catch (const std::exception& e) {
    if (display) display->close();
    std::cerr << "pitch batch: failed: " << e.what() << "\n";
    throw CLI::RuntimeError(kExitFail);
  }
  const BatchSummary summary = summarize(config.run, outcome.rows);
  std::cout << format_summary(summary);
  if (config.run.shard.count > 1)
    std::cout << fmt::format("  (shard {}: merge the shard files with `pitch merge` for the whole run)\n",
                             config.run.shard.text());
  std::cout << "  results: " << config.out << (config.csv.empty() ? "" : ", CSV: " + config.csv) << "\n";
  std::cout.flush();
  if (!args.summary_json.empty()) {
    try {
      write_text_file(args.summary_json, summary_json(summary) + "\n");
    } catch (const std::exception& e) {
      std::cerr << "pitch batch: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitFail);
    }
  }
  if (outcome.stopped) {
    std::cerr << fmt::format("pitch batch: stopped after {} of {} matches; every written row is complete; "
                             "continue with the same command and --resume\n",
                             outcome.played, outcome.planned);
    throw CLI::RuntimeError(kExitInterrupted);
  }
}

struct MergeArgs {
  std::vector<std::string> files;
  bool json = false;
  std::string csv;
  std::string summary_json;
};

void run_merge_command(const MergeArgs& args) {
  try {
    const MergedResults merged = merge_results(args.files);
    for (const std::string& w : merged.warnings) std::cerr << "pitch merge: " << w << "\n";
    const BatchSummary summary = summarize(merged.run, merged.rows);
    if (args.json) std::cout << summary_json(summary) << "\n";
    else std::cout << format_summary(summary);
    if (!args.summary_json.empty()) write_text_file(args.summary_json, summary_json(summary) + "\n");
    if (!args.csv.empty()) write_csv(args.csv, merged.rows);
  } catch (const ResultFileError& e) {
    std::cerr << "pitch merge: " << e.what() << "\n";
    throw CLI::RuntimeError(kExitBadInput);
  } catch (const std::exception& e) {
    std::cerr << "pitch merge: failed: " << e.what() << "\n";
    throw CLI::RuntimeError(kExitFail);
  }
}

}  // namespace

void add_batch_command(CLI::App& app) {
  auto args = std::make_shared<BatchArgs>();
  BatchConfig& c = args->config;
  CLI::App* cmd = app.add_subcommand(
      "batch",
      "Play many seeded matches of team A against team B on worker threads (sides swapped in odd matches),\n"
      "write one JSON line per match to --out and print the summary with 95 % intervals.\n"
      "Match i is seeded with SplitMix64(seed, i): the rows do not depend on --jobs.\n"
      "Parameters are overridden as for `pitch match`: server::half_time=30.");
  cmd->add_option("--left,-a", c.run.team_a, "team A (left in even-numbered matches)")->capture_default_str();
  cmd->add_option("--right,-b", c.run.team_b, "team B (left in odd-numbered matches)")->capture_default_str();
  cmd->add_option("--matches,-n", c.run.matches, "number of matches in the run")->capture_default_str();
  cmd->add_option("--jobs,-j", c.jobs, "worker threads (0: all cores)")->capture_default_str();
  cmd->add_option("--seed", c.run.seed, "run seed")->check(seed_text())->capture_default_str();
  cmd->add_option("--out,-o", c.out, "results file (JSON Lines)")->capture_default_str();
  cmd->add_option("--logs", c.logs_dir, "keep each match's rcg log as DIR/match-00042.rcg");
  cmd->add_flag("--resume", c.resume, "continue the run in --out: skip its finished matches");
  cmd->add_option("--shard", args->shard, "play only the matches i with i % N == K-1 (K/N, 1-based)")
      ->capture_default_str();
  cmd->add_option("--csv", c.csv, "also write the rows as CSV to this file");
  cmd->add_option("--summary-json", args->summary_json, "also write the summary as JSON to this file");
  cmd->add_flag("--fsync", c.fsync, "fsync the results file after every row");
  cmd->add_option("--config-dir", c.config_dir, "directory holding server.conf and player.conf");
  cmd->allow_extras();
  cmd->callback([cmd, args] { run_batch_command(cmd, *args); });
}

void add_merge_command(CLI::App& app) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Merge the results files of the shards of one batch run and print the run's summary.");
  cmd->add_option("files", args->files, "results files (JSON Lines from pitch batch)")->required();
  cmd->add_flag("--json", args->json, "print the summary as one JSON line instead of the table");
  cmd->add_option("--csv", args->csv, "also write all rows as CSV to this file");
  cmd->add_option("--summary-json", args->summary_json, "also write the summary as JSON to this file");
  cmd->callback([args] { run_merge_command(*args); });
}

}  // namespace pitch
