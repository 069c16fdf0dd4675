#include "scout/experiment/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "scout/core/error.hpp"

namespace scout::experiment {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Continued fraction of the incomplete beta function (modified Lentz), valid
// for x < (a + 1) / (a + b + 2).
double betaContinuedFraction(double x, double a, double b) {
  constexpr double kTiny = 1e-300;
  constexpr double kEps = 1e-16;
  double c = 1;
  double d = 1 - (a + b) * x / (a + 1);
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    double num = m * (b - m) * x / ((a + m2 - 1) * (a + m2));
    d = 1 + num * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1 + num / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1 / d;
    h *= d * c;
    num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1));
    d = 1 + num * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1 + num / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1) < kEps) break;
  }
  return h;
}
}  // namespace

double regularizedIncompleteBeta(double x, double a, double b) {
  if (!(a > 0) || !(b > 0)) throw ParameterError("incomplete beta a, b", "<= 0", "a, b > 0");
  if (!(x >= 0 && x <= 1)) throw ParameterError("incomplete beta x", std::to_string(x), "[0, 1]");
  if (x == 0 || x == 1) return x;
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1) / (a + b + 2)) return front * betaContinuedFraction(x, a, b) / a;
  return 1 - front * betaContinuedFraction(1 - x, b, a) / b;
}

double normalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double studentTCdf(double t, double df) {
  if (!(df > 0)) throw ParameterError("degrees of freedom", std::to_string(df), "> 0");
  if (std::isinf(t)) return t > 0 ? 1 : 0;
  const double x = df / (df + t * t);
  const double tail = 0.5 * regularizedIncompleteBeta(x, df / 2, 0.5);
  return t > 0 ? 1 - tail : tail;
}

