#include "tools/stats/measure_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>

#include <fmt/format.h>

namespace pitch {
namespace {

SummaryLine summary_of(const Column& c) {
  SummaryLine s;
  s.name = c.name;
  s.n = static_cast<int>(c.values.size());
  s.mean = mean_t_interval(c.values);
  return s;
}

std::string interval_text(const SummaryLine& s) {
  if (s.n == 0) return "-";
  if (!s.mean.has_interval) return fmt::format("{:.4g}", s.mean.mean);
  return fmt::format("{:.4g} [{:.4g}, {:.4g}]", s.mean.mean, s.mean.ci.lo, s.mean.ci.hi);
}

std::string p_text(double p) { return p < 1e-4 ? fmt::format("{:.1e}", p) : fmt::format("{:.4f}", p); }

std::string join(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// Every value of both samples the same: nothing to test.
bool is_one_value(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) return false;
  const double v = a.front();
  for (double x : a)
    if (x != v) return false;
  for (double x : b)
    if (x != v) return false;
  return true;
}

}  // namespace

std::vector<Column> columns_of(const std::vector<MatchMeasures>& matches) {
  std::vector<Column> columns;
  std::map<std::string, std::size_t> index;
  for (const MatchMeasures& m : matches) {
    for (const auto& [name, value] : m.values) {
      auto it = index.find(name);
      if (it == index.end()) {
        it = index.emplace(name, columns.size()).first;
        columns.push_back({name, {}});
      }
      if (!std::isnan(value)) columns[it->second].values.push_back(value);
    }
  }
  return columns;
}

std::vector<SummaryLine> summarize_columns(const std::vector<Column>& columns) {
  std::vector<SummaryLine> out;
  for (const Column& c : columns) out.push_back(summary_of(c));
  return out;
}

std::string format_stats_summary(const std::vector<SummaryLine>& lines, int matches) {
  std::string out = fmt::format("pitch stats: {} matches; means with 95 % t intervals\n", matches);
  out += fmt::format("  {:<20} {:>5}  {}\n", "statistic", "n", "mean [95% t]");
  for (const SummaryLine& s : lines) out += fmt::format("  {:<20} {:>5}  {}\n", s.name, s.n, interval_text(s));
  return out;
}

std::vector<std::string> Comparison::differ_welch() const {
  std::vector<std::string> out;
  for (const ComparisonLine& l : lines)
    if (l.tested && l.welch_holm <= alpha) out.push_back(l.name);
  return out;
}

std::vector<std::string> Comparison::differ_mann_whitney() const {
  std::vector<std::string> out;
  for (const ComparisonLine& l : lines)
    if (l.tested && l.mann_whitney_holm <= alpha) out.push_back(l.name);
  return out;
}

Comparison compare_sets(const std::vector<MatchMeasures>& a, const std::vector<MatchMeasures>& b, double alpha) {
  Comparison c;
  c.alpha = alpha;
  c.matches_a = static_cast<int>(a.size());
  c.matches_b = static_cast<int>(b.size());
  const std::vector<Column> ca = columns_of(a), cb = columns_of(b);
  std::map<std::string, const Column*> in_b;
  for (const Column& col : cb) in_b[col.name] = &col;
  std::map<std::string, bool> seen;
  std::vector<double> welch_p, mw_p;
  std::vector<std::size_t> tested;
  for (const Column& col : ca) {
    seen[col.name] = true;
    const auto it = in_b.find(col.name);
    if (it == in_b.end()) {
      c.only_one.push_back(col.name);
      continue;
    }
    ComparisonLine l;
    l.name = col.name;
    l.a = summary_of(col);
    l.b = summary_of(*it->second);
    l.difference = l.b.mean.mean - l.a.mean.mean;
    l.welch = welch_t_test(col.values, it->second->values);
    l.mann_whitney = mann_whitney_u(col.values, it->second->values);
    l.constant = is_one_value(col.values, it->second->values);
    l.tested = l.welch.defined && l.mann_whitney.defined && !l.constant;
    if (l.tested) {
      tested.push_back(c.lines.size());
      welch_p.push_back(l.welch.p);
      mw_p.push_back(l.mann_whitney.p);
    }
    c.lines.push_back(l);
  }
  for (const Column& col : cb)
    if (!seen.count(col.name)) c.only_one.push_back(col.name);
  const std::vector<double> wh = holm_adjust(welch_p), mh = holm_adjust(mw_p);
  for (std::size_t k = 0; k < tested.size(); ++k) {
    c.lines[tested[k]].welch_holm = wh[k];
    c.lines[tested[k]].mann_whitney_holm = mh[k];
  }
  return c;
}

std::string format_comparison(const Comparison& c) {
  std::string out = fmt::format("pitch stats --compare: A {} matches, B {} matches; means with 95 % t intervals; "
                                "p two-sided; * : differs at α = {} after Holm over {} statistics\n",
                                c.matches_a, c.matches_b, c.alpha,
                                std::count_if(c.lines.begin(), c.lines.end(), [](const auto& l) { return l.tested; }));
  out += fmt::format("  {:<20} {:<30} {:<30} {:>10}  {:>10} {:>10}\n", "statistic", "A mean [95% t]", "B mean [95% t]",
                     "B - A", "Welch p", "M-W U p");
  for (const ComparisonLine& l : c.lines) {
    const std::string welch =
        l.tested ? p_text(l.welch.p) + (l.welch_holm <= c.alpha ? "*" : " ") : std::string("-");
    const std::string mw = l.tested ? p_text(l.mann_whitney.p) + (l.mann_whitney_holm <= c.alpha ? "*" : " ")
                                    : std::string("-");
    out += fmt::format("  {:<20} {:<30} {:<30} {:>10.4g}  {:>10} {:>10}\n", l.name, interval_text(l.a),
                       interval_text(l.b), l.difference, welch, mw);
  }
  std::vector<std::string> constant;
  for (const ComparisonLine& l : c.lines)
    if (l.constant) constant.push_back(fmt::format("{} ({:g})", l.name, l.a.mean.mean));
  if (!constant.empty()) out += "  one value in every match of both sets (not tested): " + join(constant) + "\n";
  if (!c.only_one.empty()) out += "  not in both sets (not compared): " + join(c.only_one) + "\n";
  out += fmt::format("  differ at α = {} after Holm: Welch: {}; Mann–Whitney: {}\n", c.alpha, join(c.differ_welch()),
                     join(c.differ_mann_whitney()));
  return out;
}

}  // namespace pitch
