#pragma once
/// The calibration of the random-rectangles generator against the paper's
/// parameter-variation table (`scout reproduce calibrate`): the params design
/// (configs/paper_params.toml) on map sets of candidate generator parameters.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "scout/experiment/config.hpp"
#include "scout/experiment/report.hpp"
#include "scout/experiment/store.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "studies/paper/comparison.hpp"

namespace scout::paper {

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
  experiment::StartPolicy start = experiment::StartPolicy::PerMap;
  void validate() const;
};
/// Map-set name of a candidate's block: "NAME.bB" (just NAME with one block).
std::string calibrationBlockName(const Calibration& calibration, const std::string& candidate,
                                 int block);
/// One experiment with a map set per candidate and block (the map set of
/// `params` with the candidate's generator), and the world and planners of
/// `params` (the params design, loadDesign(PaperDesign::Params)).
experiment::ExperimentConfig calibrationConfig(const Calibration& calibration,
                                               const experiment::ExperimentConfig& params);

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
std::vector<CalibrationResult> evaluateCalibration(const experiment::Report& report,
                                                   const std::vector<experiment::ResultRow>& rows,
                                                   const Calibration& calibration,
                                                   int draws = 2000);

}  // namespace scout::paper
