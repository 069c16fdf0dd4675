#pragma once
/// The statistics of the report: the paper's mu and sigma, t confidence
/// intervals, the improvement S with a paired confidence interval, and the
/// Wilcoxon signed-rank test. Every function takes per-map values (one number
/// per map), because maps are the experimental units: episodes on one map are
/// not independent samples of the map population.

#include <cstddef>
#include <span>

namespace scout::experiment {

/// Standard normal CDF.
double normalCdf(double z);
/// CDF of Student's t with `df` > 0 degrees of freedom.
double studentTCdf(double t, double df);
/// Quantile of Student's t: the t with studentTCdf(t, df) = p, p in (0, 1).
double studentTQuantile(double p, double df);
/// Regularized incomplete beta function I_x(a, b), x in [0, 1], a, b > 0.
double regularizedIncompleteBeta(double x, double a, double b);

/// The paper's metrics over per-map mean steps m_1 .. m_n:
/// mu = (1/n) sum m_i and sigma = (1/n) sum m_i^2 - mu^2 (the variance of the
/// per-map means with divisor n; the paper calls it "variance").
struct PaperMoments {
  double mu = 0;     ///< [steps]
  double sigma = 0;  ///< [steps^2]
};
PaperMoments paperMoments(std::span<const double> per_map_means);

/// A mean with its standard error and a two-sided t confidence interval
/// (n - 1 degrees of freedom); se, lo and hi are NaN when n < 2.
struct MeanInterval {
  std::size_t n = 0;
  double mean = 0;
  double sd = 0;  ///< sample standard deviation (divisor n - 1)
  double se = 0;  ///< sd / sqrt(n)
  double lo = 0;
  double hi = 0;
};
MeanInterval meanInterval(std::span<const double> values, double level = 0.95);

/// S = (mu_b - mu_v) / mu_b * 100 from paired per-map means b_i, v_i, with a
/// delta-method interval: R = mean(v) / mean(b), S = 100 (1 - R), and
/// se(R) = sd(v_i - R b_i) / (sqrt(n) mean(b)), the linearisation of the ratio
/// of two paired means; the interval is S -+ t_{n-1} * 100 se(R). It uses the
/// paired per-map differences v_i - R b_i, so map-to-map variation that both
/// planners share cancels. lo and hi are NaN when n < 2.
struct Improvement {
  std::size_t n = 0;
  double s = 0;   ///< [%]
  double se = 0;  ///< [%]
  double lo = 0;  ///< [%]
  double hi = 0;  ///< [%]
};
Improvement pairedImprovement(std::span<const double> baseline, std::span<const double> variant,
                              double level = 0.95);

/// Wilcoxon signed-rank test of paired differences d_i (two-sided). Zero
/// differences are dropped (Wilcoxon's convention), tied |d_i| get average
/// ranks. For n <= 50 non-zero differences the p-value is exact: the
/// permutation distribution of W+ over all 2^n sign patterns, conditional on
/// the ranks (ties included), p = min(1, 2 min(P(W+ <= w), P(W+ >= w))).
/// Above that, the normal approximation with the tie-corrected variance
/// n(n+1)(2n+1)/24 - sum(t^3 - t)/48 and a continuity correction of 1/2.
struct WilcoxonResult {
  std::size_t n = 0;      ///< non-zero differences
  std::size_t zeros = 0;  ///< dropped
  double w_plus = 0;      ///< sum of the ranks of the positive differences
  double z = 0;           ///< normal approximation's z (also given when exact)
  double p = 1;           ///< two-sided p-value (1 when n = 0)
  bool exact = false;
};
WilcoxonResult wilcoxonSignedRank(std::span<const double> differences);

/// Sample quantile by linear interpolation between order statistics (type 7,
/// the default of R and NumPy); `sorted` ascending and non-empty, q in [0, 1].
double quantileSorted(std::span<const double> sorted, double q);

}  // namespace scout::experiment
