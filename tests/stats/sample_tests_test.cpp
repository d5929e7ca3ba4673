// The two-sample tests and the Holm correction against values computed by hand and with
// mpmath (30 digits: betainc for the t tail, erfc for the normal tail, and the exact
// Mann–Whitney tail by enumerating all rank subsets with itertools.combinations).
#include "tools/stats/sample_tests.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

// A = 1.2 3.4 2.2 5.0 4.1, B = 6.3 5.5 7.1 4.8 6.0 8.2 (no ties).
const std::vector<double> kA{1.2, 3.4, 2.2, 5.0, 4.1};
const std::vector<double> kB{6.3, 5.5, 7.1, 4.8, 6.0, 8.2};
// Counts with ties: A2 (n 8), B2 (n 10).
const std::vector<double> kA2{0, 1, 1, 2, 3, 0, 1, 2};
const std::vector<double> kB2{2, 3, 3, 1, 4, 2, 5, 3, 2, 4};

TEST(Welch, KnownValues) {
  // mean_A = 15.9/5 = 3.18, s²_A = 2.272; mean_B = 37.9/6 = 6.31667, s²_B = 1.44567.
  // se² = 2.272/5 + 1.44567/6 = 0.69534; t = (3.18 - 6.31667)/sqrt(0.69534) = -3.761563;
  // df = 0.69534² / (0.4544²/4 + 0.240944²/5) = 7.646665; p = I_{df/(df+t²)}(df/2, 1/2) = 0.00600586.
  const pitch::WelchResult r = pitch::welch_t_test(kA, kB);
  ASSERT_TRUE(r.defined);
  EXPECT_NEAR(r.t, -3.76156329622044, 1e-12);
  EXPECT_NEAR(r.df, 7.64666547496262, 1e-10);
  EXPECT_NEAR(r.p, 0.00600586369230887, 1e-12);
  // The test is symmetric in the samples but for the sign of t.
  const pitch::WelchResult s = pitch::welch_t_test(kB, kA);
  EXPECT_NEAR(s.t, 3.76156329622044, 1e-12);
  EXPECT_NEAR(s.p, r.p, 1e-15);
  // With ties: mean 1.25 vs 2.9, s² 1.071429 vs 1.433333: t = -3.133566, df = 15.866291.
  const pitch::WelchResult w = pitch::welch_t_test(kA2, kB2);
  EXPECT_NEAR(w.t, -3.13356597560774, 1e-12);
  EXPECT_NEAR(w.df, 15.8662913258591, 1e-10);
  EXPECT_NEAR(w.p, 0.00646484538399009, 1e-12);
}

TEST(Welch, DegenerateSamples) {
  EXPECT_FALSE(pitch::welch_t_test({1.0}, {1.0, 2.0}).defined);
  // Both constant: equal means give p = 1, different means p = 0.
  const pitch::WelchResult same = pitch::welch_t_test({2.0, 2.0, 2.0}, {2.0, 2.0});
  EXPECT_TRUE(same.defined);
  EXPECT_EQ(same.p, 1.0);
  EXPECT_EQ(pitch::welch_t_test({2.0, 2.0}, {3.0, 3.0}).p, 0.0);
  // Identical samples: t = 0, p = 1.
  EXPECT_NEAR(pitch::welch_t_test(kA, kA).p, 1.0, 1e-12);
}

