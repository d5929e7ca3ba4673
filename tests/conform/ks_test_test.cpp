// Two-sample Kolmogorov–Smirnov: statistic on hand-checked samples, the Kolmogorov
// distribution at known points, and the accept/reject decision.
#include <gtest/gtest.h>

#include <vector>

#include "tools/conform/ks_test.hpp"

namespace {

TEST(KsTest, IdenticalSamplesGiveZero) {
  const std::vector<double> a{3.0, 1.0, 2.0, 2.0, 5.0};
  EXPECT_EQ(pitch::ks_statistic(a, a), 0.0);
  const pitch::KsResult r = pitch::ks_two_sample(a, a, 0.01);
  EXPECT_EQ(r.d, 0.0);
  EXPECT_EQ(r.p_value, 1.0);
  EXPECT_FALSE(r.reject);
}

TEST(KsTest, DisjointSamplesGiveOne) {
  const std::vector<double> a{1.0, 2.0, 3.0};
  const std::vector<double> b{10.0, 11.0, 12.0, 13.0};
  EXPECT_EQ(pitch::ks_statistic(a, b), 1.0);
  EXPECT_EQ(pitch::ks_statistic(b, a), 1.0);
}

TEST(KsTest, HandComputedStatistic) {
  // F_a steps by 1/4 at 0.1..0.4, F_b by 1/5 at 0.25..0.65; the largest gap is at 0.4,
  // just after a's last point: F_a = 1, F_b = 2/5, so D = 0.6.
  const std::vector<double> a{0.4, 0.1, 0.3, 0.2};
  const std::vector<double> b{0.25, 0.65, 0.35, 0.55, 0.45};
  EXPECT_DOUBLE_EQ(pitch::ks_statistic(a, b), 0.6);
}

TEST(KsTest, TiesStepTogether) {
  // Shared values must not open a gap: {1,2} vs {1,2} with repeats differ only in weights.
  const std::vector<double> a{1.0, 1.0, 2.0, 2.0};
  const std::vector<double> b{1.0, 2.0, 2.0, 2.0};
  // At 1: F_a = 1/2, F_b = 1/4 → 0.25; at 2 both are 1.
  EXPECT_DOUBLE_EQ(pitch::ks_statistic(a, b), 0.25);
}

TEST(KsTest, KolmogorovDistributionKnownValues) {
  // Q_KS(1) = 1 - K(1) with K(1) = 0.7300003283 (the Kolmogorov CDF tables).
  EXPECT_NEAR(pitch::kolmogorov_q(1.0), 0.26999967167735456, 1e-12);
  EXPECT_NEAR(pitch::kolmogorov_q(0.5), 0.9639452436648751, 1e-12);
  EXPECT_NEAR(pitch::kolmogorov_q(1.36), 0.049485876755377876, 1e-12);
  EXPECT_NEAR(pitch::kolmogorov_q(2.0), 0.0006709252557796953, 1e-14);
  // Both series agree where they switch.
  EXPECT_NEAR(pitch::kolmogorov_q(1.1799999), pitch::kolmogorov_q(1.1800001), 1e-6);
  EXPECT_EQ(pitch::kolmogorov_q(0.0), 1.0);
  EXPECT_NEAR(pitch::kolmogorov_q(0.05), 1.0, 1e-15);
}

TEST(KsTest, CriticalCoefficient) {
  EXPECT_NEAR(pitch::ks_critical_coefficient(0.01), 1.6276236307187293, 1e-12);
  EXPECT_NEAR(pitch::ks_critical_coefficient(0.05), 1.3581015157406195, 1e-12);
  // c(alpha) inverts Q_KS to the first term: Q_KS(c(0.01)) = 0.01 up to the 4th-power term.
  EXPECT_NEAR(pitch::kolmogorov_q(pitch::ks_critical_coefficient(0.01)), 0.01, 1e-8);
}

TEST(KsTest, DecisionAtTheCriticalValue) {
  // n = m = 100: critical D = 1.6276 * sqrt(2/100) = 0.2302. Shifting 0..99 by 22.5 gives
  // D = 0.23 (kept), by 24.5 gives D = 0.25 (rejected).
  std::vector<double> a, b_near, b_far;
  for (int i = 0; i < 100; ++i) {
    a.push_back(i);
    b_near.push_back(i + 22.5);
    b_far.push_back(i + 24.5);
  }
  const pitch::KsResult near = pitch::ks_two_sample(a, b_near, 0.01);
  EXPECT_DOUBLE_EQ(near.d, 0.23);
  EXPECT_NEAR(near.critical_d, 0.23018, 1e-5);
  EXPECT_FALSE(near.reject);
  const pitch::KsResult far = pitch::ks_two_sample(a, b_far, 0.01);
  EXPECT_DOUBLE_EQ(far.d, 0.25);
  EXPECT_TRUE(far.reject);
  EXPECT_LT(far.p_value, 0.01);
  EXPECT_GT(near.p_value, 0.01);
  EXPECT_EQ(far.n, 100);
  EXPECT_EQ(far.m, 100);
}

}  // namespace
