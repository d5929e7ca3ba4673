// Two-sample tests for comparing sets of matches, and the Holm correction over several.
//  - Welch's t: t = (mean_a − mean_b) / sqrt(s_a²/n_a + s_b²/n_b) (s²: n−1 variances), with
//    Welch–Satterthwaite degrees of freedom df = (s_a²/n_a + s_b²/n_b)² /
//    ((s_a²/n_a)²/(n_a−1) + (s_b²/n_b)²/(n_b−1)); two-sided p = I_{df/(df+t²)}(df/2, 1/2).
//    Both samples constant: p = 1 when the means are equal, 0 when not (t = ±inf).
//  - Mann–Whitney U: U_a = R_a − n_a(n_a+1)/2 (R_a: sum of the midranks of a in the pooled
//    sample), U = max(U_a, n_a·n_b − U_a). Exact two-sided p = min(1, 2·P(U' >= U)) from the
//    null distribution of U' (all C(n_a+n_b, n_a) rank sets equally likely) when there are
//    no ties and the smaller sample has at most kExactMannWhitneyMax values; otherwise the
//    normal approximation with the tie correction and a continuity correction:
//    z = (U − n_a·n_b/2 − 0.5) / σ, σ² = n_a·n_b/12 · ((n+1) − Σ(t³−t) / (n(n−1))),
//    p = min(1, 2·(1 − Φ(z))); all values equal: p = 1.
//  - Holm: with the m p-values sorted ascending p_(1) <= ... <= p_(m), the adjusted
//    p_(i) = max_{j<=i} min(1, (m − j + 1)·p_(j)); a hypothesis is rejected at α when its
//    adjusted p <= α (which controls the family-wise error rate at α).
#pragma once
#include <vector>

namespace pitch {

/// The largest smaller sample for which the exact Mann–Whitney distribution is used (without ties).
inline constexpr int kExactMannWhitneyMax = 8;

struct WelchResult {
  bool defined = false;  ///< false: a sample has fewer than 2 values
  double t = 0.0;
  double df = 0.0;       ///< NaN when both samples are constant
  double p = 1.0;
};
WelchResult welch_t_test(const std::vector<double>& a, const std::vector<double>& b);

struct MannWhitneyResult {
  bool defined = false;  ///< false: a sample is empty
  double u_a = 0.0;      ///< U of the first sample
  bool exact = false;    ///< the exact distribution was used
  double p = 1.0;
};
MannWhitneyResult mann_whitney_u(const std::vector<double>& a, const std::vector<double>& b);

/// P(U >= u) under the null for samples of sizes m and n without ties (exact).
double mann_whitney_upper_tail(int m, int n, double u);

/// Standard normal upper tail 1 − Φ(z).
double normal_upper_tail(double z);

/// Holm-adjusted p-values, in the order given.
std::vector<double> holm_adjust(const std::vector<double>& p);

}  // namespace pitch
