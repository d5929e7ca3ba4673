#include "tools/batch/batch_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace pitch {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The continued fraction of I_x(a, b) (modified Lentz), valid for x < (a + 1) / (a + b + 2).
double beta_continued_fraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kEps = 1e-16;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    // Even step: d_{2m} = m (b − m) x / ((a + 2m − 1)(a + 2m)).
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    // Odd step: d_{2m+1} = −(a + m)(a + b + m) x / ((a + 2m)(a + 2m + 1)).
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) < kEps) break;
  }
  return h;
}

std::string fmt_interval(const Interval& i, int digits) {
  auto one = [&](double v) {
    if (std::isinf(v)) return std::string(v > 0 ? "+inf" : "-inf");
    return fmt::format("{:.{}f}", v, digits);
  };
  return fmt::format("[{}, {}]", one(i.lo), one(i.hi));
}

nlohmann::ordered_json finite_or_null(double v) {
  if (std::isfinite(v)) return v;
  return nullptr;
}

}  // namespace

Interval wilson_interval(double successes, double n, double z) {
  if (!(n > 0.0)) throw std::invalid_argument("wilson_interval: n must be positive");
  const double p = successes / n;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denom;
  const double half = z / denom * std::sqrt(std::max(0.0, p * (1.0 - p) / n + z2 / (4.0 * n * n)));
  // At p = 0 or 1 that bound is exactly 0 or 1 (the formula only rounds near it).
  Interval out{std::clamp(centre - half, 0.0, 1.0), std::clamp(centre + half, 0.0, 1.0)};
  if (successes <= 0.0) out.lo = 0.0;
  if (successes >= n) out.hi = 1.0;
  return out;
}

