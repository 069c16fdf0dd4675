#include "studies/paper/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "scout/core/error.hpp"

namespace scout::paper {

using experiment::findRow;
using experiment::GroupStats;
using experiment::Report;

bool ReproductionRow::withinTolerance() const noexcept {
  return std::fabs(muError()) <= kMuTolerance && std::fabs(sigmaError()) <= kSigmaTolerance &&
         failed == 0;
}

std::vector<ReproductionRow> compareWithPaper(const Report& report, const std::string& map_set) {
  std::vector<ReproductionRow> rows;
  for (const PaperParamsRow& paper : kPaperParamsGamma0) {
    ReproductionRow row;
    row.label = weightLabel(paper.alpha, paper.beta);
    row.paper = paper;
    const GroupStats* g = findRow(report, map_set, "50x50", row.label);
    if (g == nullptr) {
      throw Error("the results have no row for planner " + row.label + " on map set " + map_set);
    }
    row.mu = g->mu;
    row.sigma = g->sigma;
    row.mu_se = g->mu_interval.se;
    row.maps = g->maps;
    row.failed = g->failed;
    rows.push_back(row);
  }
  return rows;
}

std::pair<double, double> worstErrors(const std::vector<ReproductionRow>& rows) {
  double mu = 0;
  double sigma = 0;
  for (const ReproductionRow& r : rows) {
    mu = std::max(mu, std::fabs(r.muError()));
    sigma = std::max(sigma, std::fabs(r.sigmaError()));
  }
  return {mu, sigma};
}

std::string reproductionTable(const std::vector<ReproductionRow>& rows) {
  std::ostringstream out;
  out << "| alpha:beta | mu (scout) | mu (paper) | diff | sigma (scout) | sigma (paper) | diff "
         "| SE(mu) | maps | failed | within 5 % / 30 % |\n"
      << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  char line[320];
  for (const ReproductionRow& r : rows) {
    std::snprintf(line, sizeof line,
                  "| %s | %.1f | %.0f | %+.1f %% | %.0f | %.0f | %+.1f %% | %.1f | %zu | %zu | "
                  "%s |\n",
                  r.label.c_str(), r.mu, r.paper.mu, 100 * r.muError(), r.sigma, r.paper.sigma,
                  100 * r.sigmaError(), r.mu_se, r.maps, r.failed,
                  r.withinTolerance() ? "yes" : "NO");
    out << line;
  }
  return out.str();
}

namespace {

std::string number(const char* format, double v) {
  if (std::isnan(v)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

std::string relative(double ours, double paper) {
  if (std::isnan(ours) || std::isnan(paper) || paper == 0) return "-";
  return number("%+.1f %%", 100 * (ours - paper) / paper);
}

// S [%] of the paper's `mu` against its gamma = 0 planner 1:12.
double sAgainst1To12(double mu) {
  const double base = kPaperParamsGamma0[kPaperRow1To12].mu;
  return 100 * (base - mu) / base;
}

LearnedRow row1To12(const std::string& setting) {
  return {setting, "1:12", "50x50", kPaperParamsGamma0[kPaperRow1To12].mu};
}

double at(const std::vector<double>& values, std::size_t i) {
  return i < values.size() ? values[i] : kNoValue;
}

}  // namespace

std::string learnedTable(const Report& report, const std::string& map_set,
                         const std::vector<LearnedRow>& rows) {
  bool sigma = false;
  bool mse = false;
  for (const LearnedRow& r : rows) {
    sigma = sigma || !std::isnan(r.paper_sigma);
    mse = mse || !std::isnan(r.mse) || !std::isnan(r.paper_mse);
  }
  std::ostringstream out;
  out << "| setting | planner | mu (scout) | mu (paper) | diff | SE(mu) |";
  if (sigma) out << " sigma (scout) | sigma (paper) | diff |";
  out << " S % (scout) [95 % CI] | S % (paper) |";
  if (mse) out << " val MSE (scout) | val MSE (paper) |";
  out << " maps | failed |\n|---|---|---:|---:|---:|---:|";
  if (sigma) out << "---:|---:|---:|";
  out << "---:|---:|";
  if (mse) out << "---:|---:|";
  out << "---:|---:|\n";
  for (const LearnedRow& r : rows) {
    const GroupStats* g = findRow(report, map_set, r.group, r.planner);
    if (g == nullptr) {
      throw Error("the results have no row for planner " + r.planner + " on " + map_set + "/" +
                  r.group);
    }
    out << "| " << r.setting << " | " << r.planner << " | " << number("%.1f", g->mu) << " | "
        << number("%.0f", r.paper_mu) << " | " << relative(g->mu, r.paper_mu) << " | "
        << number("%.1f", g->mu_interval.se) << " |";
    if (sigma) {
      out << " " << number("%.0f", g->sigma) << " | " << number("%.0f", r.paper_sigma) << " | "
          << relative(g->sigma, r.paper_sigma) << " |";
    }
    if (g->baseline.empty() || g->pairs == 0) {
      out << " - |";
    } else {
      char s[96];
      std::snprintf(s, sizeof s, " %+.2f [%+.2f, %+.2f] |", g->improvement.s, g->improvement.lo,
                    g->improvement.hi);
      out << s;
    }
    out << " " << number("%+.1f", r.paper_s) << " |";
    if (mse) out << " " << number("%.4g", r.mse) << " | " << number("%.4g", r.paper_mse) << " |";
    out << " " << g->maps << " | " << g->failed << (g->failed > 0 ? " (!)" : "") << " |\n";
  }
  return out.str();
}

std::vector<LearnedRow> gammaOneRows() {
  std::vector<LearnedRow> rows;
  for (std::size_t i = 0; i < kPaperParamsGamma1.size(); ++i) {
    const PaperParamsRow& p0 = kPaperParamsGamma0[i];
    const PaperParamsRow& p1 = kPaperParamsGamma1[i];
    const std::string label = weightLabel(p0.alpha, p0.beta);
    rows.push_back({label + ", gamma 0", label, "50x50", p0.mu, p0.sigma});
    rows.push_back({label + ", gamma 1", label + ":1", "50x50", p1.mu, p1.sigma,
                    100 * (p0.mu - p1.mu) / p0.mu});
  }
  return rows;
}

std::vector<LearnedRow> stateSizeRows(const std::vector<double>& val_mse) {
  std::vector<LearnedRow> rows{row1To12("gamma 0")};
  for (std::size_t i = 0; i < kPaperStateSizes.size(); ++i) {
    const PaperSweepPoint& p = kPaperStateSizes[i];
    rows.push_back({"d = " + std::to_string(p.value), "d" + std::to_string(p.value), "50x50", p.mu,
                    kNoValue, sAgainst1To12(p.mu), at(val_mse, i)});
  }
  return rows;
}

std::vector<LearnedRow> horizonRows(const std::vector<double>& val_mse) {
  std::vector<LearnedRow> rows{row1To12("gamma 0")};
  for (std::size_t i = 0; i < kPaperHorizons.size(); ++i) {
    const PaperSweepPoint& p = kPaperHorizons[i];
    rows.push_back({"T = " + std::to_string(p.value), "T" + std::to_string(p.value), "50x50", p.mu,
                    kNoValue, sAgainst1To12(p.mu), at(val_mse, i), p.mse});
  }
  return rows;
}

std::vector<LearnedRow> deltaRows() {
  std::vector<LearnedRow> rows{row1To12("gamma 0, delta 0"),
                               {"delta = 0", "1:12:1", "50x50", kPaperStateSizes[2].mu}};
  for (const PaperSweepPoint& p : kPaperDeltas) {
    rows.push_back({"delta = " + std::to_string(p.value), "delta" + std::to_string(p.value),
                    "50x50", p.mu, kNoValue, sAgainst1To12(p.mu)});
  }
  return rows;
}

std::vector<LearnedRow> mapSizesRows() {
  std::vector<LearnedRow> rows;
  for (const PaperMapSizePoint& p : kPaperMapSizes) {
    const std::string group = std::to_string(p.side) + "x" + std::to_string(p.side);
    const std::string side = "L = " + std::to_string(p.side);
    rows.push_back({side + ", baseline", "baseline-1:15", group});
    rows.push_back({side + ", H3", "h3-1:12:1", group, kNoValue, kNoValue, p.s_h3});
    rows.push_back({side + ", H3 + H4", "h3h4-1:12:1:20", group, kNoValue, kNoValue, p.s_h3_h4});
  }
  return rows;
}

}  // namespace scout::paper
