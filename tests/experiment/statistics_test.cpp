#include "scout/experiment/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace scout::experiment {
namespace {

TEST(StatisticsTest, StudentTQuantilesMatchTables) {
  // Two-sided 95 % critical values from standard t tables.
  EXPECT_NEAR(studentTQuantile(0.975, 1), 12.706204736, 1e-6);
  EXPECT_NEAR(studentTQuantile(0.975, 2), 4.302652730, 1e-8);
  EXPECT_NEAR(studentTQuantile(0.975, 3), 3.182446305, 1e-8);
  EXPECT_NEAR(studentTQuantile(0.975, 9), 2.262157163, 1e-8);
  EXPECT_NEAR(studentTQuantile(0.975, 19), 2.093024054, 1e-8);
  EXPECT_NEAR(studentTQuantile(0.975, 27), 2.051830516, 1e-8);
  EXPECT_NEAR(studentTQuantile(0.995, 10), 3.169272667, 1e-8);
  EXPECT_NEAR(studentTQuantile(0.975, 1e7), 1.959964, 1e-5);
  EXPECT_NEAR(studentTQuantile(0.025, 9), -2.262157163, 1e-8);
  EXPECT_NEAR(studentTCdf(2.262157163, 9), 0.975, 1e-9);
  EXPECT_NEAR(normalCdf(1.959963985), 0.975, 1e-9);
}

TEST(StatisticsTest, IncompleteBetaKnownValues) {
  EXPECT_NEAR(regularizedIncompleteBeta(0.5, 2, 2), 0.5, 1e-14);
  // I_x(1, b) = 1 - (1 - x)^b and I_x(a, 1) = x^a.
  EXPECT_NEAR(regularizedIncompleteBeta(0.3, 1, 4), 1 - std::pow(0.7, 4), 1e-13);
  EXPECT_NEAR(regularizedIncompleteBeta(0.3, 5, 1), std::pow(0.3, 5), 1e-13);
}

TEST(StatisticsTest, PaperMomentsByHand) {
  // Per-map means 15, 30, 50: mu = 95/3, sigma = (225 + 900 + 2500)/3 - mu^2.
  const std::vector<double> m{15, 30, 50};
  const PaperMoments p = paperMoments(m);
  EXPECT_NEAR(p.mu, 95.0 / 3, 1e-12);
  EXPECT_NEAR(p.sigma, 3625.0 / 3 - (95.0 / 3) * (95.0 / 3), 1e-9);
  EXPECT_NEAR(p.sigma, 205.5555555556, 1e-8);
}

TEST(StatisticsTest, MeanIntervalByHand) {
  const std::vector<double> m{15, 30, 50};
  const MeanInterval ci = meanInterval(m);
  // sample sd = sqrt(sum (m - mu)^2 / 2) = sqrt(616.6667 / 2)
  const double sd = std::sqrt(
      (std::pow(15 - 95.0 / 3, 2) + std::pow(30 - 95.0 / 3, 2) + std::pow(50 - 95.0 / 3, 2)) / 2);
  EXPECT_NEAR(ci.sd, sd, 1e-12);
  EXPECT_NEAR(ci.se, sd / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(ci.hi - ci.mean, 4.302652730 * sd / std::sqrt(3.0), 1e-7);
  EXPECT_NEAR(ci.lo, 95.0 / 3 - 4.302652730 * 17.559422921 / std::sqrt(3.0), 1e-6);
  EXPECT_TRUE(std::isnan(meanInterval(std::vector<double>{4}).lo));
}

TEST(StatisticsTest, PairedImprovementByHand) {
  // Baseline 100, 200, 300; variant 90, 190, 270: means 200 and 183.33.
  const std::vector<double> b{100, 200, 300};
  const std::vector<double> v{90, 190, 270};
  const Improvement s = pairedImprovement(b, v);
  EXPECT_NEAR(s.s, (200 - 550.0 / 3) / 200 * 100, 1e-12);  // 8.3333 %
  // R = 11/12; residuals v - R b = -5/3, 20/3, -5; sd^2 = (25/9 + 400/9 + 25) / 2.
  const double sd = std::sqrt((25.0 / 9 + 400.0 / 9 + 25) / 2);
  const double se = 100 * sd / (std::sqrt(3.0) * 200);
  EXPECT_NEAR(s.se, se, 1e-12);
  EXPECT_NEAR(s.se, 1.7347217, 1e-6);
  EXPECT_NEAR(s.lo, 25.0 / 3 - 4.302652730 * se, 1e-7);  // 0.8694 %
  EXPECT_NEAR(s.hi, 25.0 / 3 + 4.302652730 * se, 1e-7);  // 15.7972 %
}

TEST(StatisticsTest, PairedImprovementIsExactForAConstantRatio) {
  // Every map 10 % better: S = 10 with a zero-width interval.
  const std::vector<double> b{100, 250, 400, 80};
  const std::vector<double> v{90, 225, 360, 72};
  const Improvement s = pairedImprovement(b, v);
  EXPECT_NEAR(s.s, 10, 1e-12);
  EXPECT_NEAR(s.lo, 10, 1e-9);
  EXPECT_NEAR(s.hi, 10, 1e-9);
}

// Exact two-sided p by enumerating every sign pattern of the ranks.
double bruteForceWilcoxon(const std::vector<double>& d) {
  std::vector<double> nz;
  for (const double x : d) {
    if (x != 0) nz.push_back(x);
  }
  const std::size_t n = nz.size();
  std::vector<double> rank(n);
  for (std::size_t i = 0; i < n; ++i) {
    double less = 0;
    double equal = 0;
    for (std::size_t j = 0; j < n; ++j) {
      less += std::fabs(nz[j]) < std::fabs(nz[i]);
      equal += std::fabs(nz[j]) == std::fabs(nz[i]);
    }
    rank[i] = less + (equal + 1) / 2;
  }
  double w = 0;
  for (std::size_t i = 0; i < n; ++i) w += nz[i] > 0 ? rank[i] : 0;
  double below = 0;
  double above = 0;
  for (std::size_t mask = 0; mask < (std::size_t{1} << n); ++mask) {
    double s = 0;
    for (std::size_t i = 0; i < n; ++i) s += (mask >> i & 1) != 0 ? rank[i] : 0;
    below += s <= w + 1e-9;
    above += s >= w - 1e-9;
  }
  const double total = static_cast<double>(std::size_t{1} << n);
  return std::min(1.0, 2 * std::min(below, above) / total);
}

TEST(StatisticsTest, WilcoxonExactKnownValues) {
  // All five positive: W+ = 15, P(W+ >= 15) = 1/32, two-sided 1/16.
  const WilcoxonResult all = wilcoxonSignedRank(std::vector<double>{1, 2, 3, 4, 5});
  EXPECT_TRUE(all.exact);
  EXPECT_EQ(all.w_plus, 15);
  EXPECT_NEAR(all.p, 0.0625, 1e-15);
  // One negative of rank 1: W- = 1, P(W- <= 1) = 2/32, two-sided 0.125.
  const WilcoxonResult one = wilcoxonSignedRank(std::vector<double>{-1, 2, 3, 4, 5});
  EXPECT_EQ(one.w_plus, 14);
  EXPECT_NEAR(one.p, 0.125, 1e-15);
  // Zeros are dropped.
  const WilcoxonResult zeros = wilcoxonSignedRank(std::vector<double>{0, 1, 0, 2, 3, 4, 5});
  EXPECT_EQ(zeros.n, 5u);
  EXPECT_EQ(zeros.zeros, 2u);
  EXPECT_NEAR(zeros.p, 0.0625, 1e-15);
  // Symmetric: p = 1.
  EXPECT_NEAR(wilcoxonSignedRank(std::vector<double>{-1, 1}).p, 1, 1e-15);
  EXPECT_EQ(wilcoxonSignedRank(std::vector<double>{}).p, 1);
  // n = 10 textbook case: W+ = 50 of 55 (ranks 1..10, ranks 2 and 3 negative):
  // count of subsets of 1..10 with sum <= 5 is 1+1+1+2+2+3 = 10, p = 2 * 10 / 1024.
  const WilcoxonResult ten =
      wilcoxonSignedRank(std::vector<double>{1, -2, -3, 4, 5, 6, 7, 8, 9, 10});
  EXPECT_EQ(ten.w_plus, 50);
  EXPECT_NEAR(ten.p, 20.0 / 1024, 1e-15);
}

TEST(StatisticsTest, WilcoxonExactMatchesEnumerationWithTies) {
  const std::vector<std::vector<double>> cases{
      {1.5, -1.5, 2, 2, 2, -0.5, 3, 4.25},
      {3, 3, 3, -3, 1, 1, -2, 7, 7, 0, 5, 6},
      {-4, -2, -1, 0.5, 0.5, -0.5, 8, -9, 10, 11, -12, 13, 14, 14},
  };
  for (const auto& d : cases) {
    const WilcoxonResult r = wilcoxonSignedRank(d);
    EXPECT_TRUE(r.exact);
    EXPECT_NEAR(r.p, bruteForceWilcoxon(d), 1e-12);
  }
}

TEST(StatisticsTest, WilcoxonNormalApproximationAboveFifty) {
  // d_i = i - 20 for i = 1 .. 61, i != 20: 60 non-zero differences with ties
  // (|d| = 1 .. 19 twice, 20 .. 41 once).
  std::vector<double> d;
  for (int i = 1; i <= 61; ++i) d.push_back(i - 20);
  const WilcoxonResult r = wilcoxonSignedRank(d);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.n, 60u);
  EXPECT_EQ(r.zeros, 1u);
  // Ranks: |d| = k <= 19 ties at ranks 2k-1, 2k (average 2k - 0.5); |d| = k >= 20 has
  // rank k + 19. W+ = sum over positive d: k = 1..19 (2k - 0.5) + k = 20..41 (k + 19).
  double w = 0;
  for (int k = 1; k <= 19; ++k) w += 2 * k - 0.5;
  for (int k = 20; k <= 41; ++k) w += k + 19;
  EXPECT_DOUBLE_EQ(r.w_plus, w);
  const double n = 60;
  const double var = n * (n + 1) * (2 * n + 1) / 24 - 19 * (8 - 2) / 48.0;
  const double z = (w - n * (n + 1) / 4 - 0.5) / std::sqrt(var);
  EXPECT_NEAR(r.z, z, 1e-12);
  EXPECT_NEAR(r.p, 2 * (1 - normalCdf(z)), 1e-12);
}

TEST(StatisticsTest, WilcoxonApproximationCloseToExactAtFifty) {
  std::vector<double> d;
  for (int i = 1; i <= 50; ++i) d.push_back((i % 3 == 0 ? -1 : 1) * (i + 0.25));
  const WilcoxonResult exact = wilcoxonSignedRank(d);
  d.push_back(51.25);
  const WilcoxonResult approx = wilcoxonSignedRank(d);
  EXPECT_TRUE(exact.exact);
  EXPECT_FALSE(approx.exact);
  EXPECT_NEAR(exact.p, approx.p, 0.02);
}

TEST(StatisticsTest, QuantileType7) {
  const std::vector<double> v{1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantileSorted(v, 0), 1);
  EXPECT_DOUBLE_EQ(quantileSorted(v, 1), 4);
  EXPECT_DOUBLE_EQ(quantileSorted(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantileSorted(v, 0.1), 1.3);
}

}  // namespace
}  // namespace scout::experiment
