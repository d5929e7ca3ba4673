#include "tools/batch/batch_progress.hpp"

#include <cmath>

#include <fmt/format.h>

#include "tools/batch/batch_stats.hpp"

namespace pitch {
namespace {

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  if (s >= 3600) return fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{}:{:02d}", s / 60, s % 60);
}

}  // namespace

BatchProgressDisplay::BatchProgressDisplay(std::FILE* out, bool terminal, int total)
    : out_(out), terminal_(terminal), total_(total),
      start_(std::chrono::steady_clock::now()) {}

void BatchProgressDisplay::count(const MatchRow& row) {
  switch (outcome_for_a(row)) {
    case Outcome::Win: ++wins_; break;
    case Outcome::Draw: ++draws_; break;
    case Outcome::Loss: ++losses_; break;
  }
}

void BatchProgressDisplay::count_resumed(const MatchRow& row) { count(row); }

std::string BatchProgressDisplay::bar_text(int done, int total, int played, double elapsed_s, int w, int d, int l,
                                           int width) {
  const double rate = elapsed_s > 0 && played > 0 ? played / elapsed_s : 0.0;  // matches per second
  const double eta = rate > 0 ? (total - done) / rate : NAN;
  std::string bar;
  if (width > 0) {
    const int filled = total > 0 ? static_cast<int>(static_cast<long>(width) * done / total) : width;
    bar = fmt::format("[{}{}] ", std::string(static_cast<std::size_t>(filled), '#'),
                      std::string(static_cast<std::size_t>(width - filled), '.'));
  }
  return fmt::format("{}{}/{}  {:.2f} matches/s  ETA {}  A W/D/L {}/{}/{}", bar, done, total, rate,
                     clock_text(eta), w, d, l);
}

void BatchProgressDisplay::finished(const MatchRow& row, int done) {
  count(row);
  ++played_;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (terminal_) {
    std::fputs(fmt::format("\r{}\x1b[K", bar_text(done, total_, played_, elapsed, wins_, draws_, losses_, 30)).c_str(),
               out_);
    drawn_ = true;
  } else {
    const int percent = total_ > 0 ? static_cast<int>(100L * done / total_) : 100;
    if (total_ > 200 && percent == last_percent_) return;
    last_percent_ = percent;
    const std::size_t a = row.a_left ? 0 : 1;
    std::fputs(fmt::format("batch: {}  (match {}: {} {} - {} {}{}, A {})\n",
                           bar_text(done, total_, played_, elapsed, wins_, draws_, losses_, 0), row.index,
                           row.teams[0], row.score[0], row.score[1], row.teams[1],
                           row.penalties ? fmt::format(" pen {}-{}", row.penalty_score[0], row.penalty_score[1]) : "",
                           a == 0 ? "left" : "right")
                   .c_str(),
               out_);
  }
  std::fflush(out_);
}

void BatchProgressDisplay::close() {
  if (terminal_ && drawn_) std::fputs("\n", out_);
  std::fflush(out_);
}

}  // namespace pitch
