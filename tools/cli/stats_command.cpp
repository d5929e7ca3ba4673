// `pitch stats LOG...`: per-match statistics from rcg logs (JSON lines, CSV, a summary table).
// `pitch stats --compare A... -- B...`: two sets of logs or batch results files compared.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "tools/cli/commands.hpp"
#include "tools/stats/measure_table.hpp"
#include "tools/stats/stats_row.hpp"
#include "tools/stats/stats_run.hpp"

namespace pitch {
namespace {

// Plain progress lines (not a terminal) only for runs at least this long, one per tenth.
constexpr int kPlainProgressMin = 20;

struct StatsArgs {
  std::vector<std::string> logs;     // positionals: the logs, or set B with --compare
  std::vector<std::string> compare;  // set A
  int jobs = 0;
  std::string csv;
  std::string out;
  std::string team;
  bool quiet = false;
};

// Progress on stderr: a counter redrawn in place on a terminal, a line per tenth otherwise.
class Progress {
 public:
  Progress(bool quiet, const char* what) : quiet_(quiet), terminal_(::isatty(STDERR_FILENO) == 1), what_(what) {}
  void update(int done, int total) {
    if (quiet_) return;
    if (terminal_) {
      std::fputs(fmt::format("\rpitch stats: {}/{} {}\x1b[K", done, total, what_).c_str(), stderr);
      drawn_ = true;
    } else if (total >= kPlainProgressMin && (10L * done / total != 10L * (done - 1) / total)) {
      std::fputs(fmt::format("pitch stats: {}/{} {}\n", done, total, what_).c_str(), stderr);
    }
    std::fflush(stderr);
  }
  /// Ends the redrawn line before other text goes to stderr.
  void break_line() {
    if (drawn_) std::fputs("\n", stderr);
    drawn_ = false;
  }

