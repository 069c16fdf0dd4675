#pragma once
/// The paper's numbers next to ours: the rows of each reproduce target's
/// table (which planner of the results stands beside which published
/// number) and the Markdown tables.

#include <string>
#include <utility>
#include <vector>

#include "scout/experiment/report.hpp"
#include "studies/paper/published.hpp"

namespace scout::paper {

/// One row of the parameter-variation table.
struct ReproductionRow {
  std::string label;
  PaperParamsRow paper;
  double mu = 0;     ///< [steps]
  double sigma = 0;  ///< [steps^2]
  double mu_se = 0;
  std::size_t maps = 0;
  std::size_t failed = 0;
  [[nodiscard]] double muError() const noexcept { return (mu - paper.mu) / paper.mu; }
  [[nodiscard]] double sigmaError() const noexcept { return (sigma - paper.sigma) / paper.sigma; }
  /// Within kMuTolerance and kSigmaTolerance, and no failed episode.
  [[nodiscard]] bool withinTolerance() const noexcept;
};
/// The rows of `map_set` (group 50x50) from a report of the params design,
/// one per row of kPaperParamsGamma0. Throws Error when one is missing.
std::vector<ReproductionRow> compareWithPaper(const experiment::Report& report,
                                              const std::string& map_set);
/// Markdown table: ours next to the paper's, relative differences, a mark per row.
std::string reproductionTable(const std::vector<ReproductionRow>& rows);
/// Largest |relative error| of mu and of sigma over the rows.
std::pair<double, double> worstErrors(const std::vector<ReproductionRow>& rows);

/// One row of a side-by-side table of a learned experiment.
struct LearnedRow {
  std::string setting;  ///< what the row varies, e.g. "d = 20"
  std::string planner;  ///< its label in the results
  std::string group = "50x50";
  double paper_mu = kNoValue;     ///< [steps]
  double paper_sigma = kNoValue;  ///< [steps^2]
  double paper_s = kNoValue;      ///< [%] S against the row's baseline
  double mse = kNoValue;          ///< validation MSE of the row's model (its card)
  double paper_mse = kNoValue;
};
/// Markdown table: ours next to the paper's with relative differences, S with
/// its interval, the MSE columns when any row has one. Throws Error when the
/// report lacks a row.
std::string learnedTable(const experiment::Report& report, const std::string& map_set,
                         const std::vector<LearnedRow>& rows);

/// The rows of the learned designs (paper/designs.hpp), by planner label.
/// gamma = 1: per weight ratio "A:B" (gamma 0) and "A:B:1" with S against it.
std::vector<LearnedRow> gammaOneRows();
/// "1:12" and "d20" .. "d40"; `val_mse`: per kPaperStateSizes point, its model's.
std::vector<LearnedRow> stateSizeRows(const std::vector<double>& val_mse);
/// "1:12" and "T1" .. "T3"; `val_mse`: per kPaperHorizons point, its model's.
std::vector<LearnedRow> horizonRows(const std::vector<double>& val_mse);
/// "1:12", "1:12:1" (delta 0: the d = 40 row of the state-size table) and
/// "delta10" .. "delta30".
std::vector<LearnedRow> deltaRows();
/// Per side: "baseline-1:15", "h3-1:12:1" and "h3h4-1:12:1:20" on group LxL.
std::vector<LearnedRow> mapSizesRows();

}  // namespace scout::paper
