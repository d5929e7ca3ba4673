#include "tools/batch/batch.hpp"

#include <fcntl.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>
#include <unordered_set>

#include <fmt/format.h>

#include "agents/registry.hpp"
#include "sim/output_file.hpp"
#include "tools/match/match_stats.hpp"

namespace pitch {
namespace {

namespace fs = std::filesystem;

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double wall_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

MatchConfig match_config_for(const BatchConfig& config, int index) {
  MatchConfig m;
  const bool a_left = index % 2 == 0;
  m.left_team = a_left ? config.run.team_a : config.run.team_b;
  m.right_team = a_left ? config.run.team_b : config.run.team_a;
  m.seed = match_seed(config.run.seed, index);
  m.config_dir = config.config_dir;
  m.overrides = config.run.overrides;
  m.write_log = !config.logs_dir.empty();
  if (m.write_log) m.log_path = (fs::path(config.logs_dir) / fmt::format("match-{:05d}.rcg", index)).string();
  return m;
}

MatchRow play_one(const BatchConfig& config, const sim::ServerParams& sp, int index) {
  const MatchConfig m = match_config_for(config, index);
  MatchStatsCollector collector(sp);
  PlayChecksCollector checks;
  const double cpu0 = thread_cpu_seconds();
  const double wall0 = wall_seconds();
  const MatchResult result = run_match(m, [&collector, &checks](const sim::Simulator& s) {
    collector(s);
    checks(s);
  });
  MatchRow row;
  row.wall_s = wall_seconds() - wall0;
  row.cpu_s = thread_cpu_seconds() - cpu0;
  row.index = index;
  row.seed = m.seed;
  row.teams = {m.left_team, m.right_team};
  row.a_left = index % 2 == 0;
  row.score = result.score;
  row.penalty_score = result.pen_score;
  row.penalties = result.penalties;
  row.stats = collector.stats();
  row.pass_attempts = collector.pass_attempts();
  row.checks = checks.checks();
  row.cycles = result.cycles;
  row.decisions = result.decision_histograms;
  row.log = m.write_log ? m.log_path : std::string();
  return row;
}

// Checks what cannot go wrong later: the team names and the parameters.
sim::Params check_inputs(const BatchConfig& config) {
  if (config.run.matches < 1) throw MatchInputError(fmt::format("--matches {}: need at least 1", config.run.matches));
  try {
    agents::make_team(config.run.team_a);
    agents::make_team(config.run.team_b);
  } catch (const agents::UnknownTeam& e) {
    throw MatchInputError(e.what());
  }
  return match_params(match_config_for(config, 0));
}

// The whole line in one write(): a reader, or a kill, never sees a part of two rows.
void write_line(int fd, const std::string& path, const std::string& line, bool do_fsync) {
  const std::string data = line + "\n";
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(path + ": write failed: " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
  if (do_fsync && ::fsync(fd) != 0) throw std::runtime_error(path + ": fsync failed: " + std::strerror(errno));
}

class OutFile {
 public:
  explicit OutFile(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
  }
  ~OutFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  OutFile(const OutFile&) = delete;
  OutFile& operator=(const OutFile&) = delete;
  void write(const std::string& line, bool do_fsync) { write_line(fd_, path_, line, do_fsync); }

 private:
  std::string path_;
  int fd_ = -1;
};

// --resume continues only the same run: teams, seed, matches, parameters and shard.
void check_same_run(const BatchConfig& config, const ResultsFile& file) {
  const std::string diff = run_difference(file.run, config.run);
  if (!diff.empty())
    throw ResultFileError(fmt::format("{}:1: key '{}': the file holds another run (its header: {}); "
                                      "--resume needs the same teams, seed, matches and parameters",
                                      config.out, diff, header_line(file.run)));
  if (!(file.run.shard == config.run.shard))
    throw ResultFileError(fmt::format("{}:1: key 'shard': the file holds shard {}, not {}", config.out,
                                      file.run.shard.text(), config.run.shard.text()));
}

}  // namespace

std::uint64_t match_seed(std::uint64_t run_seed, int index) {
  std::uint64_t z = run_seed + (static_cast<std::uint64_t>(index) + 1u) * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

int shard_size(int matches, const Shard& shard) {
  if (matches < shard.number) return 0;
  return static_cast<int>((static_cast<long long>(matches) - shard.number) / shard.count + 1);
}

std::vector<int> shard_indices(int matches, const Shard& shard) {
  std::vector<int> out;
  for (int i = shard.number - 1; i < matches; i += shard.count) out.push_back(i);
  return out;
}

MatchRow play_batch_match(const BatchConfig& config, int index) {
  const sim::Params params = check_inputs(config);
  return play_one(config, params.server, index);
}

BatchOutcome run_batch(const BatchConfig& config, const BatchProgress& progress, const std::atomic<bool>* stop,
                       const std::function<void(const BatchOutcome&)>& on_resume) {
  const sim::Params params = check_inputs(config);
  if (!config.logs_dir.empty()) {
    std::error_code ec;
    fs::create_directories(config.logs_dir, ec);
    if (ec) throw MatchInputError("--logs " + config.logs_dir + ": cannot create the directory: " + ec.message());
  }

  BatchOutcome outcome;
  // --- the results file: a fresh one, or the run to continue ----------------------------
  std::error_code ec;
  const bool exists = fs::exists(config.out, ec);
  const auto size = exists ? fs::file_size(config.out, ec) : 0;
  bool need_header = true;
  if (exists && size > 0) {
    if (!config.resume)
      throw ResultFileError(config.out + ": already exists; pass --resume to continue that run, or another --out");
    const ResultsFile file = read_results(config.out, /*allow_truncated_tail=*/true);
    if (!file.has_header) {
      // Cut off while writing its header: start the run afresh.
      fs::resize_file(config.out, 0, ec);
      if (ec) throw std::runtime_error(config.out + ": cannot drop the incomplete header: " + ec.message());
      outcome.dropped_truncated = true;
    } else {
      check_same_run(config, file);
      if (file.truncated_tail) {
        fs::resize_file(config.out, file.complete_bytes, ec);
        if (ec) throw std::runtime_error(config.out + ": cannot drop the incomplete last line: " + ec.message());
        outcome.dropped_truncated = true;
      }
      outcome.rows = file.rows;
      outcome.resumed = static_cast<int>(file.rows.size());
      need_header = false;
    }
  }
  OutFile out(config.out);
  if (need_header) out.write(header_line(config.run), config.fsync);

  // Nothing is sized by --matches: the indices to play are counted off one by one, and only
  // the resumed ones are remembered, so a run of 2^31 - 1 matches starts at once.
  std::unordered_set<int> finished;
  for (const MatchRow& r : outcome.rows) finished.insert(r.index);
  const int total = shard_size(config.run.matches, config.run.shard);
  int resumed_in_shard = 0;
  for (int i : finished)
    if (i < config.run.matches && config.run.shard.contains(i)) ++resumed_in_shard;
  outcome.planned = total - resumed_in_shard;
  if (on_resume) on_resume(outcome);

  // --- the workers ----------------------------------------------------------------------
  int jobs = config.jobs > 0 ? config.jobs : static_cast<int>(std::thread::hardware_concurrency());
  if (jobs < 1) jobs = 1;
  jobs = std::min<int>(jobs, std::max<int>(1, outcome.planned));
  std::mutex lock;  // the file, the rows, the progress callback, the first error, the next index
  long long next = 0;  // the k-th index of the shard (number - 1 + k * count) is handed out next
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  auto stopping = [&] { return failed.load() || (stop != nullptr && stop->load()); };
  // The next index of the shard not finished before, or -1 when none is left.
  auto take = [&]() -> int {
    const std::lock_guard<std::mutex> guard(lock);
    while (next < total) {
      const long long index = config.run.shard.number - 1 + next * config.run.shard.count;
      ++next;
      if (finished.count(static_cast<int>(index)) == 0) return static_cast<int>(index);
    }
    return -1;
  };
  auto worker = [&] {
    while (!stopping()) {
      const int index = take();
      if (index < 0) return;
      try {
        MatchRow row = play_one(config, params.server, index);
        const std::lock_guard<std::mutex> guard(lock);
        out.write(row_line(row), config.fsync);
        outcome.rows.push_back(std::move(row));
        ++outcome.played;
        if (progress) progress(outcome.rows.back(), static_cast<int>(outcome.rows.size()), total);
      } catch (...) {
        const std::lock_guard<std::mutex> guard(lock);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < jobs; ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  outcome.stopped = outcome.played < outcome.planned;
  if (!config.csv.empty()) write_csv(config.csv, outcome.rows);
  return outcome;
}

void write_csv(const std::string& path, const std::vector<MatchRow>& rows) {
  std::string text = csv_header() + "\n";
  for (const MatchRow& r : rows) text += csv_row(r) + "\n";
  sim::write_file_replacing(path, text);
}

}  // namespace pitch