 private:
  bool quiet_;
  bool terminal_;
  const char* what_;
  bool drawn_ = false;
};

void check_jobs(int jobs) {
  if (jobs < 0) {
    std::cerr << "pitch stats: --jobs " << jobs << ": need 0 (all cores) or more\n";
    throw CLI::RuntimeError(kExitBadInput);
  }
}

void run_stats(const StatsArgs& args) {
  check_jobs(args.jobs);
  if (args.logs.empty()) {
    std::cerr << "pitch stats: no logs given\n";
    throw CLI::RuntimeError(kExitBadInput);
  }
  std::ofstream out_file;
  if (!args.out.empty()) {
    out_file.open(args.out, std::ios::binary | std::ios::trunc);
    if (!out_file) {
      std::cerr << "pitch stats: --out " << args.out << ": cannot open for writing\n";
      throw CLI::RuntimeError(kExitFail);
    }
  }
  std::ostream& rows = args.out.empty() ? std::cout : out_file;
  std::ofstream csv;
  if (!args.csv.empty()) {
    csv.open(args.csv, std::ios::binary | std::ios::trunc);
    if (!csv) {
      std::cerr << "pitch stats: --csv " << args.csv << ": cannot open for writing\n";
      throw CLI::RuntimeError(kExitFail);
    }
    csv << stats_csv_header() << "\n";
  }
  Progress progress(args.quiet, "logs");
  std::vector<MatchMeasures> matches;
  int bad = 0;
  stats_of_logs(args.logs, args.jobs, [&](const LogOutcome& o, int done, int total) {
    if (o.ok) {
      rows << stats_line(o.stats) << "\n" << std::flush;
      if (csv.is_open()) csv << stats_csv_row(o.stats) << "\n";
      try {
        matches.push_back(measures_of(o.stats, Perspective{args.team}));
      } catch (const PerspectiveError& e) {
        ++bad;
        progress.break_line();
        std::cerr << "pitch stats: " << e.what() << " (left out of the summary)\n";
      }
    } else {
      ++bad;
      progress.break_line();
      std::cerr << "pitch stats: " << o.error << " (skipped)\n";
    }
    progress.update(done, total);
  });
  progress.break_line();
  if (csv.is_open()) {
    csv.flush();
    if (!csv) {
      std::cerr << "pitch stats: --csv " << args.csv << ": write failed\n";
      throw CLI::RuntimeError(kExitFail);
    }
  }
  // stdout stays JSON Lines unless the rows went to --out.
  const std::string table =
      format_stats_summary(summarize_columns(columns_of(matches)), static_cast<int>(matches.size()));
  if (args.out.empty()) std::cerr << table;
  else std::cout << table;
  if (bad > 0) {
    std::cerr << fmt::format("pitch stats: {} of {} logs could not be read or used (listed above)\n", bad,
                             args.logs.size());
    throw CLI::RuntimeError(kExitBadInput);
  }
}

void run_compare(const StatsArgs& args) {
  check_jobs(args.jobs);
  if (args.logs.empty()) {
    std::cerr << "pitch stats --compare A... -- B...: set B is empty (put the second set after --)\n";
    throw CLI::RuntimeError(kExitBadInput);
  }
  const Perspective view{args.team};
  int errors = 0;
  auto read_set = [&](const std::vector<std::string>& paths, const char* name) {
    Progress progress(args.quiet, name);
    MatchSet set = read_match_set(paths, args.jobs, view, [&](const LogOutcome&, int done, int total) {
      progress.update(done, total);
    });
    progress.break_line();
    for (const std::string& e : set.errors) std::cerr << "pitch stats: " << e << " (skipped)\n";
    errors += static_cast<int>(set.errors.size());
    return set;
  };
  const MatchSet a = read_set(args.compare, "logs of set A");
  const MatchSet b = read_set(args.logs, "logs of set B");
  if (a.matches.empty() || b.matches.empty()) {
    std::cerr << fmt::format("pitch stats --compare: no matches in set {}\n", a.matches.empty() ? "A" : "B");
    throw CLI::RuntimeError(kExitBadInput);
  }
  std::cout << format_comparison(compare_sets(a.matches, b.matches));
  std::cout.flush();
  if (errors > 0) {
    std::cerr << fmt::format("pitch stats --compare: {} inputs could not be read (listed above)\n", errors);
    throw CLI::RuntimeError(kExitBadInput);
  }
}

}  // namespace

void add_stats_command(CLI::App& app) {
  auto args = std::make_shared<StatsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "stats",
      "Match statistics from rcg logs (v5/v6, plain or gzip; pitch's or rcssserver's): one JSON line per log\n"
      "(the batch row's keys, then passes attempted and completion, kick-offs, goals by half, ball thirds),\n"
      "and a summary table (means with 95 % t intervals): on stderr, or on stdout when the rows go to --out.\n"
      "A damaged log is reported with file:line and skipped; the exit code is then 2.\n"
      "--compare A... -- B...: two sets of logs or batch results files: both means, difference, Welch's t and\n"
      "Mann-Whitney U p-values, and which statistics differ at alpha = 0.01 after a Holm correction.");
  cmd->add_option("logs", args->logs, "rcg logs (set B with --compare)");
  cmd->add_option("--compare", args->compare, "set A: logs or batch results files, ended by --")->expected(1, -1);
  cmd->add_option("--jobs,-j", args->jobs, "worker threads (0: all cores)")->capture_default_str();
  cmd->add_option("--csv", args->csv, "also write the rows as CSV to this file");
  cmd->add_option("--out,-o", args->out, "write the JSON lines to this file (the summary then goes to stdout)");
  cmd->add_option("--team", args->team,
                  "summary and --compare: per-team statistics from this team's view (_team, _opp) instead of by\n"
                  "side (_l, _r); with the same name on both sides, the left one");
  cmd->add_flag("--quiet,-q", args->quiet, "no progress lines");
  cmd->callback([args] {
    if (!args->compare.empty()) run_compare(*args);
    else run_stats(*args);
  });
}

}  // namespace pitch
