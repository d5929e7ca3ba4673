#include "tools/batch/study.hpp"

#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

namespace pitch {

std::string study_file(const StudyConfig& config, int k) {
  return (std::filesystem::path(config.out_dir) / fmt::format("variant-{}.jsonl", k + 1)).string();
}

std::vector<BatchSummary> run_study(const StudyConfig& config, const BatchProgress& progress) {
  if (config.variants.empty()) throw std::invalid_argument("no variants to study (give --variant at least once)");
  std::error_code ec;
  std::filesystem::create_directories(config.out_dir, ec);
  if (ec || !std::filesystem::is_directory(config.out_dir))
    throw std::runtime_error("--out-dir " + config.out_dir + ": cannot create the directory");
  std::vector<BatchSummary> out;
  for (std::size_t k = 0; k < config.variants.size(); ++k) {
    BatchConfig b;
    b.run.team_a = config.variants[k];
    b.run.team_b = config.against;
    b.run.seed = config.seed;
    b.run.matches = config.matches;
    b.run.overrides = config.overrides;
    b.jobs = config.jobs;
    b.out = study_file(config, static_cast<int>(k));
    b.resume = config.resume && std::filesystem::exists(b.out);
    b.config_dir = config.config_dir;
    const BatchOutcome o = run_batch(b, progress);
    out.push_back(summarize(b.run, o.rows));
  }
  return out;
}

std::string format_study(const std::vector<BatchSummary>& rows) {
  std::string o;
  if (rows.empty()) return o;
  const BatchSummary& first = rows.front();
  o += fmt::format("pitch study: each variant against {}, run seed {}, {} matches each (sides swapped in odd matches)\n",
                   first.run.team_b, first.run.seed, first.run.matches);
  o += fmt::format("  {:<30} {:>4} {:>12} {:>6}  {:<16} {:>11}  {:>9} {:>8} {:>8}\n", "variant", "n", "W / D / L",
                   "win", "95% Wilson", "goals A-B", "mean ms", "p99 ms", "max ms");
  for (const BatchSummary& s : rows) {
    const agents::DecisionHistogram& d = s.means[0].decisions;
    const std::string times = d.count == 0 ? fmt::format("{:>9} {:>8} {:>8}", "-", "-", "-")
                                           : fmt::format("{:>9.3f} {:>8.3f} {:>8.3f}", d.sum_ms / static_cast<double>(d.count),
                                                         d.quantile_ms(0.99), d.max_ms);
    o += fmt::format("  {:<30} {:>4} {:>12} {:>6.3f}  [{:.3f}, {:.3f}]   {:>5.2f}-{:<5.2f}  {}\n", s.run.team_a, s.n,
                     fmt::format("{} / {} / {}", s.wins, s.draws, s.losses), s.win_rate, s.win_ci.lo, s.win_ci.hi,
                     s.means[0].goals, s.means[1].goals, times);
  }
  o += "  (decision CPU: every planned decision of the variant, thread CPU time; p99 to within a quarter octave)\n";
  return o;
}

}  // namespace pitch