TEST(MannWhitney, ExactWithoutTies) {
  // Pooled ranks: 1.2:1 2.2:2 3.4:3 4.1:4 4.8:5(B) 5.0:6 ...; R_A = 1+2+3+4+6 = 16,
  // U_A = 16 - 5·6/2 = 1, U = max(1, 30 - 1) = 29. Of the C(11, 5) = 462 rank sets, 2 have
  // U' >= 29 (U' <= 1 mirrored: {1,2,3,4,5} and {1,2,3,4,6}): p = 2 · 2/462 = 0.008658.
  const pitch::MannWhitneyResult r = pitch::mann_whitney_u(kA, kB);
  ASSERT_TRUE(r.defined);
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.u_a, 1.0);
  EXPECT_NEAR(r.p, 4.0 / 462.0, 1e-15);
  // A = 1 4 6, B = 2 3 5 7: R_A = 1+4+6 = 11, U_A = 5, U = 7; 15 of the 35 rank sets have
  // U' >= 7: p = 2 · 15/35 = 0.857143.
  const pitch::MannWhitneyResult s = pitch::mann_whitney_u({1, 4, 6}, {2, 3, 5, 7});
  EXPECT_TRUE(s.exact);
  EXPECT_DOUBLE_EQ(s.u_a, 5.0);
  EXPECT_NEAR(s.p, 30.0 / 35.0, 1e-15);
  // The upper tail itself: P(U >= 0) = 1; for m = n = 2 the counts of U = 0..4 are 1 1 2 1 1.
  EXPECT_DOUBLE_EQ(pitch::mann_whitney_upper_tail(3, 4, 0.0), 1.0);
  EXPECT_NEAR(pitch::mann_whitney_upper_tail(2, 2, 3.0), 2.0 / 6.0, 1e-15);
  EXPECT_NEAR(pitch::mann_whitney_upper_tail(2, 2, 2.0), 4.0 / 6.0, 1e-15);
}

TEST(MannWhitney, NormalApproximationWithTies) {
  // Pooled values (count): 0 (2), 1 (4), 2 (5), 3 (4), 4 (2), 5 (1); midranks 1.5, 4.5, 9,
  // 13.5, 16.5, 18. R_A = 2·1.5 + 3·4.5 + 2·9 + 13.5 = 48, U_A = 48 - 8·9/2 = 12,
  // U = 80 - 12 = 68. Σ(t³ - t) = 6 + 60 + 120 + 60 + 6 = 252, σ² = 80/12 · (19 - 252/(18·17))
  // = 121.17647, z = (68 - 40 - 0.5)/σ = 2.498179, p = erfc(z/√2) = 0.0124833 (mpmath).
  const pitch::MannWhitneyResult r = pitch::mann_whitney_u(kA2, kB2);
  ASSERT_TRUE(r.defined);
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.u_a, 12.0);
  EXPECT_NEAR(r.p, 0.0124833160357226, 1e-12);
  // Identical samples: p = 1; all values equal (σ = 0): p = 1.
  EXPECT_DOUBLE_EQ(pitch::mann_whitney_u({1, 2, 3}, {1, 2, 3}).p, 1.0);
  EXPECT_DOUBLE_EQ(pitch::mann_whitney_u({2, 2}, {2, 2, 2}).p, 1.0);
  EXPECT_FALSE(pitch::mann_whitney_u({}, {1.0}).defined);
}

TEST(Holm, AdjustedInTheOrderGiven) {
  // Sorted 0.005, 0.01, 0.03, 0.04 → 4·0.005 = 0.02, 3·0.01 = 0.03, 2·0.03 = 0.06,
  // 1·0.04 = 0.04 raised to the running maximum 0.06.
  const std::vector<double> adjusted = pitch::holm_adjust({0.01, 0.04, 0.03, 0.005});
  ASSERT_EQ(adjusted.size(), 4u);
  EXPECT_NEAR(adjusted[0], 0.03, 1e-15);
  EXPECT_NEAR(adjusted[1], 0.06, 1e-15);
  EXPECT_NEAR(adjusted[2], 0.06, 1e-15);
  EXPECT_NEAR(adjusted[3], 0.02, 1e-15);
  // Capped at 1.
  EXPECT_DOUBLE_EQ(pitch::holm_adjust({0.6, 0.7})[0], 1.0);
  EXPECT_TRUE(pitch::holm_adjust({}).empty());
}

TEST(Normal, UpperTail) {
  EXPECT_DOUBLE_EQ(pitch::normal_upper_tail(0.0), 0.5);
  EXPECT_NEAR(pitch::normal_upper_tail(1.959963984540054), 0.025, 1e-15);
}

}  // namespace
