#pragma once
/// The paper's parameter-variation experiment (gamma = 0) as an experiment
/// config, its published numbers, the side-by-side table, and the calibration
/// of the random-rectangles generator against it.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "scout/experiment/config.hpp"
#include "scout/experiment/report.hpp"
#include "scout/grid/random_rectangles.hpp"

namespace scout::experiment {

/// A row of the paper's "parameter variation" table, gamma = 0 column.
struct PaperParamsRow {
  double alpha;
  double beta;
  double mu;     ///< [steps]
  double sigma;  ///< [steps^2]
};
inline constexpr std::array<PaperParamsRow, 7> kPaperParamsGamma0{{{3, 1, 1076, 17565},
                                                                   {1, 1, 917, 9832},
                                                                   {1, 5, 723, 4945},
                                                                   {1, 10, 699, 4266},
                                                                   {1, 12, 691, 5080},
                                                                   {1, 15, 690, 4917},
                                                                   {1, 20, 691, 4500}}};
/// The tolerances the project's defaults are calibrated to (relative).
inline constexpr double kMuTolerance = 0.05;
inline constexpr double kSigmaTolerance = 0.30;

/// Base seed of the evaluation maps of `scout reproduce params` and
/// configs/paper_params.toml.
inline constexpr std::uint64_t kParamsEvaluationSeed = 20240501;
/// Base seed of the calibration maps (never the evaluation seed).
inline constexpr std::uint64_t kCalibrationSeed = 77001;

/// "3:1", "1:12", ...
std::string weightLabel(double alpha, double beta);

/// The cost-utility planner alpha*H1 - beta*H2 of the params table (N = 15,
/// k = 12, no H4), labelled weightLabel(alpha, beta).
PlannerSpec costUtilityPlanner(double alpha, double beta);
/// `maps` generated 50 x 50 maps of `generator` under `name`.
MapSetSpec squareMapSet(const std::string& name, RandomRectanglesParams generator, int maps,
                        std::uint64_t base_seed);
/// The paper's world: square sensor r = 3, no occlusion, 4-connected, follow-path.
WorldParams paperWorld(StartPolicy start);

struct ParamsExperiment {
  int maps = 28;      ///< 50 x 50 maps
  int episodes = 10;  ///< per map
  std::uint64_t base_seed = kParamsEvaluationSeed;
  StartPolicy start = StartPolicy::PerMap;
  RandomRectanglesParams generator;  ///< width and height are set to 50
  std::string map_set = "params";
};
/// The experiment: one map set, one cost-utility planner per row of
/// kPaperParamsGamma0 (N = 15, k = 12, no H4), square sensor r = 3,
/// 4-connected, follow-path. The same jobs as configs/paper_params.toml.
ExperimentConfig paramsExperimentConfig(const ParamsExperiment& experiment);

/// One row of the side-by-side table.
struct ReproductionRow {
  std::string label;
  PaperParamsRow paper;
  double mu = 0;
  double sigma = 0;
  double mu_se = 0;
  std::size_t maps = 0;
  std::size_t failed = 0;
  [[nodiscard]] double muError() const noexcept { return (mu - paper.mu) / paper.mu; }
  [[nodiscard]] double sigmaError() const noexcept { return (sigma - paper.sigma) / paper.sigma; }
  [[nodiscard]] bool withinTolerance() const noexcept;
};
/// The rows of `map_set` (group 50x50) from a report of a params experiment.
std::vector<ReproductionRow> compareWithPaper(const Report& report, const std::string& map_set);
/// Markdown table: ours next to the paper's, relative differences, a mark per row.
std::string reproductionTable(const std::vector<ReproductionRow>& rows);
/// Largest |relative error| of mu and of sigma over the rows.
std::pair<double, double> worstErrors(const std::vector<ReproductionRow>& rows);

/// A calibration candidate: generator parameters under a map-set name.
struct CalibrationCandidate {
  std::string name;  ///< e.g. "r0.10-0.40-s8"
  RandomRectanglesParams generator;
};
/// Every combination of the lists, named "rLO-HI-sS".
std::vector<CalibrationCandidate> calibrationGrid(const std::vector<double>& density_min,
                                                  const std::vector<double>& density_max,
                                                  const std::vector<int>& max_size);
/// A calibration run: every candidate on `blocks` disjoint blocks of `maps`
/// maps each. One block is one experiment of the paper's size, so the number
/// of blocks that pass says how likely one 28-map experiment is to pass; the
/// blocks pooled estimate the candidate's population mu and sigma.
struct Calibration {
  std::vector<CalibrationCandidate> candidates;
  int maps = 28;      ///< per block
  int blocks = 4;     ///< 1 .. 1000
  int episodes = 10;  ///< per map
  /// Block b (1-based) has base seed base_seed + b - 1; the same for every
  /// candidate, so candidates differ only through the generator parameters.
  std::uint64_t base_seed = kCalibrationSeed;
  StartPolicy start = StartPolicy::PerMap;
  void validate() const;
};
/// Map-set name of a candidate's block: "NAME.bB" (just NAME with one block).
std::string calibrationBlockName(const Calibration& calibration, const std::string& candidate,
                                 int block);
/// One experiment with a map set per candidate and block, and the params planners.
ExperimentConfig calibrationConfig(const Calibration& calibration);

struct CalibrationResult {
  std::string candidate;
  std::vector<ReproductionRow> pooled;  ///< all blocks' maps together
  int blocks_passing = 0;               ///< blocks with every row within tolerance
  /// Worst |error| of mu and sigma over the pooled rows, each as a fraction of
  /// its tolerance; the larger one (<= 1: every pooled row within).
  double score = 0;
  /// Fraction of random draws of `maps` of the candidate's maps (without
  /// replacement, over all blocks) on which every row is within tolerance:
  /// how likely one experiment of the paper's size is to pass.
  double pass_rate = 0;
};
/// `rows` are the results the report was made from (for the resampling).
std::vector<CalibrationResult> evaluateCalibration(const Report& report,
                                                   const std::vector<ResultRow>& rows,
                                                   const Calibration& calibration,
                                                   int draws = 2000);

}  // namespace scout::experiment
