#include "tools/stats/stats_run.hpp"

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "tools/batch/batch_row.hpp"

namespace pitch {
namespace {

LogOutcome outcome_of(const std::string& path) {
  LogOutcome o;
  o.path = path;
  try {
    o.stats = read_log_stats(path);
    o.ok = true;
  } catch (const sim::RcgError& e) {
    o.error = e.what();
  } catch (const std::exception& e) {
    o.error = fmt::format("{}:0: {}", path, e.what());
  }
  return o;
}

}  // namespace

std::vector<LogOutcome> stats_of_logs(const std::vector<std::string>& paths, int jobs, const LogReady& ready) {
  std::vector<LogOutcome> out(paths.size());
  std::vector<bool> finished(paths.size(), false);
  std::size_t handed = 0;  // outcomes [0, handed) were given to `ready`
  std::mutex lock;
  std::atomic<std::size_t> next{0};
  const int total = static_cast<int>(paths.size());
  auto worker = [&] {
    for (;;) {
      const std::size_t k = next.fetch_add(1);
      if (k >= paths.size()) return;
      LogOutcome o = outcome_of(paths[k]);
      const std::lock_guard<std::mutex> guard(lock);
      out[k] = std::move(o);
      finished[k] = true;
      while (handed < paths.size() && finished[handed]) {
        ++handed;
        if (ready) ready(out[handed - 1], static_cast<int>(handed), total);
      }
    }
  };
  int threads = jobs > 0 ? jobs : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, std::max(1, total));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  return out;
}

bool is_results_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;  // the log reader reports it
  const int c = std::fgetc(f);
  std::fclose(f);
  return c == '{';
}

MatchSet read_match_set(const std::vector<std::string>& paths, int jobs, const Perspective& view,
                        const LogReady& ready) {
  // Logs are computed together (in parallel); results files are read in place.
  std::vector<std::string> logs;
  for (const std::string& p : paths)
    if (!is_results_file(p)) logs.push_back(p);
  const std::vector<LogOutcome> outcomes = stats_of_logs(logs, jobs, ready);
  MatchSet set;
  std::size_t next_log = 0;
  for (const std::string& p : paths) {
    if (!is_results_file(p)) {
      const LogOutcome& o = outcomes[next_log++];
      if (!o.ok) {
        set.errors.push_back(o.error);
        continue;
      }
      try {
        set.matches.push_back(measures_of(o.stats, view));
      } catch (const PerspectiveError& e) {
        set.errors.push_back(e.what());
      }
      continue;
    }
    try {
      const ResultsFile file = read_results(p, /*allow_truncated_tail=*/false);
      std::vector<MatchMeasures> rows;
      for (std::size_t k = 0; k < file.rows.size(); ++k)
        rows.push_back(measures_of(file.rows[k], view, fmt::format("{}:{}", p, file.row_lines[k])));
      set.matches.insert(set.matches.end(), rows.begin(), rows.end());
    } catch (const ResultFileError& e) {
      set.errors.push_back(e.what());
    } catch (const PerspectiveError& e) {
      set.errors.push_back(e.what());
    }
  }
  return set;
}

}  // namespace pitch
