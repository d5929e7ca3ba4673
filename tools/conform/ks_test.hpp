// Two-sample Kolmogorov–Smirnov test: the statistic D, its asymptotic p-value from the
// Kolmogorov distribution, and the asymptotic critical value at a given alpha.
#pragma once
#include <vector>

namespace pitch {

/// Result of one two-sample test.
struct KsResult {
  int n = 0;                  ///< size of the first sample
  int m = 0;                  ///< size of the second sample
  double d = 0.0;             ///< sup |F_n(x) - G_m(x)|
  double p_value = 1.0;       ///< asymptotic: Q_KS(sqrt(n m / (n + m)) * D)
  double critical_d = 0.0;    ///< c(alpha) * sqrt((n + m) / (n m)); 0 when a sample is empty
  bool reject = false;        ///< D > critical_d: the samples differ at level alpha
};

/// sup over x of |F_a(x) - F_b(x)| for the empirical CDFs of a and b (ties handled: both
/// CDFs step together at a shared value). 0 when either sample is empty.
double ks_statistic(std::vector<double> a, std::vector<double> b);

/// Kolmogorov survival function Q_KS(lambda) = 2 sum_{k>=1} (-1)^(k-1) exp(-2 k^2 lambda^2),
/// evaluated with the dual (theta-function) series for small lambda, where the first converges slowly.
double kolmogorov_q(double lambda);

/// c(alpha) with Q_KS(c) = alpha to the first term of the series: sqrt(-ln(alpha / 2) / 2).
/// c(0.05) = 1.358, c(0.01) = 1.628.
double ks_critical_coefficient(double alpha);

/// The test of H0 "a and b come from the same continuous distribution" at level alpha.
KsResult ks_two_sample(const std::vector<double>& a, const std::vector<double>& b, double alpha);

}  // namespace pitch
