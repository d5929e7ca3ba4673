#include "tools/stats/sample_tests.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>

#include "tools/batch/batch_stats.hpp"

namespace pitch {
namespace {

struct Moments {
  double n = 0, mean = 0, var = 0;  // var: the n−1 variance
};

Moments moments(const std::vector<double>& x) {
  Moments m;
  m.n = static_cast<double>(x.size());
  if (x.empty()) return m;
  m.mean = std::accumulate(x.begin(), x.end(), 0.0) / m.n;
  double ss = 0.0;
  for (double v : x) ss += (v - m.mean) * (v - m.mean);
  m.var = x.size() > 1 ? ss / (m.n - 1.0) : 0.0;
  return m;
}

}  // namespace

double normal_upper_tail(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

WelchResult welch_t_test(const std::vector<double>& a, const std::vector<double>& b) {
  WelchResult r;
  if (a.size() < 2 || b.size() < 2) return r;
  r.defined = true;
  const Moments ma = moments(a), mb = moments(b);
  const double va = ma.var / ma.n, vb = mb.var / mb.n;
  const double se2 = va + vb;
  const double diff = ma.mean - mb.mean;
  if (se2 == 0.0) {
    r.df = std::numeric_limits<double>::quiet_NaN();
    if (diff == 0.0) {
      r.t = 0.0;
      r.p = 1.0;
    } else {
      r.t = diff > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
      r.p = 0.0;
    }
    return r;
  }
  r.t = diff / std::sqrt(se2);
  r.df = se2 * se2 / (va * va / (ma.n - 1.0) + vb * vb / (mb.n - 1.0));
  r.p = regularized_incomplete_beta(r.df / 2.0, 0.5, r.df / (r.df + r.t * r.t));
  return r;
}

double mann_whitney_upper_tail(int m, int n, double u) {
  // The counts of U = 0..m·n are the coefficients of the Gaussian binomial [m+n, m]_q =
  // prod_{i=1..m} (1 − q^(n+i)) / (1 − q^i): multiply by each numerator factor, divide by
  // each denominator factor (a running sum), in exact-enough doubles.
  const std::size_t top = static_cast<std::size_t>(m) * static_cast<std::size_t>(n);
  std::vector<double> c(top + 1, 0.0);
  c[0] = 1.0;
  std::size_t degree = 0;
  for (int i = 1; i <= m; ++i) {
    const std::size_t up = static_cast<std::size_t>(n + i);
    degree += up;  // times (1 − q^(n+i)), from the top down
    std::vector<double> next(degree + 1, 0.0);
    for (std::size_t k = 0; k < c.size() && k <= degree; ++k) next[k] += c[k];
    for (std::size_t k = 0; k + up <= degree && k < c.size(); ++k) next[k + up] -= c[k];
    const std::size_t down = static_cast<std::size_t>(i);  // divided by (1 − q^i)
    for (std::size_t k = down; k <= degree; ++k) next[k] += next[k - down];
    degree -= down;
    next.resize(degree + 1);
    c = std::move(next);
  }
  const double total = std::accumulate(c.begin(), c.end(), 0.0);
  double upper = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k)
    if (static_cast<double>(k) >= u) upper += c[k];
  return upper / total;
}

MannWhitneyResult mann_whitney_u(const std::vector<double>& a, const std::vector<double>& b) {
  MannWhitneyResult r;
  if (a.empty() || b.empty()) return r;
  r.defined = true;
  // Midranks of the pooled sample.
  struct Value {
    double x;
    bool from_a;
  };
  std::vector<Value> pooled;
  for (double x : a) pooled.push_back({x, true});
  for (double x : b) pooled.push_back({x, false});
  std::sort(pooled.begin(), pooled.end(), [](const Value& p, const Value& q) { return p.x < q.x; });
  const double n = static_cast<double>(pooled.size());
  double rank_sum_a = 0.0, tie_term = 0.0;
  bool ties = false;
  for (std::size_t i = 0; i < pooled.size();) {
    std::size_t j = i;
    while (j < pooled.size() && pooled[j].x == pooled[i].x) ++j;
    const double t = static_cast<double>(j - i);
    const double midrank = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2.0;
    for (std::size_t k = i; k < j; ++k)
      if (pooled[k].from_a) rank_sum_a += midrank;
    if (t > 1) {
      ties = true;
      tie_term += t * t * t - t;
    }
    i = j;
  }
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  r.u_a = rank_sum_a - na * (na + 1.0) / 2.0;
  const double u = std::max(r.u_a, na * nb - r.u_a);
  const int smaller = static_cast<int>(std::min(a.size(), b.size()));
  if (!ties && smaller <= kExactMannWhitneyMax) {
    r.exact = true;
    r.p = std::min(1.0, 2.0 * mann_whitney_upper_tail(static_cast<int>(a.size()), static_cast<int>(b.size()), u));
    return r;
  }
  const double var = na * nb / 12.0 * ((n + 1.0) - tie_term / (n * (n - 1.0)));
  if (var <= 0.0) {
    r.p = 1.0;
    return r;
  }
  const double z = (u - na * nb / 2.0 - 0.5) / std::sqrt(var);
  r.p = std::min(1.0, 2.0 * normal_upper_tail(z));
  return r;
}

std::vector<double> holm_adjust(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return p[i] < p[j]; });
  std::vector<double> adjusted(m, 1.0);
  double running = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    const double scaled = std::min(1.0, static_cast<double>(m - k) * p[order[k]]);
    running = std::max(running, scaled);
    adjusted[order[k]] = running;
  }
  return adjusted;
}

}  // namespace pitch