double regularized_incomplete_beta(double a, double b, double x) {
  if (!(a > 0.0) || !(b > 0.0) || x < 0.0 || x > 1.0)
    throw std::invalid_argument("regularized_incomplete_beta: need a, b > 0 and 0 <= x <= 1");
  if (x == 0.0) return 0.0;
  if (x == 1.0) return 1.0;
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  // The fraction converges fast on this side of the mean; use the symmetry on the other.
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(a, b, x) / a;
  return 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

double student_t_cdf(double t, double df) {
  if (!(df > 0.0)) throw std::invalid_argument("student_t_cdf: df must be positive");
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  // P(|T| > |t|) = I_{df/(df+t²)}(df/2, 1/2).
  const double tail = 0.5 * regularized_incomplete_beta(0.5 * df, 0.5, df / (df + t * t));
  return t >= 0.0 ? 1.0 - tail : tail;
}

double student_t_quantile(double p, double df) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("student_t_quantile: need 0 < p < 1");
  if (!(df > 0.0)) throw std::invalid_argument("student_t_quantile: df must be positive");
  if (p == 0.5) return 0.0;
  if (p < 0.5) return -student_t_quantile(1.0 - p, df);
  // Bracket, then bisect: the CDF is monotone, so this converges to the last bit.
  double lo = 0.0, hi = 1.0;
  while (student_t_cdf(hi, df) < p) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e300) return kInf;
  }
  for (int i = 0; i < 300; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (student_t_cdf(mid, df) < p) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

double elo_from_score(double p) {
  if (p <= 0.0) return -kInf;
  if (p >= 1.0) return kInf;
  return 400.0 * std::log10(p / (1.0 - p));
}

MeanInterval mean_t_interval(const std::vector<double>& values) {
  MeanInterval m;
  const std::size_t n = values.size();
  if (n == 0) return m;
  double sum = 0.0;
  for (double v : values) sum += v;
  m.mean = sum / static_cast<double>(n);
  if (n < 2) {
    m.ci = {m.mean, m.mean};
    return m;
  }
  double ss = 0.0;
  for (double v : values) ss += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(ss / static_cast<double>(n - 1));
  const double t = student_t_quantile(0.975, static_cast<double>(n - 1));
  const double half = t * m.sd / std::sqrt(static_cast<double>(n));
  m.has_interval = true;
  m.ci = {m.mean - half, m.mean + half};
  return m;
}

Outcome outcome_for_a(const MatchRow& row) {
  const std::size_t a = row.a_left ? 0 : 1, b = 1 - a;
  if (row.score[a] != row.score[b]) return row.score[a] > row.score[b] ? Outcome::Win : Outcome::Loss;
  if (row.penalties && row.penalty_score[a] != row.penalty_score[b])
    return row.penalty_score[a] > row.penalty_score[b] ? Outcome::Win : Outcome::Loss;
  return Outcome::Draw;
}

BatchSummary summarize(const RunInfo& run, const std::vector<MatchRow>& rows_in) {
  BatchSummary s;
  s.run = run;
  // Index order, so that sums (and so the printed means) do not depend on completion order.
  std::vector<const MatchRow*> rows;
  for (const MatchRow& r : rows_in) rows.push_back(&r);
  std::sort(rows.begin(), rows.end(), [](const MatchRow* x, const MatchRow* y) { return x->index < y->index; });
  s.n = static_cast<int>(rows.size());

  std::vector<double> diffs;
  for (const MatchRow* r : rows) {
    const Outcome o = outcome_for_a(*r);
    if (o == Outcome::Win) ++s.wins;
    else if (o == Outcome::Loss) ++s.losses;
    else ++s.draws;
    if (o != Outcome::Draw) {
      const bool left_won = (o == Outcome::Win) == r->a_left;
      if (left_won) ++s.left_wins;
      else ++s.right_wins;
    }
    const std::size_t a = r->a_left ? 0 : 1;
    const int diff = r->score[a] - r->score[1 - a];
    diffs.push_back(diff);
    ++s.goal_diff_histogram[diff];
    ++s.total_goals_histogram[r->score[0] + r->score[1]];
    for (std::size_t team = 0; team < 2; ++team) {
      const std::size_t side = team == 0 ? a : 1 - a;
      const TeamStats& t = r->stats.team[side];
      TeamMeans& m = s.means[team];
      m.goals += r->score[side];
      m.shots += t.shots;
      m.possession += r->stats.possession_share(static_cast<int>(side));
      m.passes += t.passes;
      m.offsides += t.offsides;
      m.fouls += t.fouls;
      m.yellow_cards += t.yellow_cards;
      m.red_cards += t.red_cards;
      m.corner_kicks += t.corner_kicks;
      m.free_kicks += t.free_kicks;
      m.pass_attempts += r->pass_attempts[side];
      m.back_pass_catches += r->checks.back_pass_catches[side];
      m.catch_faults += r->checks.catch_faults[side];
      m.free_kick_faults += r->checks.free_kick_faults[side];
      m.lowest_stamina += r->checks.lowest_stamina[side];
      m.decisions.merge(r->decisions[side]);
    }
    s.stuck_spells += r->checks.stuck_spells;
    s.set_play_timeouts += r->checks.set_play_timeouts;
    s.mean_cycles += r->cycles;
    s.wall_s += r->wall_s;
    s.cpu_s += r->cpu_s;
  }
  if (s.n == 0) return s;
  const double n = s.n;
  for (TeamMeans& m : s.means) {
    m.pass_completion = m.pass_attempts > 0 ? m.passes / m.pass_attempts : 0.0;
    for (double* f : {&m.goals, &m.shots, &m.possession, &m.passes, &m.offsides, &m.fouls, &m.yellow_cards,
                      &m.red_cards, &m.corner_kicks, &m.free_kicks, &m.pass_attempts, &m.back_pass_catches,
                      &m.catch_faults, &m.free_kick_faults, &m.lowest_stamina})
      *f /= n;
  }
  s.mean_cycles /= n;
  s.win_rate = s.wins / n;
  s.win_ci = wilson_interval(s.wins, n);
  const double points = s.wins + 0.5 * s.draws;
  s.points_rate = points / n;
  s.points_ci = wilson_interval(points, n);
  s.elo = elo_from_score(s.points_rate);
  s.elo_ci = {elo_from_score(s.points_ci.lo), elo_from_score(s.points_ci.hi)};
  s.goal_diff = mean_t_interval(diffs);
  const int decided = s.left_wins + s.right_wins;
  if (decided > 0) {
    s.left_win_share = static_cast<double>(s.left_wins) / decided;
    s.left_win_share_ci = wilson_interval(s.left_wins, decided);
  } else {
    s.left_win_share_ci = {0.0, 1.0};
  }
  return s;
}

std::string format_summary(const BatchSummary& s) {
  std::string o;
  o += fmt::format("pitch batch: team A {} vs team B {}, seed {}, {} of {} matches{}\n", s.run.team_a, s.run.team_b,
                   s.run.seed, s.n, s.run.matches,
                   s.run.overrides.empty() ? std::string() : "  (" + fmt::format("{}", fmt::join(s.run.overrides, " ")) + ")");
  if (s.n == 0) return o + "no matches\n";
  o += fmt::format("  team A wins / draws / losses   {} / {} / {}\n", s.wins, s.draws, s.losses);
  o += fmt::format("  win rate of A                  {:.3f}  95% Wilson {}\n", s.win_rate, fmt_interval(s.win_ci, 3));
  o += fmt::format("  points rate of A (W + D/2)/N   {:.3f}  95% Wilson {}\n", s.points_rate,
                   fmt_interval(s.points_ci, 3));
  o += fmt::format("  Elo difference A - B           {}  95% {}\n",
                   std::isfinite(s.elo) ? fmt::format("{:+.0f}", s.elo) : std::string(s.elo > 0 ? "+inf" : "-inf"),
                   fmt_interval(s.elo_ci, 0));
  o += fmt::format("  goal difference A - B, mean    {:+.3f}  95% t {}\n", s.goal_diff.mean,
                   s.goal_diff.has_interval ? fmt_interval(s.goal_diff.ci, 3) : std::string("(needs 2 matches)"));
  o += fmt::format("  side bias: left won {} / right won {} of decided; left share {:.3f}  95% Wilson {}\n",
                   s.left_wins, s.right_wins, s.left_win_share, fmt_interval(s.left_win_share_ci, 3));
  o += "  per match            team A    team B\n";
  auto row = [&](const char* name, double TeamMeans::*f, int digits) {
    o += fmt::format("    {:<17}{:>9.{}f} {:>9.{}f}\n", name, s.means[0].*f, digits, s.means[1].*f, digits);
  };
  row("goals", &TeamMeans::goals, 2);
  row("shots", &TeamMeans::shots, 2);
  row("possession", &TeamMeans::possession, 3);
  row("passes completed", &TeamMeans::passes, 1);
  row("passes attempted", &TeamMeans::pass_attempts, 1);
  row("pass completion", &TeamMeans::pass_completion, 3);
  row("offsides", &TeamMeans::offsides, 2);
  row("fouls", &TeamMeans::fouls, 2);
  row("yellow cards", &TeamMeans::yellow_cards, 2);
  row("red cards", &TeamMeans::red_cards, 2);
  row("corner kicks", &TeamMeans::corner_kicks, 2);
  row("free kicks", &TeamMeans::free_kicks, 2);
  row("back-pass catches", &TeamMeans::back_pass_catches, 2);
  row("catch faults", &TeamMeans::catch_faults, 2);
  row("free-kick faults", &TeamMeans::free_kick_faults, 2);
  row("lowest stamina", &TeamMeans::lowest_stamina, 0);
  o += fmt::format("  stuck play (ball still > {} cycles in play_on): {}; set plays nobody took (drop ball): {}\n",
                   kStuckCycles, s.stuck_spells, s.set_play_timeouts);
  o += fmt::format("  cycles per match {:.1f}; measured: wall {:.1f} s, CPU {:.1f} s summed over matches\n",
                   s.mean_cycles, s.wall_s, s.cpu_s);
  for (std::size_t t = 0; t < 2; ++t) {
    const agents::DecisionHistogram& d = s.means[t].decisions;
    if (d.count == 0) continue;
    o += fmt::format("  decision CPU of team {} ({} decisions): mean {:.3f} ms, p99 {:.3f} ms (bin edge), max {:.3f} ms\n",
                     t == 0 ? "A" : "B", d.count, d.sum_ms / static_cast<double>(d.count), d.quantile_ms(0.99), d.max_ms);
  }
  return o;
}

std::string summary_json(const BatchSummary& s) {
  using ojson = nlohmann::ordered_json;
  auto interval = [](const Interval& i) { return ojson::array({finite_or_null(i.lo), finite_or_null(i.hi)}); };
  ojson j;
  j["team_a"] = s.run.team_a;
  j["team_b"] = s.run.team_b;
  j["seed"] = s.run.seed;
  j["matches"] = s.run.matches;
  j["overrides"] = s.run.overrides;
  j["n"] = s.n;
  j["wins"] = s.wins;
  j["draws"] = s.draws;
  j["losses"] = s.losses;
  j["win_rate"] = s.win_rate;
  j["win_rate_ci95"] = interval(s.win_ci);
  j["points_rate"] = s.points_rate;
  j["points_rate_ci95"] = interval(s.points_ci);
  j["elo"] = finite_or_null(s.elo);
  j["elo_ci95"] = interval(s.elo_ci);
  j["goal_diff_mean"] = s.goal_diff.mean;
  j["goal_diff_sd"] = s.goal_diff.sd;
  j["goal_diff_ci95"] = s.goal_diff.has_interval ? interval(s.goal_diff.ci) : ojson(nullptr);
  j["stuck_spells"] = s.stuck_spells;
  j["set_play_timeouts"] = s.set_play_timeouts;
  j["left_wins"] = s.left_wins;
  j["right_wins"] = s.right_wins;
  j["left_win_share"] = s.left_win_share;
  j["left_win_share_ci95"] = interval(s.left_win_share_ci);
  for (std::size_t t = 0; t < 2; ++t) {
    const TeamMeans& m = s.means[t];
    j[t == 0 ? "per_match_a" : "per_match_b"] = {
        {"goals", m.goals},           {"shots", m.shots},
        {"possession", m.possession}, {"passes", m.passes},
        {"offsides", m.offsides},     {"fouls", m.fouls},
        {"yellow_cards", m.yellow_cards}, {"red_cards", m.red_cards},
        {"corner_kicks", m.corner_kicks}, {"free_kicks", m.free_kicks},
        {"pass_attempts", m.pass_attempts}, {"pass_completion", m.pass_completion},
        {"back_pass_catches", m.back_pass_catches}, {"catch_faults", m.catch_faults},
        {"free_kick_faults", m.free_kick_faults}, {"lowest_stamina", m.lowest_stamina}};
    if (m.decisions.count > 0)
      j[t == 0 ? "decisions_a" : "decisions_b"] = {
          {"n", m.decisions.count},
          {"mean_ms", m.decisions.sum_ms / static_cast<double>(m.decisions.count)},
          {"p99_ms", m.decisions.quantile_ms(0.99)},
          {"max_ms", m.decisions.max_ms}};
  }
  ojson hist = ojson::object();
  for (const auto& [d, c] : s.goal_diff_histogram) hist[std::to_string(d)] = c;
  j["goal_diff_histogram"] = hist;
  ojson goals = ojson::object();
  for (const auto& [g, c] : s.total_goals_histogram) goals[std::to_string(g)] = c;
  j["total_goals_histogram"] = goals;
  j["mean_cycles"] = s.mean_cycles;
  j["wall_s"] = s.wall_s;
  j["cpu_s"] = s.cpu_s;
  return j.dump();
}

}  // namespace pitch
