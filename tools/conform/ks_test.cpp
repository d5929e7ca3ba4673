#include "tools/conform/ks_test.hpp"

#include <algorithm>
#include <cmath>

namespace pitch {

double ks_statistic(std::vector<double> a, std::vector<double> b) {
  if (a.empty() || b.empty()) return 0.0;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  const double na = static_cast<double>(a.size());
  const double nb = static_cast<double>(b.size());
  std::size_t i = 0;
  std::size_t j = 0;
  double d = 0.0;
  // Walk the merged order; at each distinct value advance past every copy in both samples
  // before measuring, so a shared value never counts as a gap between the CDFs.
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] == x) ++i;
    while (j < b.size() && b[j] == x) ++j;
    d = std::max(d, std::fabs(static_cast<double>(i) / na - static_cast<double>(j) / nb));
  }
  // Past the end of one sample its CDF is 1; the largest gap left is at the current point.
  return d;
}

double kolmogorov_q(double lambda) {
  if (lambda <= 0.0) return 1.0;
  constexpr double kPi = 3.14159265358979323846;
  if (lambda < 1.18) {
    // 1 - Q = sqrt(2 pi) / lambda * sum_{k>=1} exp(-(2k-1)^2 pi^2 / (8 lambda^2)).
    const double t = -kPi * kPi / (8.0 * lambda * lambda);
    double sum = 0.0;
    for (int k = 1; k <= 50; ++k) {
      const double odd = 2.0 * k - 1.0;
      const double term = std::exp(odd * odd * t);
      sum += term;
      if (term < 1e-17 * sum) break;
    }
    return std::clamp(1.0 - std::sqrt(2.0 * kPi) / lambda * sum, 0.0, 1.0);
  }
  double sum = 0.0;
  double sign = 1.0;
  for (int k = 1; k <= 100; ++k) {
    const double term = std::exp(-2.0 * k * k * lambda * lambda);
    sum += sign * term;
    if (term < 1e-17) break;
    sign = -sign;
  }
  return std::clamp(2.0 * sum, 0.0, 1.0);
}

double ks_critical_coefficient(double alpha) { return std::sqrt(-0.5 * std::log(alpha / 2.0)); }

KsResult ks_two_sample(const std::vector<double>& a, const std::vector<double>& b, double alpha) {
  KsResult r;
  r.n = static_cast<int>(a.size());
  r.m = static_cast<int>(b.size());
  r.d = ks_statistic(a, b);
  if (r.n == 0 || r.m == 0) return r;
  const double n = r.n;
  const double m = r.m;
  r.p_value = kolmogorov_q(std::sqrt(n * m / (n + m)) * r.d);
  r.critical_d = ks_critical_coefficient(alpha) * std::sqrt((n + m) / (n * m));
  r.reject = r.d > r.critical_d;
  return r;
}

}  // namespace pitch
