// `pitch report`: the summary of batch results files drawn as a PNG.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "render/image.hpp"
#include "tools/batch/batch_report.hpp"
#include "tools/batch/batch_row.hpp"
#include "tools/batch/batch_stats.hpp"
#include "tools/cli/commands.hpp"

namespace pitch {
namespace {

struct ReportArgs {
  std::vector<std::string> files;
  std::string png = "report.png";
  ReportOptions options;
};

void run_report_command(const ReportArgs& args) {
  try {
    const MergedResults merged = merge_results(args.files);
    for (const std::string& w : merged.warnings) std::cerr << "pitch report: " << w << "\n";
    const BatchSummary summary = summarize(merged.run, merged.rows);
    render::write_png(args.png, draw_report(summary, args.options));
    std::cout << "pitch report: " << args.png << " (" << summary.n << " matches)\n";
  } catch (const ResultFileError& e) {
    std::cerr << "pitch report: " << e.what() << "\n";
    throw CLI::RuntimeError(kExitBadInput);
  } catch (const std::exception& e) {
    std::cerr << "pitch report: failed: " << e.what() << "\n";
    throw CLI::RuntimeError(kExitFail);
  }
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Draw the summary of batch results files (one run, or its shards) as a PNG: goal-difference\n"
                "histogram, win rate / points rate / left-side share with 95 % Wilson intervals, goals per match.");
  cmd->add_option("files", args->files, "results files (JSON Lines from pitch batch)")->required();
  cmd->add_option("--png", args->png, "the picture to write")->capture_default_str();
  cmd->add_option("--width", args->options.width, "picture width in pixels")
      ->capture_default_str()
      ->check(CLI::Range(400, 8000));
  cmd->add_option("--height", args->options.height, "picture height in pixels")
      ->capture_default_str()
      ->check(CLI::Range(300, 8000));
  cmd->callback([args] { run_report_command(*args); });
}

}  // namespace pitch
