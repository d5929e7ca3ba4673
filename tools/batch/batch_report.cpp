#include "tools/batch/batch_report.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include <fmt/format.h>

#include "render/canvas.hpp"

namespace pitch {
namespace {

using render::Align;
using render::Canvas;
using render::Color;
using render::Point;

constexpr Color kBackground{250, 250, 247, 255};
constexpr Color kInk{30, 30, 30, 255};
constexpr Color kGrid{205, 205, 200, 255};
constexpr Color kBar{52, 101, 164, 255};
constexpr Color kZeroBar{120, 120, 120, 255};
constexpr Color kInterval{200, 30, 30, 255};

// A histogram of integer keys in [x0, x1] × [y0, y1] (pixels, y down), one bar per key from
// the smallest to the largest (and `always` included), count labels above the bars.
void histogram(Canvas& c, const std::map<int, int>& counts, int always, double x0, double y0, double x1, double y1,
               const std::string& axis_label, int highlight_key) {
  int lo = always, hi = always, top = 1;
  for (const auto& [k, n] : counts) {
    lo = std::min(lo, k);
    hi = std::max(hi, k);
    top = std::max(top, n);
  }
  // The count axis runs to 4 whole steps, so that every grid line sits on a whole count.
  const int step = (top + 3) / 4;
  top = 4 * step;
  const int bins = hi - lo + 1;
  const double slot = (x1 - x0) / bins;
  const double gap = std::min(6.0, slot * 0.15);
  c.line({x0, y1}, {x1, y1}, 1.5, kInk);
  for (int q = 1; q <= 4; ++q) {
    const double y = y1 - (y1 - y0) * q / 4.0;
    c.line({x0, y}, {x1, y}, 1.0, kGrid);
    c.text({x0 - 6, y + 5}, std::to_string(step * q), 13, kInk, Align::Right);
  }
  const int label_every = std::max(1, static_cast<int>(std::ceil(bins / 25.0)));
  for (int k = lo; k <= hi; ++k) {
    const double bx0 = x0 + (k - lo) * slot + gap * 0.5;
    const double bx1 = bx0 + slot - gap;
    const auto it = counts.find(k);
    const int n = it == counts.end() ? 0 : it->second;
    if (n > 0) {
      const double h = (y1 - y0) * n / top;
      c.rect({bx0, y1 - h}, {bx1, y1}, k == highlight_key ? kZeroBar : kBar);
      if (slot >= 18) c.text({(bx0 + bx1) / 2, y1 - h - 5}, std::to_string(n), 13, kInk, Align::Center);
    }
    if ((k - lo) % label_every == 0) c.text({(bx0 + bx1) / 2, y1 + 18}, std::to_string(k), 14, kInk, Align::Center);
  }
  c.text({(x0 + x1) / 2, y1 + 40}, axis_label, 15, kInk, Align::Center);
}

std::string rate_text(double v, const Interval& i) { return fmt::format("{:.3f}  [{:.3f}, {:.3f}]", v, i.lo, i.hi); }

}  // namespace

ReportLayout report_layout(const ReportOptions& o) {
  const double w = o.width, h = o.height;
  ReportLayout l{};
  l.margin = 60;
  l.title_h = 70;
  const double top = l.margin + l.title_h;
  const double mid = top + (h - top) * 0.5;
  l.hist_x0 = l.margin;
  l.hist_x1 = w * 0.5 - l.margin * 0.5;
  l.hist_y0 = top + 30;
  l.hist_y1 = mid - 60;
  l.rate_x0 = w * 0.5 + l.margin * 1.5 + 90;
  l.rate_x1 = w - l.margin;
  l.rate_y0 = top + 30;
  l.rate_y1 = mid - 60;
  l.goals_x0 = l.margin;
  l.goals_x1 = w - l.margin;
  l.goals_y0 = mid + 30;
  l.goals_y1 = h - l.margin - 30;
  return l;
}

double rate_x(const ReportLayout& l, double rate) { return l.rate_x0 + (l.rate_x1 - l.rate_x0) * rate; }

render::Image draw_report(const BatchSummary& s, const ReportOptions& o) {
  render::CanvasOptions co;
  co.width = o.width;
  co.height = o.height;
  Canvas c(co);
  c.set_pixel_view();
  c.clear(kBackground);
  const ReportLayout l = report_layout(o);

  // Title.
  c.text({l.margin, l.margin}, fmt::format("{} (A) vs {} (B): {} of {} matches, seed {}", s.run.team_a, s.run.team_b,
                                            s.n, s.run.matches, s.run.seed),
         24, kInk);
  c.text({l.margin, l.margin + 30},
         fmt::format("A: {} won, {} drawn, {} lost   goal difference {:+.2f}{}   Elo {}", s.wins, s.draws, s.losses,
                     s.goal_diff.mean,
                     s.goal_diff.has_interval
                         ? fmt::format(" [{:+.2f}, {:+.2f}]", s.goal_diff.ci.lo, s.goal_diff.ci.hi)
                         : std::string(),
                     std::isfinite(s.elo) ? fmt::format("{:+.0f}", s.elo) : std::string(s.elo > 0 ? "+inf" : "-inf")),
         17, kInk);

  // Goal difference of A.
  c.text({l.hist_x0, l.hist_y0 - 24}, "Goal difference A - B per match", 17, kInk);
  histogram(c, s.goal_diff_histogram, 0, l.hist_x0, l.hist_y0, l.hist_x1, l.hist_y1, "goals of A - goals of B", 0);

  // Rates with their 95 % Wilson intervals.
  c.text({l.rate_x0 - 90, l.rate_y0 - 24}, "Rates with 95% Wilson intervals", 17, kInk);
  struct Row {
    const char* name;
    double value;
    Interval ci;
  };
  const Row rows[] = {{"win rate A", s.win_rate, s.win_ci},
                      {"points A", s.points_rate, s.points_ci},
                      {"left wins", s.left_win_share, s.left_win_share_ci}};
  const double row_h = (l.rate_y1 - l.rate_y0) / 3.0;
  for (double q = 0.0; q <= 1.0001; q += 0.25) {
    const double x = rate_x(l, q);
    c.line({x, l.rate_y0 + 10}, {x, l.rate_y1}, q == 0.5 ? 1.5 : 1.0, kGrid);
    c.text({x, l.rate_y1 + 18}, fmt::format("{:.2f}", q), 13, kInk, Align::Center);
  }
  for (int r = 0; r < 3; ++r) {
    const Row& row = rows[r];
    const double y = l.rate_y0 + row_h * (r + 0.55);
    c.text({l.rate_x0 - 90, y + 5}, row.name, 15, kInk);
    c.line({rate_x(l, row.ci.lo), y}, {rate_x(l, row.ci.hi), y}, 5.0, kInterval);
    c.line({rate_x(l, row.ci.lo), y - 9}, {rate_x(l, row.ci.lo), y + 9}, 2.0, kInterval);
    c.line({rate_x(l, row.ci.hi), y - 9}, {rate_x(l, row.ci.hi), y + 9}, 2.0, kInterval);
    c.rect({rate_x(l, row.value) - 5, y - 5}, {rate_x(l, row.value) + 5, y + 5}, kInk);
    c.text({rate_x(l, 0.0), y - 14}, rate_text(row.value, row.ci), 13, kInk);
  }

  // Goals per match (both teams).
  c.text({l.goals_x0, l.goals_y0 - 24},
         fmt::format("Goals per match (both teams): A {:.2f}, B {:.2f} on average", s.means[0].goals, s.means[1].goals),
         17, kInk);
  histogram(c, s.total_goals_histogram, 0, l.goals_x0, l.goals_y0, l.goals_x1, l.goals_y1, "goals in the match",
            -1000000);
  return c.read();
}

}  // namespace pitch