double studentTQuantile(double p, double df) {
  if (!(p > 0 && p < 1)) throw ParameterError("quantile p", std::to_string(p), "(0, 1)");
  if (!(df > 0)) throw ParameterError("degrees of freedom", std::to_string(df), "> 0");
  if (p == 0.5) return 0;
  if (p < 0.5) return -studentTQuantile(1 - p, df);
  double lo = 0;
  double hi = 1;
  while (studentTCdf(hi, df) < p) {
    lo = hi;
    hi *= 2;
    if (hi > 1e300) return std::numeric_limits<double>::infinity();
  }
  // Bisection: the CDF is monotone, so 200 halvings reach double precision.
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (studentTCdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

PaperMoments paperMoments(std::span<const double> m) {
  PaperMoments out;
  if (m.empty()) return {kNaN, kNaN};
  const double n = static_cast<double>(m.size());
  out.mu = std::accumulate(m.begin(), m.end(), 0.0) / n;
  // Computed as the mean squared deviation, which equals the paper's
  // mean(m^2) - mu^2 exactly in real arithmetic without its cancellation.
  double ss = 0;
  for (const double v : m) ss += (v - out.mu) * (v - out.mu);
  out.sigma = ss / n;
  return out;
}

MeanInterval meanInterval(std::span<const double> values, double level) {
  MeanInterval out;
  out.n = values.size();
  if (out.n == 0) return {0, kNaN, kNaN, kNaN, kNaN, kNaN};
  const double n = static_cast<double>(out.n);
  out.mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  if (out.n < 2) {
    out.sd = out.se = out.lo = out.hi = kNaN;
    return out;
  }
  double ss = 0;
  for (const double v : values) ss += (v - out.mean) * (v - out.mean);
  out.sd = std::sqrt(ss / (n - 1));
  out.se = out.sd / std::sqrt(n);
  const double t = studentTQuantile(0.5 + level / 2, n - 1);
  out.lo = out.mean - t * out.se;
  out.hi = out.mean + t * out.se;
  return out;
}

Improvement pairedImprovement(std::span<const double> b, std::span<const double> v, double level) {
  if (b.size() != v.size()) {
    throw ParameterError("paired samples",
                         std::to_string(b.size()) + " and " + std::to_string(v.size()),
                         "the same number of maps");
  }
  Improvement out;
  out.n = b.size();
  if (out.n == 0) return {0, kNaN, kNaN, kNaN, kNaN};
  const double n = static_cast<double>(out.n);
  const double mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  const double mv = std::accumulate(v.begin(), v.end(), 0.0) / n;
  const double ratio = mv / mb;
  out.s = 100 * (1 - ratio);
  if (out.n < 2) {
    out.se = out.lo = out.hi = kNaN;
    return out;
  }
  double ss = 0;
  for (std::size_t i = 0; i < out.n; ++i) {
    const double e = v[i] - ratio * b[i];
    ss += e * e;
  }
  out.se = 100 * std::sqrt(ss / (n - 1)) / (std::sqrt(n) * mb);
  const double t = studentTQuantile(0.5 + level / 2, n - 1);
  out.lo = out.s - t * out.se;
  out.hi = out.s + t * out.se;
  return out;
}

WilcoxonResult wilcoxonSignedRank(std::span<const double> differences) {
  WilcoxonResult out;
  std::vector<double> d;
  for (const double x : differences) {
    if (x == 0) {
      ++out.zeros;
    } else {
      d.push_back(x);
    }
  }
  out.n = d.size();
  if (out.n == 0) return out;
  // Average ranks of |d|, kept doubled so that they are integers.
  std::vector<std::size_t> order(out.n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return std::fabs(d[a]) < std::fabs(d[b]); });
  std::vector<long> rank2(out.n);
  double tie_term = 0;
  for (std::size_t i = 0; i < out.n;) {
    std::size_t j = i;
    while (j + 1 < out.n && std::fabs(d[order[j + 1]]) == std::fabs(d[order[i]])) ++j;
    const long doubled = static_cast<long>(i + 1 + j + 1);  // 2 * average of ranks i+1 .. j+1
    for (std::size_t k = i; k <= j; ++k) rank2[order[k]] = doubled;
    const double t = static_cast<double>(j - i + 1);
    tie_term += t * t * t - t;
    i = j + 1;
  }
  long w2 = 0;
  for (std::size_t i = 0; i < out.n; ++i) {
    if (d[i] > 0) w2 += rank2[i];
  }
  out.w_plus = static_cast<double>(w2) / 2;
  const double n = static_cast<double>(out.n);
  const double mean = n * (n + 1) / 4;
  const double var = n * (n + 1) * (2 * n + 1) / 24 - tie_term / 48;
  const double diff = out.w_plus - mean;
  if (var > 0) {
    const double corrected = std::max(0.0, std::fabs(diff) - 0.5);
    out.z = (diff >= 0 ? 1 : -1) * corrected / std::sqrt(var);
  }
  if (out.n <= 50) {
    // P(W2 = s) under random signs: each rank joins the positive sum with
    // probability 1/2 independently.
    const long total = std::accumulate(rank2.begin(), rank2.end(), 0L);
    std::vector<double> p(static_cast<std::size_t>(total) + 1, 0.0);
    p[0] = 1;
    long reach = 0;
    for (const long r : rank2) {
      for (long s = reach; s >= 0; --s) {
        const double half = 0.5 * p[static_cast<std::size_t>(s)];
        p[static_cast<std::size_t>(s)] = half;
        p[static_cast<std::size_t>(s + r)] += half;
      }
      reach += r;
    }
    double below = 0;
    double above = 0;
    for (long s = 0; s <= total; ++s) {
      if (s <= w2) below += p[static_cast<std::size_t>(s)];
      if (s >= w2) above += p[static_cast<std::size_t>(s)];
    }
    out.p = std::min(1.0, 2 * std::min(below, above));
    out.exact = true;
  } else {
    out.p = var > 0 ? std::min(1.0, 2 * (1 - normalCdf(std::fabs(out.z)))) : 1.0;
  }
  return out;
}

double quantileSorted(std::span<const double> sorted, double q) {
  if (sorted.empty()) return kNaN;
  const double h = (static_cast<double>(sorted.size()) - 1) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace scout::experiment
